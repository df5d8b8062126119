// crush benchmarks: the per-message cost and the bandwidth of MPI between two ranks -- the two
// numbers the performance model of a decomposed run is built from (docs/architecture.md, "Domain
// decomposition"). Not part of the CMake build (MPI is optional); build and run with OpenMPI:
//   mpicxx -O2 benchmarks/mpi_pingpong.cpp -o build/mpi_pingpong
//   mpirun --oversubscribe -np 2 build/mpi_pingpong        (add --allow-run-as-root as root)
// Prints, per message size, the one-way time (half the best round trip over many) and the rate.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size != 2) {
    if (rank == 0) std::fprintf(stderr, "mpi_pingpong: run it on 2 ranks\n");
    MPI_Finalize();
    return 2;
  }
  if (rank == 0) std::printf("| bytes | one-way time (us) | rate (GB/s) |\n|---|---|---|\n");
  for (int bytes : {8, 64, 512, 4096, 32768, 262144, 2097152}) {
    std::vector<char> buf(static_cast<size_t>(bytes), 1);
    const int reps = bytes < 65536 ? 2000 : 200;
    double best = 1e30;
    for (int round = 0; round < 5; ++round) {
      MPI_Barrier(MPI_COMM_WORLD);
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < reps; ++i) {
        if (rank == 0) {
          MPI_Send(buf.data(), bytes, MPI_CHAR, 1, 0, MPI_COMM_WORLD);
          MPI_Recv(buf.data(), bytes, MPI_CHAR, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        } else {
          MPI_Recv(buf.data(), bytes, MPI_CHAR, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          MPI_Send(buf.data(), bytes, MPI_CHAR, 0, 0, MPI_COMM_WORLD);
        }
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, t / reps / 2.0);
    }
    if (rank == 0) std::printf("| %d | %.2f | %.2f |\n", bytes, 1e6 * best, bytes / best * 1e-9);
  }
  // the global dt vote's cost: an allreduce of one (dt, id) pair
  double best = 1e30;
  for (int round = 0; round < 5; ++round) {
    MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = std::chrono::steady_clock::now();
    double v[2] = {1.0 * rank, 2.0}, w[2];
    for (int i = 0; i < 2000; ++i) MPI_Allreduce(v, w, 2, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 2000);
  }
  if (rank == 0) std::printf("allreduce of 2 doubles: %.2f us\n", 1e6 * best);
  MPI_Finalize();
  return 0;
}
