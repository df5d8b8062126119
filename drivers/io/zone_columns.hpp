// crush: the columns of final_zones.csv, in one table. The writer (output.cpp) and the deck
// reference (`crush columns --markdown`, docs/deck-reference.md, checked by a test) both use it.
#pragma once

#include <vector>

#include "io/output.hpp"

namespace crush {

struct ZoneColumn {
  enum Kind { kIndex, kRegionName, kReal, kInt };
  const char* name;
  const char* units;
  const char* meaning;
  Kind kind;
  const std::vector<double> ZoneFields::*real = nullptr;  // kReal
  const std::vector<int> ZoneFields::*integer = nullptr;  // kInt
};

inline const std::vector<ZoneColumn>& zone_columns() {
  using Z = ZoneFields;
  static const std::vector<ZoneColumn> c = {
      {"zone", "", "global zone id (0-based, the order of the mesh)", ZoneColumn::kIndex},
      {"region", "", "the zone's region name", ZoneColumn::kRegionName},
      {"x", "cm", "centroid x (rz: z along the axis)", ZoneColumn::kReal, &Z::cx},
      {"y", "cm", "centroid y (rz: radius)", ZoneColumn::kReal, &Z::cy},
      {"rho", "g/cm^3", "density (bulk, pores included)", ZoneColumn::kReal, &Z::rho},
      {"p", "Mbar", "pressure", ZoneColumn::kReal, &Z::p},
      {"e", "Mbar*cm^3/g", "specific internal energy", ZoneColumn::kReal, &Z::e},
      {"u", "cm/us", "velocity x, the mean of the zone's nodes", ZoneColumn::kReal, &Z::u},
      {"v", "cm/us", "velocity y, the mean of the zone's nodes", ZoneColumn::kReal, &Z::v},
      {"cs", "cm/us", "sound speed", ZoneColumn::kReal, &Z::cs},
      {"q", "Mbar", "artificial viscosity pressure", ZoneColumn::kReal, &Z::q},
      {"chi", "", "porous solid fraction chi = rho / rho_s (1 without a porous model)", ZoneColumn::kReal, &Z::chi},
      {"iters", "", "iterations of the last implicit chi solve (0 without a porous model)", ZoneColumn::kInt, nullptr,
       &Z::iters},
      {"cs_eq", "cm/us", "equilibrium sound speed (cs is the frozen one that sets dt; they differ in porous zones)", ZoneColumn::kReal, &Z::cs_eq},
      {"s_xx", "Mbar", "deviatoric stress xx", ZoneColumn::kReal, &Z::sxx},
      {"s_yy", "Mbar", "deviatoric stress yy", ZoneColumn::kReal, &Z::syy},
      {"s_xy", "Mbar", "deviatoric stress xy", ZoneColumn::kReal, &Z::sxy},
      {"eps_p", "", "equivalent plastic strain", ZoneColumn::kReal, &Z::eps_p},
      {"sigma_xx", "Mbar", "longitudinal stress s_xx - p - q (tension positive)", ZoneColumn::kReal, &Z::sigma_xx},
      {"chi_lag", "", "chi - chi_eq: how far rate-dependent compaction lags equilibrium (0 without relaxation)", ZoneColumn::kReal,
       &Z::chi_lag},
  };
  return c;
}

}  // namespace crush
