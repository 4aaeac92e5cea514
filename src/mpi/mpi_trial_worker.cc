#include "src/mpi/mpi_trial_worker.h"

#include <mpi.h>

#include <exception>
#include <string>
#include <vector>

#include "src/eval/evaluator.h"
#include "src/mpi/generation_codec.h"
#include "src/mpi/mpi_calls.h"
#include "src/mpi/result_codec.h"
#include "src/mpi/trial_chunks.h"

namespace swarmsense {

namespace {

// Empty kTagHeartbeat messages to rank 0, at most one on its way at a time.
class Heartbeat {
 public:
  explicit Heartbeat(std::chrono::milliseconds period) {
    while_waiting_.period = period;
    while_waiting_.call = [this] { Send(); };
  }
  ~Heartbeat() {
    if (request_ != MPI_REQUEST_NULL) MPI_Request_free(&request_);
  }
  // What the pool's caller does while a chunk runs.
  const WhileWaiting* while_waiting() { return &while_waiting_; }

 private:
  void Send() {
    // the previous one still on its way: rank 0 is busy, and this one adds nothing
    int done = 1;
    if (request_ != MPI_REQUEST_NULL)
      CheckMpi(MPI_Test(&request_, &done, MPI_STATUS_IGNORE), "sending a heartbeat");
    if (!done) return;
    CheckMpi(MPI_Isend(nullptr, 0, MPI_CHAR, 0, kTagHeartbeat, MPI_COMM_WORLD, &request_),
             "sending a heartbeat");
  }
  WhileWaiting while_waiting_;
  MPI_Request request_ = MPI_REQUEST_NULL;
};

// Sends the last chunk's results (the request for the next) and returns the next chunk.
TrialRange RequestChunk(std::vector<char>& results) {
  MPI_Request request;
  CheckMpi(MPI_Isend(results.data(), static_cast<int>(results.size()), MPI_CHAR, 0, kTagResults,
                     MPI_COMM_WORLD, &request),
           "sending trial results");
  WaitWithoutSpinning(&request, "sending trial results");
  int64_t range[2] = {0, 0};
  CheckMpi(MPI_Irecv(range, 2, MPI_INT64_T, 0, kTagChunk, MPI_COMM_WORLD, &request),
           "receiving a chunk of trials");
  WaitWithoutSpinning(&request, "receiving a chunk of trials");
  return TrialRange{static_cast<int>(range[0]), static_cast<int>(range[1])};
}

// Serves generations until released; the exit code rank 0 sent.
int ServeGenerations(const Scenario& scenario, ThreadPool& pool, const MpiLiveness& liveness) {
  // rank 0 learns how many threads this rank has, and its host
  GatherRankFacts(pool.size());
  Evaluator evaluator(scenario, pool);
  Heartbeat heartbeat(liveness.HeartbeatPeriod());
  for (;;) {
    const GenerationMessage generation = DecodeGeneration(
        ReceiveBytesWithoutSpinning(0, kTagGeneration, "receiving the generation"));
    if (generation.header.kind == GenerationHeader::kStop)
      return static_cast<int>(generation.header.genomes);
    // chunks until rank 0 has none left for this generation
    std::vector<char> results;
    for (TrialRange chunk = RequestChunk(results); !chunk.empty(); chunk = RequestChunk(results))
      results = EncodeTrialResults(
          chunk.begin, evaluator.RunSlice(generation.genomes, generation.seeds, chunk.begin,
                                          chunk.size(), heartbeat.while_waiting()));
  }
}

}  // namespace

int ServeTrials(const Scenario& scenario, ThreadPool& pool, const MpiLiveness& liveness) {
  // an error here must end the job: rank 0 would wait for this rank's results forever
  try {
    return ServeGenerations(scenario, pool, liveness);
  } catch (const std::exception& e) {
    AbortJob(std::string("error: ") + e.what());
  }
}

}  // namespace swarmsense
