// crush benchmarks: the dense grain pack the contact benchmarks and the phase table run -- n x n
// square sugar grains of 10 x 10 zones packed edge to edge (a 1e-9 relative gap), pressurised
// (1 kbar) and confined by four rigid walls (every node fixed: master only), so that every
// neighbour pair and every grain on a wall pushes, in static equilibrium: the same state per grain
// whatever n, so rates compare across 10^2, ~10^3 (32^2) and 10^4 grains.
#pragma once
#include <memory>
#include <string>

#include "contact/contact.hpp"
#include "setup/problem.hpp"

namespace crush_bench {

struct GrainPack {
  crush::Problem P;
  std::unique_ptr<crush::Contact> contact;
  double dt = 0.0;
};

// the pack's deck text (crush_phases pack-deck N prints it: a whole run of the pack, over ranks too)
std::string dense_pack_deck(int n);

// the pack of n x n grains, built once per n and kept (its Views are never destroyed: they must not
// outlive Kokkos::finalize), after 10 warm-up cycles so the grains press on each other
GrainPack& grains(int n);

}  // namespace crush_bench
