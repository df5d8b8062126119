// crush: grain packing for the mesoscale specimen -- simulated dry pluviation of square
// grains with Box2D (Debian's libbox2d 2.4.1), a light compression, and thinning of the grains with
// the highest coordination numbers until the 2D porosity of the specimen box reaches its target.
// Host code only; deterministic for a given spec, seed and binary (Box2D is single-threaded).
//
// Geometry: x along the shock (the cell's axis; the grains fall along -x onto the floor x = 0, as
// the experiment fills its cell along its axis), y across, the box [0, length] x [0, width].
// Box2D wants bodies of 0.1-10 of its units: one unit is 0.1 mm here (100 units per cm), so a
// 0.106 mm grain is ~1 unit. Box2D keeps a skin of b2_polygonRadius (0.01 units = 1 um) around every
// polygon; the polygons are the true squares, so touching grains sit ~2 um (1.9% of a side) apart
// and never overlap. Porosity is always measured on the true squares: the skin's gaps make the
// pluviated bed ~0.03 more porous than skinless squares would be, which thinning then needs less.
#pragma once
#include <string>
#include <vector>

namespace crush {

struct PackSpec {
  double length = 0.4;         // cm, the specimen along the shock (4 mm)
  double width = 0.24;         // cm, across
  double grain = 0.012;        // cm, the grains' equivalent diameter (0.120 mm)
  bool area_equivalent = true; // side = d sqrt(pi)/2 (a square of the circle's area); false: side = d
  double porosity = 0.27;      // the 2D target
  double friction = 0.3;       // during deposition
  double restitution = 0.0;
  double press = 0.05;         // light compression: piston pressure, in units of the bed's weight per width
  double contact_gap = 0.05;   // coordination: grains closer than this fraction of a side touch
  unsigned seed = 1;
  int max_steps = 20000;       // Box2D steps for the deposition (a run that needs more is an error)
};

// Paper Eq. 3: the 2D porosity with the same relative density D = (n_max - n)/(n_max - n_min) as
// the 3D porosity n3 (paper: 3D range 0-0.66, 2D range 0-0.5; 0.35 -> 0.265).
double porosity_2d_from_3d(double n3, double n3_min = 0.0, double n3_max = 0.66, double n2_min = 0.0,
                           double n2_max = 0.5);

struct Grain {
  int id;
  double x, y, angle, side;  // cm, radians
  int coordination;
};

struct PackResult {
  std::vector<Grain> grains;
  double porosity = 0, porosity_before_thinning = 0, target = 0, side = 0;
  int deposited = 0, removed = 0, floating = 0;
  std::vector<int> coordination_hist_before, coordination_hist_after;
  double mean_coordination_before = 0, mean_coordination_after = 0;
  double mean_coordination_removed = 0, mean_coordination_kept = 0;
  double wall_seconds = 0;
  int steps = 0;
  // the largest shift of a grain by the final separation (every pair >= 1e-3 side apart, every grain
  // that far inside the box: Box2D lets a few press a fraction of a micron through its skins)
  double separation_shift = 0;
};

// Throws std::invalid_argument with the offending key for a spec that cannot be packed.
PackResult pack_grains(const PackSpec& spec);

// Porosity of the box measured by rasterising the true squares on an n x n-per-side grid
// (independent of the analytic area sum used by pack_grains).
double rasterised_porosity(const PackResult& r, const PackSpec& spec, int cells_per_side);

// packing.csv (id,x,y,angle,side) and packing.json into dir.
void write_packing(const PackResult& r, const PackSpec& spec, const std::string& dir);

}  // namespace crush

namespace crush {
// A packing spec file (YAML, flat keys: length, width, grain, equivalent: area|side, porosity or
// porosity_3d [+ range_3d, range_2d], friction, restitution, press, contact_gap, seed, max_steps).
// Unknown keys, wrong types and out-of-range values throw DeckError naming file:line and the key.
PackSpec read_pack_spec(const std::string& file);
}  // namespace crush
