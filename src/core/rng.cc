#include "src/core/rng.h"

#include <cmath>

namespace swarmsense {

uint64_t MixBits(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

uint64_t DeriveSeed(uint64_t master, RngPurpose purpose, std::initializer_list<uint64_t> ids) {
  // chain the mix over every element of the tuple, its length included
  uint64_t h = MixBits(master ^ 0x5377617266536e73ULL);
  h = MixBits(h ^ static_cast<uint64_t>(purpose));
  for (uint64_t id : ids) h = MixBits(h ^ MixBits(id));
  return MixBits(h ^ ids.size());
}

Rng::Rng(uint64_t seed) {
  // fill the state with SplitMix64, as xoshiro's authors recommend
  uint64_t s = seed;
  for (uint64_t& word : state_) {
    word = MixBits(s);
    s += 0x9e3779b97f4a7c15ULL;
  }
  if ((state_[0] | state_[1] | state_[2] | state_[3]) == 0) state_[0] = 1;
}

static inline uint64_t RotateLeft(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t Rng::NextBits() {
  const uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = RotateLeft(state_[3], 45);
  return result;
}

double Rng::Uniform() { return static_cast<double>(NextBits() >> 11) * 0x1.0p-53; }

double Rng::Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

uint64_t Rng::Below(uint64_t n) {
  // rejection sampling on the top of the range removes modulo bias
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do x = NextBits();
  while (x >= limit);
  return x % n;
}

double Rng::Normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  // polar method: a uniform point in the unit disk gives two independent normals
  double u, v, s;
  do {
    u = Uniform(-1.0, 1.0);
    v = Uniform(-1.0, 1.0);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal_ = v * factor;
  has_spare_normal_ = true;
  return u * factor;
}

}  // namespace swarmsense
