// One MPI job, from MPI_Init to MPI_Finalize. Created only for `evolve --mpi`, so the normal
// binary runs without mpirun.
//
// MPI errors on MPI_COMM_WORLD are returned, not fatal, so that every call can be checked and
// end the job with a message (see mpi_calls.h). Only the main thread calls MPI (the trials
// run on worker threads that never do): MPI_THREAD_FUNNELED.
#pragma once

#include <string>
#include <vector>

namespace swarmsense {

class MpiSession {
 public:
  MpiSession();   // MPI_Init_thread
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Every rank's `ok`, indexed by rank (a collective: every rank calls it).
  std::vector<int> AllStatuses(bool ok) const;
  // True on every rank iff every rank's `text` equals rank 0's (a collective).
  bool SameAsRankZero(const std::string& text) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace swarmsense
