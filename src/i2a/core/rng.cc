#include "i2a/core/rng.h"

#include <cmath>
#include <stdexcept>

namespace i2a {
namespace {

// splitmix64 finaliser: spreads a seed so nearby seeds give unrelated streams
uint64_t Mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Rng::Rng(uint64_t seed) : seed_(seed), engine_(Mix(seed)) {}

double Rng::Uniform(double lo, double hi) {
  // 53 random mantissa bits give a double in [0, 1)
  double unit = static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * unit;
}

int64_t Rng::UniformInt(int64_t lo, int64_t hi) {
  if (hi < lo) throw std::invalid_argument("Rng::UniformInt: empty range");
  uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
  if (span == 0) return static_cast<int64_t>(Next());  // the full 64-bit range
  // rejection sampling keeps every value equally likely
  uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  uint64_t x;
  do {
    x = Next();
  } while (x >= limit);
  return lo + static_cast<int64_t>(x % span);
}

bool Rng::Bernoulli(double p) { return Uniform(0.0, 1.0) < p; }

size_t Rng::Weighted(const std::vector<double>& weights) {
  double total = 0;
  for (double w : weights) total += w;
  if (weights.empty() || !(total > 0)) throw std::invalid_argument("Rng::Weighted: no weight");
  double r = Uniform(0.0, total);
  for (size_t i = 0; i < weights.size(); ++i) {
    if (r < weights[i]) return i;
    r -= weights[i];
  }
  return weights.size() - 1;
}

Rng Rng::Fork(std::string_view name) const {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a of the name
  for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return Rng(Mix(seed_ ^ h));
}

}  // namespace i2a
