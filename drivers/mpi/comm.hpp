// crush: the processes of one run (MPI, when crush is built with CRUSH_MPI and started by mpirun or
// srun), behind a small interface: without MPI, or started on its own, there is one process and
// nothing here touches MPI. Collectives on host data only; every call is made by every rank, in
// the same order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace crush {
namespace comm {

// Started by a launcher with more than one process? (its environment says so, before MPI_Init)
bool launched();
void init(int* argc, char*** argv);  // MPI_Init when launched, else nothing
void finalize();
int rank();
int size();
bool distributed();  // size() > 1
bool built_with_mpi();

// Every rank ends the run at once with this exit code (MPI_Abort), after printing `why` once.
[[noreturn]] void abort_all(int code, const std::string& why);

// The largest / the sum over ranks (sum: added in rank order on rank 0, then broadcast: the same
// on every rank).
long long max_all(long long v);
void max_all(std::vector<double>& v);  // each entry its largest over the ranks, in place
long long sum_all(long long v);        // exact
double sum_all(double v);
// every rank's n values, rank after rank (the same result on every rank)
std::vector<double> allgather(const std::vector<double>& mine);
std::vector<std::int64_t> allgather(const std::vector<std::int64_t>& mine);
// rank 0 gets every rank's values, rank after rank (others get an empty vector)
std::vector<double> gather0(const std::vector<double>& mine);
std::vector<std::int64_t> gather0(const std::vector<std::int64_t>& mine);

// One exchange with each peer: send[i] goes to peers[i], recv[i] (sized by the caller) comes from
// it. Messages of doubles, tag 0.
void exchange(const std::vector<int>& peers, const std::vector<std::vector<double>>& send,
              std::vector<std::vector<double>>& recv);

}  // namespace comm
}  // namespace crush
