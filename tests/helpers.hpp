// crush tests: run a deck through the library and hand back the final state on the host.
// No KOKKOS_LAMBDA here or in test bodies: device work goes through crush's own kernels or the
// free functions and classes in kernel_probes.hpp, so the suite also compiles for CUDA.
#pragma once
#include <string>
#include <vector>

#include "io/output.hpp"
#include "setup/problem.hpp"
#include "run/run.hpp"

namespace crush_test {

std::string deck_path(const std::string& rel);  // relative to inputs/
std::string scratch_dir(const std::string& name);  // fresh empty directory under the build tree

struct RunOut {
  crush::RunResult result;
  crush::ZoneFields zones;
  std::vector<double> node_x, node_y, node_u, node_v;
  crush::GaugeHistory gauges;
  std::vector<std::string> gauge_names;
};

RunOut run_deck(const std::string& deck_rel, const std::vector<std::string>& sets = {});
// The same for a deck given as text (written to a scratch file named `name`.yaml first); the run
// directory is scratch_dir(name).
RunOut run_deck_text(const std::string& text, const std::string& name, const std::vector<std::string>& sets = {});

// x where the zone field f (zones ordered by x) last falls through level, interpolated; -1 if never
// (the front of a wave running toward +x).
double falling_crossing(const std::vector<double>& x, const std::vector<double>& f, double level);

// Read a CSV written by crush (header + numeric columns except the region column).
std::vector<std::vector<std::string>> read_csv(const std::string& path);

}  // namespace crush_test
