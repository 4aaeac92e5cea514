#include "src/mpi/generation_codec.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace swarmsense {

namespace {

// Appends `count` values at `data` as bytes.
template <typename T>
void PutAll(std::vector<char>& out, const T* data, size_t count) {
  const char* bytes = reinterpret_cast<const char*>(data);
  out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

}  // namespace

std::vector<char> EncodeGeneration(std::span<const Genome> genomes,
                                   std::span<const uint64_t> seeds) {
  GenerationHeader header;
  header.genomes = static_cast<int64_t>(genomes.size());
  header.genes = genomes.empty() ? 0 : static_cast<int64_t>(genomes[0].size());
  header.samples = static_cast<int64_t>(seeds.size());
  std::vector<char> out;
  out.reserve(sizeof(header) + (header.genomes * header.genes + header.samples) * 8);
  PutAll(out, &header, 1);
  for (const Genome& genome : genomes) {
    if (static_cast<int64_t>(genome.size()) != header.genes)
      throw std::logic_error("genomes of different lengths in one generation");
    PutAll(out, genome.data(), genome.size());
  }
  PutAll(out, seeds.data(), seeds.size());
  return out;
}

std::vector<char> EncodeStop(int exit_code) {
  GenerationHeader stop;
  stop.kind = GenerationHeader::kStop;
  stop.genomes = exit_code;
  std::vector<char> out;
  PutAll(out, &stop, 1);
  return out;
}

GenerationMessage DecodeGeneration(std::span<const char> bytes) {
  GenerationMessage m;
  if (bytes.size() < sizeof(GenerationHeader))
    throw std::runtime_error("malformed generation message (" + std::to_string(bytes.size()) +
                             " bytes)");
  std::memcpy(&m.header, bytes.data(), sizeof(GenerationHeader));
  const GenerationHeader& h = m.header;
  // the rest must be exactly the genes and seeds the header announces
  const bool stop = h.kind == GenerationHeader::kStop;
  const bool sane = h.genomes >= 0 && h.genes >= 0 && h.samples >= 0 && h.genomes < (1 << 30) &&
                    h.genes < (1 << 30) && h.samples < (1 << 30);
  const size_t expected =
      sizeof(GenerationHeader) +
      (stop || !sane ? 0 : static_cast<size_t>(h.genomes * h.genes + h.samples) * 8);
  if (!sane && !stop) throw std::runtime_error("malformed generation message (bad header)");
  if (bytes.size() != expected)
    throw std::runtime_error("malformed generation message (" + std::to_string(bytes.size()) +
                             " bytes, the header announces " + std::to_string(expected) + ")");
  if (stop) return m;
  const char* at = bytes.data() + sizeof(GenerationHeader);
  for (int64_t g = 0; g < h.genomes; ++g) {
    Genome genome(h.genes);
    std::memcpy(genome.data(), at, h.genes * sizeof(double));
    at += h.genes * sizeof(double);
    m.genomes.push_back(std::move(genome));
  }
  m.seeds.resize(h.samples);
  std::memcpy(m.seeds.data(), at, h.samples * sizeof(uint64_t));
  return m;
}

}  // namespace swarmsense
