#include "src/mpi/mpi_calls.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace swarmsense {

namespace {

// Sleeps a little longer each time nothing has happened yet.
class Backoff {
 public:
  void Sleep() {
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us_));
    delay_us_ = std::min(delay_us_ * 2, 250);
  }

 private:
  int delay_us_ = 10;
};

}  // namespace

void AbortJob(const std::string& message) {
  int rank = -1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::fprintf(stderr,
               "swarmsense: rank %d: %s; ending the job (continue the run from its last "
               "complete generation with `swarmsense evolve --resume RUN_DIR`)\n",
               rank, message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();  // MPI_Abort does not return
}

void CheckMpi(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  AbortJob(std::string("MPI error in ") + what + ": " + std::string(text, length));
}

void WaitWithoutSpinning(MPI_Request* request, const char* what) {
  Backoff backoff;
  for (int done = 0;;) {
    CheckMpi(MPI_Test(request, &done, MPI_STATUS_IGNORE), what);
    if (done) return;
    backoff.Sleep();
  }
}

MPI_Status ProbeWithoutSpinning(int tag, const char* what) {
  Backoff backoff;
  MPI_Status status;
  for (int found = 0;;) {
    CheckMpi(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &found, &status), what);
    if (found) return status;
    backoff.Sleep();
  }
}

void BroadcastFromRankZero(void* data, int count, MPI_Datatype type, const char* what) {
  MPI_Request request;
  CheckMpi(MPI_Ibcast(data, count, type, 0, MPI_COMM_WORLD, &request), what);
  WaitWithoutSpinning(&request, what);
}

}  // namespace swarmsense
