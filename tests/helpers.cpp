#include "helpers.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace crush_test {

std::string deck_path(const std::string& rel) { return std::string(CRUSH_SOURCE_DIR) + "/inputs/" + rel; }

std::string scratch_dir(const std::string& name) {
  const fs::path d = fs::path(CRUSH_TEST_SCRATCH) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

double falling_crossing(const std::vector<double>& x, const std::vector<double>& f, double level) {
  for (size_t z = f.size() - 1; z > 0; --z)
    if (f[z - 1] >= level && f[z] < level) return x[z - 1] + (level - f[z - 1]) * (x[z] - x[z - 1]) / (f[z] - f[z - 1]);
  return -1;
}

namespace {
RunOut run_loaded(const crush::Deck& deck, const std::string& dir);
}

RunOut run_deck_text(const std::string& text, const std::string& name, const std::vector<std::string>& sets) {
  const std::string d = scratch_dir(name + "_deck");
  {
    std::ofstream f(d + "/" + name + ".yaml");
    f << text;
  }
  return run_loaded(crush::Deck::load(d + "/" + name + ".yaml", sets), scratch_dir(name));
}

RunOut run_deck(const std::string& deck_rel, const std::vector<std::string>& sets) {
  const crush::Deck deck = crush::Deck::load(deck_path(deck_rel), sets);
  std::string tag = deck_rel;
  for (auto& c : tag)
    if (c == '/' || c == '.') c = '_';
  for (const auto& s : sets) tag += "_" + std::to_string(std::hash<std::string>{}(s) % 100000);
  return run_loaded(deck, scratch_dir(tag));
}

namespace {
RunOut run_loaded(const crush::Deck& deck, const std::string& dir) {
  crush::Problem P = crush::build_problem(deck);
  crush::RunOptions opt;
  opt.dir = dir;
  opt.quiet = true;
  RunOut o;
  o.result = crush::run_problem(P, deck, opt);
  o.zones = crush::gather_zone_fields(P);
  auto cp = [](const crush::View1<double>& v) {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
    return std::vector<double>(h.data(), h.data() + h.extent(0));
  };
  o.node_x = cp(P.mesh.node_x);
  o.node_y = cp(P.mesh.node_y);
  o.node_u = cp(P.mesh.node_u);
  o.node_v = cp(P.mesh.node_v);
  for (const auto& g : P.gauges) o.gauge_names.push_back(g.name);
  // gauges come back through the CSV the run wrote (that is what users and the nightly job read)
  const auto rows = read_csv(opt.dir + "/gauges.csv");
  o.gauges.u.resize(P.gauges.size());
  o.gauges.v.resize(P.gauges.size());
  for (size_t i = 1; i < rows.size(); ++i) {
    o.gauges.t.push_back(std::stod(rows[i][0]));
    for (size_t g = 0; g < P.gauges.size(); ++g) {
      o.gauges.u[g].push_back(std::stod(rows[i][1 + 2 * g]));
      o.gauges.v[g].push_back(std::stod(rows[i][2 + 2 * g]));
    }
  }
  return o;
}
}  // namespace

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> r;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) r.push_back(c);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace crush_test
