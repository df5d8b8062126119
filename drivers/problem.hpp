// crush: turning a validated deck into a ready-to-run problem (mesh, state, BCs, gauges).
#pragma once
#include <string>
#include <vector>

#include "deck.hpp"
#include "integrator.hpp"
#include "analysis.hpp"

namespace crush {

struct Gauge {
  std::string name;
  int node = -1;
  double x = 0.0, y = 0.0;  // where the deck asked for it
};

struct Problem {
  std::string title;
  Mesh mesh;
  ZoneState zs;
  HydroParams hp;
  StepControl sc;
  double t_end = 0.0, dt_init = 0.0, dt_min = 0.0;
  int max_cycles = 0;
  std::vector<std::string> region_names, material_names;
  std::vector<Material> materials;  // host copy
  std::vector<int> region_material;
  std::vector<Gauge> gauges;
  std::vector<double> snapshot_times;
  int gauge_every = 1;
  AnalysisParams analysis;
  double progress_interval = 5.0;
};

// Throws DeckError for semantic problems (unknown material or region, gauge outside the mesh...)
Problem build_problem(const Deck& deck);

}  // namespace crush
