#pragma once
// The process group of a run: one process (serial), or the ranks of an MPI job started by mpirun /
// srun. MPI is started only when a launcher started the process (its environment says so), so a
// plain `capsflow ...` never touches MPI and stays exactly the serial program. With MPI, every rank
// runs the same program on the same inputs: ranks other than 0 write no files (write_atomic) and
// print nothing (standard output and error go to a null stream; their errors abort the job).
#include <string>

namespace capsflow::comm {

// Starts MPI if the process was launched by an MPI launcher and the build has MPI; else nothing.
void init(int* argc, char*** argv);
void finalize();
bool built_with_mpi();
bool active();  // MPI started (also with one rank)
int rank();     // 0 when not active
int size();     // 1 when not active
inline bool root() { return rank() == 0; }
void barrier();
// Ends every rank of the job with `code` after printing `message` (rank-prefixed) on this rank's
// stderr; ranks other than 0 wait 2 s first (if rank 0 fails too, its abort ends them).
[[noreturn]] void abort(int code, const std::string& message);
// An error that every rank raises at the same point (the ranks agreed on it, e.g. an interrupt):
// the job may then end normally with its exit code instead of being aborted.
void mark_collective_error();
bool collective_error();
// The largest / the sum over the ranks (a no-op when not active).
double max(double x);
double sum(double x);
void sum_in_place(double* x, long n);  // element-wise over the ranks
// The MPI communicator (MPI_Comm cast to a pointer-sized integer): for the modules that talk MPI.
long long world_handle();

}  // namespace capsflow::comm
