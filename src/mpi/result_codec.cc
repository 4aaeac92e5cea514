#include "src/mpi/result_codec.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace swarmsense {

namespace {

// Appends the bytes of a trivially copyable value.
template <typename T>
void Put(std::vector<char>& out, const T& value) {
  const char* bytes = reinterpret_cast<const char*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

// Reads values front to back; throws on a message that ends early.
class Reader {
 public:
  explicit Reader(std::span<const char> bytes) : bytes_(bytes) {}
  bool done() const { return at_ == bytes_.size(); }

  template <typename T>
  T Get() {
    T value;
    std::memcpy(&value, Take(sizeof(T)), sizeof(T));
    return value;
  }
  std::string Text(size_t size) { return std::string(Take(size), size); }

 private:
  const char* Take(size_t size) {
    if (bytes_.size() - at_ < size)
      throw std::runtime_error("malformed trial results message (" + std::to_string(bytes_.size()) +
                               " bytes)");
    const char* p = bytes_.data() + at_;
    at_ += size;
    return p;
  }
  std::span<const char> bytes_;
  size_t at_ = 0;
};

}  // namespace

std::vector<char> EncodeTrialResults(int first, std::span<const TrialResult> results) {
  std::vector<char> out;
  for (size_t i = 0; i < results.size(); ++i) {
    const TrialResult& r = results[i];
    Put<int64_t>(out, first + static_cast<int64_t>(i));
    Put<double>(out, r.fitness);
    Put<uint8_t>(out, r.failed ? 1 : 0);
    Put<uint32_t>(out, static_cast<uint32_t>(r.terms.size()));
    for (double term : r.terms) Put<double>(out, term);
    Put<uint32_t>(out, static_cast<uint32_t>(r.failure.size()));
    out.insert(out.end(), r.failure.begin(), r.failure.end());
  }
  return out;
}

int DecodeTrialResults(std::span<const char> bytes, std::span<const uint64_t> seeds,
                       std::span<TrialResult> slots) {
  Reader in(bytes);
  int count = 0;
  for (; !in.done(); ++count) {
    // the slot, then the result's fields in wire order
    const int64_t index = in.Get<int64_t>();
    if (index < 0 || index >= static_cast<int64_t>(slots.size()) || seeds.empty())
      throw std::runtime_error("trial results message names trial " + std::to_string(index) +
                               " of " + std::to_string(slots.size()));
    TrialResult& r = slots[index];
    r.sample = static_cast<int>(index % static_cast<int64_t>(seeds.size()));
    r.seed = seeds[r.sample];
    r.fitness = in.Get<double>();
    r.failed = in.Get<uint8_t>() != 0;
    r.terms.resize(in.Get<uint32_t>());
    for (double& term : r.terms) term = in.Get<double>();
    r.failure = in.Text(in.Get<uint32_t>());
  }
  return count;
}

}  // namespace swarmsense
