// The MPI calls rank 0 and its workers share: every return code checked, and waits that do
// not spin.
//
// Open MPI's blocking calls busy-poll a core while they wait; rank 0 waits through every
// generation, so on a machine with one core per rank that would take a core from the trials.
// These waits test the request and sleep in between (10 us doubling to 250 us).
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

namespace swarmsense {

// Sleeps a little longer each time nothing has happened yet (10 us doubling to 250 us).
class Backoff {
 public:
  void Sleep();
  void Reset() { delay_us_ = 10; }

 private:
  int delay_us_ = 10;
};

// Prints "swarmsense: rank R: <message>; ending the job ..." and ends every rank of the job
// (MPI_Abort, exit code 1): for failures in the middle of a generation, where the other ranks
// wait for messages this one will never send.
[[noreturn]] void AbortJob(const std::string& message);

// AbortJob with MPI's message for `rc`, naming `what`, unless `rc` is MPI_SUCCESS.
void CheckMpi(int rc, const char* what);

// Waits until `request` completes, sleeping while it is pending.
void WaitWithoutSpinning(MPI_Request* request, const char* what);

// Waits for a message with `tag` from `source` (or MPI_ANY_SOURCE), sleeping while there is
// none, and receives it as bytes.
std::vector<char> ReceiveBytesWithoutSpinning(int source, int tag, const char* what);

// Broadcasts `count` values of `type` at `data` from rank 0 (a collective).
void BroadcastFromRankZero(void* data, int count, MPI_Datatype type, const char* what);

// Every rank's thread count and host name, on rank 0 (a collective at start; the other ranks
// get empty lists).
struct RankFacts {
  std::vector<int> threads;        // per rank
  std::vector<std::string> hosts;  // per rank: MPI_Get_processor_name
};
RankFacts GatherRankFacts(int threads);

}  // namespace swarmsense
