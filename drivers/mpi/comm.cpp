#include "mpi/comm.hpp"

#include <cstdio>
#include <cstdlib>

#ifdef CRUSH_HAVE_MPI
#include <mpi.h>
#endif

namespace crush {
namespace comm {

namespace {
int g_rank = 0, g_size = 1;
bool g_init = false;
}  // namespace

bool built_with_mpi() {
#ifdef CRUSH_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool launched() {
  // OpenMPI's mpirun, MPICH/Hydra, Slurm's srun (with PMI/PMIx)
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (const char* e = std::getenv(v); e && std::atoi(e) > 1) return true;
  if (const char* e = std::getenv("SLURM_STEP_NUM_TASKS"); e && std::atoi(e) > 1 && std::getenv("PMIX_RANK")) return true;
  return false;
}

void init(int* argc, char*** argv) {
#ifdef CRUSH_HAVE_MPI
  if (!launched()) return;
  MPI_Init(argc, argv);
  g_init = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
#else
  (void)argc, (void)argv;
#endif
}

void finalize() {
#ifdef CRUSH_HAVE_MPI
  if (g_init) MPI_Finalize();
  g_init = false;
#endif
}

int rank() { return g_rank; }
int size() { return g_size; }
bool distributed() { return g_size > 1; }

void abort_all(int code, const std::string& why) {
  std::fprintf(stderr, "crush: rank %d: %s\n", g_rank, why.c_str());
  std::fflush(stderr);
#ifdef CRUSH_HAVE_MPI
  if (g_init) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

#ifdef CRUSH_HAVE_MPI
long long max_all(long long v) {
  if (!g_init) return v;
  long long r = v;
  MPI_Allreduce(&v, &r, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  return r;
}
void max_all(std::vector<double>& v) {
  if (!g_init || v.empty()) return;
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}
long long sum_all(long long v) {
  if (!g_init) return v;
  long long r = v;
  MPI_Allreduce(&v, &r, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return r;
}
double sum_all(double v) {
  if (!g_init) return v;
  std::vector<double> all = allgather(std::vector<double>{v});
  double s = 0.0;
  for (double x : all) s += x;  // rank order, the same bits on every rank
  return s;
}
namespace {
template <class T>
std::vector<T> gather_impl(const std::vector<T>& mine, MPI_Datatype t, bool all) {
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(g_size), displs(g_size);
  if (all) MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  else MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < g_size; ++r) displs[r] = total, total += counts[r];
  std::vector<T> out((all || g_rank == 0) ? total : 0);
  if (all) MPI_Allgatherv(mine.data(), n, t, out.data(), counts.data(), displs.data(), t, MPI_COMM_WORLD);
  else MPI_Gatherv(mine.data(), n, t, out.data(), counts.data(), displs.data(), t, 0, MPI_COMM_WORLD);
  return out;
}
}  // namespace
std::vector<double> allgather(const std::vector<double>& mine) {
  return g_init ? gather_impl(mine, MPI_DOUBLE, true) : mine;
}
std::vector<std::int64_t> allgather(const std::vector<std::int64_t>& mine) {
  return g_init ? gather_impl(mine, MPI_INT64_T, true) : mine;
}
std::vector<double> gather0(const std::vector<double>& mine) {
  return g_init ? gather_impl(mine, MPI_DOUBLE, false) : mine;
}
std::vector<std::int64_t> gather0(const std::vector<std::int64_t>& mine) {
  return g_init ? gather_impl(mine, MPI_INT64_T, false) : mine;
}
void exchange(const std::vector<int>& peers, const std::vector<std::vector<double>>& send,
              std::vector<std::vector<double>>& recv) {
  if (!g_init) return;
  std::vector<MPI_Request> req(2 * peers.size());
  for (size_t i = 0; i < peers.size(); ++i)
    MPI_Irecv(recv[i].data(), static_cast<int>(recv[i].size()), MPI_DOUBLE, peers[i], 0, MPI_COMM_WORLD, &req[i]);
  for (size_t i = 0; i < peers.size(); ++i)
    MPI_Isend(send[i].data(), static_cast<int>(send[i].size()), MPI_DOUBLE, peers[i], 0, MPI_COMM_WORLD,
              &req[peers.size() + i]);
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}
#else
long long max_all(long long v) { return v; }
void max_all(std::vector<double>&) {}
long long sum_all(long long v) { return v; }
double sum_all(double v) { return v; }
std::vector<double> allgather(const std::vector<double>& mine) { return mine; }
std::vector<std::int64_t> allgather(const std::vector<std::int64_t>& mine) { return mine; }
std::vector<double> gather0(const std::vector<double>& mine) { return mine; }
std::vector<std::int64_t> gather0(const std::vector<std::int64_t>& mine) { return mine; }
void exchange(const std::vector<int>&, const std::vector<std::vector<double>>&, std::vector<std::vector<double>>&) {}
#endif

}  // namespace comm
}  // namespace crush
