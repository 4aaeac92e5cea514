#include "src/mpi/mpi_trial_worker.h"

#include <mpi.h>

#include <exception>
#include <string>
#include <vector>

#include "src/eval/evaluator.h"
#include "src/mpi/mpi_calls.h"
#include "src/mpi/mpi_protocol.h"
#include "src/mpi/result_codec.h"
#include "src/mpi/trial_chunks.h"

namespace swarmsense {

namespace {

// One generation's genomes and seeds, as rank 0 broadcast them.
struct Generation {
  std::vector<Genome> genomes;
  std::vector<uint64_t> seeds;
};

Generation ReceiveGeneration(const GenerationHeader& header) {
  std::vector<double> genes(header.genomes * header.genes);
  BroadcastFromRankZero(genes.data(), static_cast<int>(genes.size()), MPI_DOUBLE,
                        "broadcast of the genomes");
  Generation generation;
  generation.seeds.resize(header.samples);
  BroadcastFromRankZero(generation.seeds.data(), static_cast<int>(header.samples), MPI_UINT64_T,
                        "broadcast of the seeds");
  for (int64_t g = 0; g < header.genomes; ++g)
    generation.genomes.emplace_back(genes.begin() + g * header.genes,
                                    genes.begin() + (g + 1) * header.genes);
  return generation;
}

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
int ServeGenerations(const Scenario& scenario, ThreadPool& pool) {
  // rank 0 learns how many threads this rank has
  const int threads = pool.size();
  CheckMpi(MPI_Gather(&threads, 1, MPI_INT, nullptr, 0, MPI_INT, 0, MPI_COMM_WORLD),
           "MPI_Gather (worker threads)");
  Evaluator evaluator(scenario, pool);
  for (;;) {
    GenerationHeader header;
    BroadcastFromRankZero(&header, 4, MPI_INT64_T, "broadcast of the generation header");
    if (header.kind == GenerationHeader::kStop) return static_cast<int>(header.genomes);
    const Generation generation = ReceiveGeneration(header);
    // chunks until rank 0 has none left for this generation
    std::vector<char> results;
    for (TrialRange chunk = RequestChunk(results); !chunk.empty(); chunk = RequestChunk(results))
      results = EncodeTrialResults(
          chunk.begin,
          evaluator.RunSlice(generation.genomes, generation.seeds, chunk.begin, chunk.size()));
  }
}

}  // namespace

int ServeTrials(const Scenario& scenario, ThreadPool& pool) {
  // an error here must end the job: rank 0 would wait for this rank's results forever
  try {
    return ServeGenerations(scenario, pool);
  } catch (const std::exception& e) {
    AbortJob(std::string("error: ") + e.what());
  }
}

}  // namespace swarmsense
