#include "src/mpi/mpi_calls.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace swarmsense {

void Backoff::Sleep() {
  std::this_thread::sleep_for(std::chrono::microseconds(delay_us_));
  delay_us_ = std::min(delay_us_ * 2, 250);
}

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

std::vector<char> ReceiveBytesWithoutSpinning(int source, int tag, const char* what) {
  // the message's size once it is there, then the message
  Backoff backoff;
  MPI_Status status;
  for (int found = 0; !found;) {
    CheckMpi(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &found, &status), what);
    if (!found) backoff.Sleep();
  }
  int size = 0;
  CheckMpi(MPI_Get_count(&status, MPI_CHAR, &size), what);
  std::vector<char> bytes(size);
  CheckMpi(MPI_Recv(bytes.data(), size, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
                    MPI_STATUS_IGNORE),
           what);
  return bytes;
}

void BroadcastFromRankZero(void* data, int count, MPI_Datatype type, const char* what) {
  MPI_Request request;
  CheckMpi(MPI_Ibcast(data, count, type, 0, MPI_COMM_WORLD, &request), what);
  WaitWithoutSpinning(&request, what);
}

RankFacts GatherRankFacts(int threads) {
  int rank = 0, size = 1;
  CheckMpi(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
  CheckMpi(MPI_Comm_size(MPI_COMM_WORLD, &size), "MPI_Comm_size");
  char host[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  CheckMpi(MPI_Get_processor_name(host, &length), "MPI_Get_processor_name");
  // fixed-size names and one int per rank, on rank 0
  RankFacts facts;
  std::vector<char> hosts(rank == 0 ? size * MPI_MAX_PROCESSOR_NAME : 0);
  if (rank == 0) facts.threads.resize(size);
  CheckMpi(MPI_Gather(&threads, 1, MPI_INT, facts.threads.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
           "MPI_Gather (worker threads)");
  CheckMpi(MPI_Gather(host, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, hosts.data(), MPI_MAX_PROCESSOR_NAME,
                      MPI_CHAR, 0, MPI_COMM_WORLD),
           "MPI_Gather (host names)");
  for (int r = 0; rank == 0 && r < size; ++r) {
    const char* name = hosts.data() + r * MPI_MAX_PROCESSOR_NAME;
    facts.hosts.emplace_back(name, strnlen(name, MPI_MAX_PROCESSOR_NAME));
  }
  return facts;
}

}  // namespace swarmsense
