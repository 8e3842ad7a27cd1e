#include "common/comm.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#ifdef CAPSFLOW_HAVE_MPI
#include <mpi.h>
#endif

namespace capsflow::comm {

namespace {
bool g_active = false;
int g_rank = 0, g_size = 1;
#ifdef CAPSFLOW_HAVE_MPI
std::streambuf* g_out = nullptr;  // the real buffers of a silenced rank
std::streambuf* g_err = nullptr;

class NullBuf : public std::streambuf {
protected:
  int overflow(int c) override { return c == EOF ? 0 : c; }
};
NullBuf g_null;

// Environment variables an MPI launcher sets in the processes it starts (Open MPI, MPICH/PMI, PMIx, Slurm).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}
#endif
}  // namespace

bool built_with_mpi() {
#ifdef CAPSFLOW_HAVE_MPI
  return true;
#else
  return false;
#endif
}

void init(int* argc, char*** argv) {
#ifdef CAPSFLOW_HAVE_MPI
  if (g_active || !launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  if (g_rank != 0) {
    g_out = std::cout.rdbuf(&g_null);
    g_err = std::cerr.rdbuf(&g_null);
  }
#else
  (void)argc;
  (void)argv;
#endif
}

void finalize() {
#ifdef CAPSFLOW_HAVE_MPI
  if (!g_active) return;
  if (g_out) std::cout.rdbuf(g_out);
  if (g_err) std::cerr.rdbuf(g_err);
  MPI_Finalize();
  g_active = false;
#endif
}

bool g_collective_error = false;
void mark_collective_error() { g_collective_error = true; }
bool collective_error() { return g_collective_error; }

bool active() { return g_active; }
int rank() { return g_rank; }
int size() { return g_size; }

void barrier() {
#ifdef CAPSFLOW_HAVE_MPI
  if (g_active) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void abort(int code, const std::string& message) {
  // Rank 0 first: when every rank fails alike (a bad scene), its message and abort are the only ones.
  if (g_rank != 0) std::this_thread::sleep_for(std::chrono::seconds(2));
  std::fprintf(stderr, "capsflow (rank %d of %d): %s\n", g_rank, g_size, message.c_str());
  std::fflush(stderr);
#ifdef CAPSFLOW_HAVE_MPI
  if (g_active) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

double max(double x) {
#ifdef CAPSFLOW_HAVE_MPI
  if (g_active) MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
#endif
  return x;
}

double sum(double x) {
#ifdef CAPSFLOW_HAVE_MPI
  if (g_active) MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
#endif
  return x;
}

void sum_in_place(double* x, long n) {
#ifdef CAPSFLOW_HAVE_MPI
  if (g_active && n > 0) MPI_Allreduce(MPI_IN_PLACE, x, int(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
#else
  (void)x;
  (void)n;
#endif
}

long long world_handle() {
#ifdef CAPSFLOW_HAVE_MPI
  return (long long)(MPI_COMM_WORLD);  // (Open MPI: a pointer; MPICH: an int)
#else
  return 0;
#endif
}

}  // namespace capsflow::comm
