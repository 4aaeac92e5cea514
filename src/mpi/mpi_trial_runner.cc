#include "src/mpi/mpi_trial_runner.h"

#include <mpi.h>

#include <exception>
#include <numeric>
#include <stdexcept>
#include <string>

#include "src/mpi/mpi_calls.h"
#include "src/mpi/mpi_protocol.h"
#include "src/mpi/result_codec.h"
#include "src/mpi/trial_chunks.h"

namespace swarmsense {

MpiTrialRunner::MpiTrialRunner(int ranks) : ranks_(ranks), threads_(ranks, 0) {
  const int none = 0;
  CheckMpi(MPI_Gather(&none, 1, MPI_INT, threads_.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
           "MPI_Gather (worker threads)");
  all_threads_ = std::accumulate(threads_.begin() + 1, threads_.end(), 0);
}

void MpiTrialRunner::Broadcast(std::span<const Genome> genomes, std::span<const uint64_t> seeds) {
  // the header, then every genome's genes in one array, then the seeds
  GenerationHeader header;
  header.genomes = static_cast<int64_t>(genomes.size());
  header.genes = genomes.empty() ? 0 : static_cast<int64_t>(genomes[0].size());
  header.samples = static_cast<int64_t>(seeds.size());
  BroadcastFromRankZero(&header, 4, MPI_INT64_T, "broadcast of the generation header");
  std::vector<double> genes;
  genes.reserve(header.genomes * header.genes);
  for (const Genome& genome : genomes) {
    if (static_cast<int64_t>(genome.size()) != header.genes)
      throw std::logic_error("genomes of different lengths in one generation");
    genes.insert(genes.end(), genome.begin(), genome.end());
  }
  BroadcastFromRankZero(genes.data(), static_cast<int>(genes.size()), MPI_DOUBLE,
                        "broadcast of the genomes");
  std::vector<uint64_t> seed_copy(seeds.begin(), seeds.end());
  BroadcastFromRankZero(seed_copy.data(), static_cast<int>(seed_copy.size()), MPI_UINT64_T,
                        "broadcast of the seeds");
  last_.broadcast_bytes =
      (ranks_ - 1) * static_cast<int64_t>(sizeof(header) + genes.size() * sizeof(double) +
                                          seeds.size() * sizeof(uint64_t));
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

std::vector<TrialResult> MpiTrialRunner::ServeGeneration(std::span<const Genome> genomes,
                                                         std::span<const uint64_t> seeds) {
  last_ = GenerationTraffic{};
  Broadcast(genomes, seeds);
  std::vector<TrialResult> results(genomes.size() * seeds.size());
  TrialChunkQueue queue(static_cast<int>(results.size()), all_threads_);
  // serve requests until every worker has been told the generation is done
  std::vector<char> bytes;
  for (int working = ranks_ - 1; working > 0;) {
    const MPI_Status status = ProbeWithoutSpinning(kTagResults, "waiting for trial results");
    int size = 0;
    CheckMpi(MPI_Get_count(&status, MPI_CHAR, &size), "MPI_Get_count (trial results)");
    bytes.resize(size);
    CheckMpi(MPI_Recv(bytes.data(), size, MPI_CHAR, status.MPI_SOURCE, kTagResults, MPI_COMM_WORLD,
                      MPI_STATUS_IGNORE),
             "receiving trial results");
    DecodeTrialResults(bytes, seeds, results);
    last_.result_bytes += size;
    // the worker's next chunk, or an empty one: done
    const TrialRange chunk = queue.Next(threads_[status.MPI_SOURCE]);
    const int64_t range[2] = {chunk.begin, chunk.end};
    CheckMpi(MPI_Send(range, 2, MPI_INT64_T, status.MPI_SOURCE, kTagChunk, MPI_COMM_WORLD),
             "sending a chunk of trials");
    last_.chunk_bytes += sizeof(range);
    if (chunk.empty())
      --working;
    else
      ++last_.chunks;
  }
  return results;
}

std::string MpiTrialRunner::Describe() const {
  std::string threads;
  for (int rank = 1; rank < ranks_; ++rank) {
    if (rank > 1) threads += '+';
    threads += std::to_string(threads_[rank]);
  }
  return "mpi: " + std::to_string(ranks_ - 1) + " workers (ranks 1-" + std::to_string(ranks_ - 1) +
         "), threads " + threads;
}

std::string MpiTrialRunner::LastRunNote() const {
  return "network: " + std::to_string(last_.total()) + " bytes (broadcast " +
         std::to_string(last_.broadcast_bytes) + ", chunk assignments " +
         std::to_string(last_.chunk_bytes) + ", results " + std::to_string(last_.result_bytes) +
         "), " + std::to_string(last_.chunks) + " chunks";
}

void MpiTrialRunner::ReleaseWorkers(int exit_code) {
  GenerationHeader stop;
  stop.kind = GenerationHeader::kStop;
  stop.genomes = exit_code;
  BroadcastFromRankZero(&stop, 4, MPI_INT64_T, "broadcast of the end of the run");
}

}  // namespace swarmsense
