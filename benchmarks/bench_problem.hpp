// crush benchmarks: a Sedov-like problem on an n x n quarter-plane mesh, built through the deck
// path so the benchmark runs exactly what users run.
#pragma once
#include "problem.hpp"

namespace crush_bench {
crush::Problem sedov_problem(int n);
// advance a few cycles so the blast is developed (viscosity and hourglass forces are active)
void warm_up(crush::Problem& P, int cycles, double& dt);
}  // namespace crush_bench
