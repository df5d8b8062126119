// crush: turning a validated deck into a ready-to-run problem (mesh, state, BCs, gauges).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "io/analysis.hpp"
#include "contact/contact.hpp"
#include "deck/deck.hpp"
#include "hydro/integrator.hpp"
#include "mesh/surface.hpp"

namespace crush {

// A Lagrangian velocity gauge: one node (a point gauge), or the weighted mean over a node set (a
// line gauge, like a magnetic gauge that averages over its length: trapezoid weights of the nodes'
// initial spacing along the set, summed in that order).
struct Gauge {
  std::string name;
  int node = -1;              // a point gauge's node
  std::vector<int> nodes;     // what it averages (a point gauge: {node})
  std::vector<double> w;      // their weights (sum 1; a point gauge: {1})
  bool line = false;
  double x = 0.0, y = 0.0;    // where the deck asked for it (a line gauge: the set's centroid)
  double reference_onset = -1.0;  // gauges[].reference_onset (-1: none)
};

// A Lagrangian tracer history (deck `histories`): one field at points fixed to the material (the
// zone that holds each point at t = 0, or for a node field its nearest node there), sampled every
// `every` cycles into histories.h5 (what CTH calls tracers, LS-DYNA history output).
enum TracerField : int {
  kTrP = 0, kTrRho, kTrE, kTrQ, kTrChi, kTrSxx, kTrSyy, kTrSxy, kTrEpsP, kTrSigmaXx, kTrSigmaYy,
  kTrU, kTrV, kTrNumFields
};
struct Tracer {
  std::string name, field;  // field: the deck's name (p, sigma_xx, u, ...)
  int field_id = kTrP;
  bool node = false;         // a node field (u, v): index[] are nodes, else zones
  std::vector<int> index;    // the zone (or node) of each point
  std::vector<double> x0, y0;  // each point as the deck placed it
  int every = 10;
};

// A packed layer's specimen: its grains' zones and the outline that the deformed surfaces of the
// layers before and after it enclose with the strip's edges (the backing's x-min nodes bottom to
// top, then the impact face's x-max nodes top to bottom). Its porosity is 1 - (grain area) / (outline area).
struct Specimen {
  std::string name;
  std::vector<int> grain_zones;
  std::vector<int> outline;  // counter-clockwise
};

struct CheckpointParams {
  long long every_cycles = 0;   // 0 = off
  double every_seconds = 0.0;   // wall-clock interval, 0 = off
  int keep = 2;                 // periodic checkpoints kept (older ones are deleted)
  bool at_end = false;          // one more when the run ends (completed or max_cycles)
  bool on_signal = true;        // SIGINT/SIGTERM: checkpoint, then stop
};

// Fault injection for testing the failure diagnostics (deck section `debug`).
struct FaultInjection {
  long long nan_cycle = 0;  // 0 = off: after this cycle, write a NaN into ...
  std::string nan_field;    // node_u | node_x | zone_e | zone_s_xx
  int nan_index = 0;        // ... this node / zone
};

struct Problem {
  std::string title;
  Mesh mesh;
  ZoneState zs;
  Surface surface;  // every body's boundary segments (surface.hpp)
  // named node sets (for boundary conditions and gauges), their exact plane normals where they lie
  // on a plane, and the parts of the surface they name (the segments with both nodes in the set)
  std::map<std::string, std::vector<int>> node_sets;
  std::map<std::string, std::pair<double, double>> node_set_normal;
  std::map<std::string, std::vector<int>> surface_parts;
  std::map<std::string, std::vector<int>> body_names;  // bodies by name (contact pairs name them)
  struct PressureLoad {
    std::vector<std::pair<int, int>> edges;  // boundary edges (a, b) in their zone's ccw order
    double p = 0.0, ramp = 0.0;
  };
  std::vector<PressureLoad> pressure_loads;  // boundaries[].type: pressure
  bool contact_on = false;                             // the deck has a `contact` section (and 2+ bodies)
  std::string contact_note;                            // why a `contact` section is inactive
  ContactParams contact;
  double overlap_tolerance = 0.1;    // contact.overlap_tolerance: allowed overlap, x the shortest segment
  double overlap_length = 0.0;       // ... the shortest boundary segment at t = 0, cm (a restart's too)
  double momentum0[2] = {0.0, 0.0};  // initial momentum x, y (g cm/us per cm of depth)
  HydroParams hp;
  StepControl sc;
  double t_end = 0.0, dt_init = 0.0, dt_min = 0.0;
  int max_cycles = 0;
  std::vector<std::string> region_names, material_names;
  std::vector<Material> materials;  // host copy
  std::vector<int> region_material;
  std::vector<Gauge> gauges;
  std::vector<Tracer> tracers;
  std::vector<Specimen> specimens;
  std::vector<double> snapshot_times;  // output.snapshot_times and every output.snapshot_every, sorted
  int gauge_every = 1;
  AnalysisParams analysis;
  double progress_interval = 5.0;
  CheckpointParams ckpt;
  FaultInjection fault;
};

// Throws DeckError for semantic problems (unknown material or region, gauge outside the mesh...)
Problem build_problem(const Deck& deck);

// The material of a deck's `materials.<name>` section; an unknown model type is a DeckError
// naming its key (never a silent default).
Material make_material(const DeckNode& m);

}  // namespace crush
