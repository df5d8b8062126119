// crush tests: device work the tests need that is not a crush kernel, as free functions and classes
// outside any TEST() body (nvcc cannot compile a KOKKOS_LAMBDA inside one).
#pragma once
#include <memory>

#include "hydro/integrator.hpp"

namespace crush_test {

// A node-force contributor for the seam's tests: adds m g to every node's y force (a uniform body
// force) and votes dt <= cap under its own registered cause "test_body_force".
std::unique_ptr<crush::NodeForceContributor> make_body_force(double g, double cap);

}  // namespace crush_test
