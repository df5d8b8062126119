#include "run/failure.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace crush {

const char* failure_name(int f) {
  static const char* names[] = {"none", "zone with non-positive volume (inverted zone)",
                                "zone with a non-positive corner volume (tangled corner)",
                                "NaN or Inf in the zone state", "EOS evaluated outside its range",
                                "porous solve did not converge",
                                "tangled zone (a side of non-positive height: its edges cross)"};
  return (f >= 0 && f < kNumFailures) ? names[f] : "?";
}

namespace {

// Centroid of the zone's nodes that still have a finite position (a NaN failure may have hit some).
std::pair<double, double> finite_centroid(const Mesh& m, int z) {
  auto zn = Kokkos::create_mirror_view_and_copy(HostSpace(), m.zone_nodes);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  double sx = 0, sy = 0;
  int k = 0;
  for (int j = 0; j < 4; ++j) {
    const int n = zn(z, j);
    if (std::isfinite(x(n)) && std::isfinite(y(n))) sx += x(n), sy += y(n), ++k;
  }
  return k ? std::make_pair(sx / k, sy / k) : std::make_pair(std::nan(""), std::nan(""));
}

// The first node with a non-finite position or velocity, for the failure report.
std::string first_bad_node(const Mesh& m) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_x);
  auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_y);
  auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_u);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), m.node_v);
  for (int pass = 0; pass < 2; ++pass) {  // a bad position first: velocities go bad in its wake
    for (int n = 0; n < m.num_nodes; ++n) {
      const bool bx = !std::isfinite(x(n)) || !std::isfinite(y(n)), bu = !std::isfinite(u(n)) || !std::isfinite(v(n));
      if (pass == 0 ? bx : bu) {
        std::ostringstream o;
        o << "; node " << n << " has a non-finite " << (bx ? "position" : "velocity") << " (x " << x(n) << ", y "
          << y(n) << ", u " << u(n) << ", v " << v(n) << ")";
        return o.str();
      }
    }
  }
  return "";
}

}  // namespace

std::string failure_report(const Problem& P, RunFailure& fl, long long cycle, double t, Json& fj) {
  const Mesh& mesh = P.mesh;
  if (fl.msg.empty()) fl.msg = failure_name(fl.code);
  const ZoneFields f = gather_zone_fields(P);
  std::ostringstream m;
  m << fl.msg << " at cycle " << cycle << ", t = " << t;
  const Gid zl = fl.zone - mesh.zone_gid_offset;  // the local zone
  if (fl.zone >= 0 && zl >= 0 && zl < mesh.num_zones) {
    const int z = static_cast<int>(zl);
    const int r = f.region[z];
    const auto [zx, zy] = finite_centroid(mesh, z);
    m << ", zone " << fl.zone << " at (" << zx << ", " << zy << "), region '"
      << P.region_names[r] << "', material '" << P.material_names[P.region_material[r]] << "' (rho "
      << f.rho[z] << ", e " << f.e[z] << ", p " << f.p[z] << ", chi " << f.chi[z] << ")";
    fj["zone"] = fl.zone;
    fj["x"] = json_num(zx);
    fj["y"] = json_num(zy);
    fj["region"] = P.region_names[r];
    fj["material"] = P.material_names[P.region_material[r]];
  }
  if (fl.code == kFailNaN) m << first_bad_node(mesh);
  fj["cause"] = fl.msg;
  fj["cycle"] = cycle;
  fj["time"] = json_num(t);
  return m.str();
}

void inject_nan(const Problem& P) {
  const auto& f = P.fault;
  View1<Real> v;
  if (f.nan_field == "node_u") v = P.mesh.node_u;
  else if (f.nan_field == "node_x") v = P.mesh.node_x;
  else if (f.nan_field == "zone_e") v = P.zs.zone_e;
  else if (f.nan_field == "zone_s_xx") v = P.zs.zone_sxx;
  else throw std::logic_error("inject_nan: debug.inject_nan_field '" + f.nan_field + "' has no field here");
  const auto sub = Kokkos::subview(v, std::make_pair(f.nan_index, f.nan_index + 1));
  Kokkos::deep_copy(sub, std::numeric_limits<Real>::quiet_NaN());
}

}  // namespace crush
