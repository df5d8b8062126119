// crush benchmarks: a Sedov-like problem on an n x n quarter-plane mesh, built through the deck
// path so the benchmark runs exactly what users run.
#pragma once
#include <benchmark/benchmark.h>

#include "setup/problem.hpp"

namespace crush_bench {
// rz: the same mesh as an axisymmetric problem (spherical Sedov: y = r, the ymin edge the axis)
// hydro: extra hydro keys (e.g. "viscosity: edge")
crush::Problem sedov_problem(int n, bool rz = false, const std::string& hydro = "");
// advance a few cycles so the blast is developed (viscosity and hourglass forces are active)
void warm_up(crush::Problem& P, int cycles, double& dt);
// the timed loop of every whole-cycle benchmark: warm up, then cycles at half the stable dt, fenced;
// split_node_phase: the node phase as gather + advance (what a force contributor costs the cycle)
void time_cycles(benchmark::State& st, crush::Problem& P, int warm_cycles, bool split_node_phase = false);
}  // namespace crush_bench
