#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cstring>
#include <memory>

int main(int argc, char** argv) {
  // Listing the tests (ctest's test discovery) needs no Kokkos: a CUDA build must list its tests
  // on a machine without a GPU.
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing = listing || std::strcmp(argv[i], "--gtest_list_tests") == 0;
  ::testing::InitGoogleTest(&argc, argv);
  std::unique_ptr<Kokkos::ScopeGuard> guard;
  if (!listing) guard = std::make_unique<Kokkos::ScopeGuard>(argc, argv);
  return RUN_ALL_TESTS();
}
