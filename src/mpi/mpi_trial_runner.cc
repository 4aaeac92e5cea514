#include "src/mpi/mpi_trial_runner.h"

#include <exception>
#include <numeric>
#include <stdexcept>
#include <string>

#include "src/mpi/generation_codec.h"
#include "src/mpi/mpi_calls.h"
#include "src/mpi/result_codec.h"
#include "src/mpi/trial_chunks.h"

namespace swarmsense {

namespace {

// Longer than this between two looks for messages, rank 0 itself was away (descheduled,
// stopped): its workers' silence during that time is not counted.
constexpr std::chrono::seconds kRankZeroAway{1};

// "12 s" or "1.5 s".
std::string Seconds(double s) {
  std::string text = std::to_string(s);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text + " s";
}

}  // namespace

MpiTrialRunner::MpiTrialRunner(int ranks, MpiLiveness liveness)
    : ranks_(ranks),
      liveness_(liveness),
      sends_(ranks - 1, MPI_REQUEST_NULL),
      heard_(ranks, Clock::now()) {
  RankFacts facts = GatherRankFacts(0);
  threads_ = std::move(facts.threads);
  hosts_ = std::move(facts.hosts);
  all_threads_ = std::accumulate(threads_.begin() + 1, threads_.end(), 0);
}

MpiTrialRunner::~MpiTrialRunner() {
  // sends still pending only after an error; MPI_Finalize must not find them active
  for (MPI_Request& request : sends_)
    if (request != MPI_REQUEST_NULL) MPI_Request_free(&request);
}

std::vector<TrialResult> MpiTrialRunner::Run(std::span<const Genome> genomes,
                                             std::span<const uint64_t> seeds) {
  // an error in the middle of a generation must end the job: the workers wait on rank 0
  try {
    return ServeGeneration(genomes, seeds);
  } catch (const std::exception& e) {
    AbortJob(std::string("error: ") + e.what());
  }
}

void MpiTrialRunner::SendToWorkers() {
  for (int rank = 1; rank < ranks_; ++rank)
    CheckMpi(MPI_Isend(message_.data(), static_cast<int>(message_.size()), MPI_CHAR, rank,
                       kTagGeneration, MPI_COMM_WORLD, &sends_[rank - 1]),
             "sending the generation");
  last_.broadcast_bytes = (ranks_ - 1) * static_cast<int64_t>(message_.size());
}

void MpiTrialRunner::AwaitSends() {
  // each send completes once its worker has taken the message
  Backoff backoff;
  const Clock::time_point start = Clock::now();
  for (int rank = 1; rank < ranks_; ++rank) {
    for (int done = 0;;) {
      CheckMpi(MPI_Test(&sends_[rank - 1], &done, MPI_STATUS_IGNORE), "sending the generation");
      if (done) break;
      if (std::chrono::duration<double>(Clock::now() - start).count() > liveness_.timeout_s)
        AbortSilent(rank, "took no message");
      backoff.Sleep();
    }
  }
}

void MpiTrialRunner::Listen() {
  const Clock::time_point now = Clock::now();
  // rank 0 was away since its last look: nobody could be heard meanwhile, so count afresh
  if (now - last_listen_ > kRankZeroAway)
    for (int rank = 1; rank < ranks_; ++rank) heard_[rank] = now;
  last_listen_ = now;
}

void MpiTrialRunner::CheckSilence(const std::vector<char>& awaited) {
  // rank 0 itself may have been away since the look that found nothing
  Listen();
  const Clock::time_point now = Clock::now();
  for (int rank = 1; rank < ranks_; ++rank)
    if (awaited[rank] &&
        std::chrono::duration<double>(now - heard_[rank]).count() > liveness_.timeout_s)
      AbortSilent(rank, "sent nothing");
}

void MpiTrialRunner::AbortSilent(int rank, const char* doing) const {
  const std::string timeout = Seconds(liveness_.timeout_s);
  AbortJob("rank " + std::to_string(rank) + " on host " + hosts_[rank] + " " + doing + " for " +
           timeout + " while rank 0 waited for its trials (--mpi-timeout " +
           timeout.substr(0, timeout.size() - 2) + "): it is stopped, hung or cut off");
}

std::vector<TrialResult> MpiTrialRunner::ServeGeneration(std::span<const Genome> genomes,
                                                         std::span<const uint64_t> seeds) {
  last_ = GenerationTraffic{};
  message_ = EncodeGeneration(genomes, seeds);
  SendToWorkers();
  std::vector<TrialResult> results(genomes.size() * seeds.size());
  TrialChunkQueue queue(static_cast<int>(results.size()), all_threads_);
  // every worker is awaited until it has been told the generation is done
  std::vector<char> awaited(ranks_, 1);
  awaited[0] = 0;
  last_listen_ = Clock::now();
  for (int rank = 1; rank < ranks_; ++rank) heard_[rank] = last_listen_;
  Backoff backoff;
  for (int working = ranks_ - 1; working > 0;) {
    // the next message from any worker; while there is none, who has been silent too long
    Listen();
    MPI_Status status;
    int found = 0;
    CheckMpi(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &found, &status),
             "waiting for trial results");
    if (!found) {
      CheckSilence(awaited);
      backoff.Sleep();
      continue;
    }
    backoff.Reset();
    const int rank = status.MPI_SOURCE;
    const std::vector<char> bytes =
        ReceiveBytesWithoutSpinning(rank, status.MPI_TAG, "receiving trial results");
    heard_[rank] = Clock::now();
    if (status.MPI_TAG == kTagHeartbeat) {
      ++last_.heartbeats;
      continue;
    }
    if (status.MPI_TAG != kTagResults)
      throw std::runtime_error("rank " + std::to_string(rank) + " sent a message with tag " +
                               std::to_string(status.MPI_TAG));
    DecodeTrialResults(bytes, seeds, results);
    last_.result_bytes += static_cast<int64_t>(bytes.size());
    // the worker's next chunk, or an empty one: done
    const TrialRange chunk = queue.Next(threads_[rank]);
    const int64_t range[2] = {chunk.begin, chunk.end};
    CheckMpi(MPI_Send(range, 2, MPI_INT64_T, rank, kTagChunk, MPI_COMM_WORLD),
             "sending a chunk of trials");
    last_.chunk_bytes += sizeof(range);
    if (chunk.empty()) {
      --working;
      awaited[rank] = 0;
    } else {
      ++last_.chunks;
    }
  }
  AwaitSends();
  return results;
}

std::string MpiTrialRunner::Describe() const {
  std::string threads;
  for (int rank = 1; rank < ranks_; ++rank) {
    if (rank > 1) threads += '+';
    threads += std::to_string(threads_[rank]);
  }
  return "mpi: " + std::to_string(ranks_ - 1) + " workers (ranks 1-" + std::to_string(ranks_ - 1) +
         "), threads " + threads + ", timeout " + Seconds(liveness_.timeout_s);
}

std::string MpiTrialRunner::LastRunNote() const {
  return "network: " + std::to_string(last_.total()) + " bytes (broadcast " +
         std::to_string(last_.broadcast_bytes) + ", chunk assignments " +
         std::to_string(last_.chunk_bytes) + ", results " + std::to_string(last_.result_bytes) +
         "), " + std::to_string(last_.chunks) + " chunks, " + std::to_string(last_.heartbeats) +
         " heartbeats";
}

void MpiTrialRunner::ReleaseWorkers(int exit_code) {
  message_ = EncodeStop(exit_code);
  SendToWorkers();
  AwaitSends();
}

}  // namespace swarmsense
