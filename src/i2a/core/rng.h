// The one source of randomness: a seeded generator whose draws are the same on every machine.
//
// std::uniform_*_distribution differ between standard libraries, so draws are computed here from
// the raw 64-bit output of std::mt19937_64, which the standard fixes bit for bit.
//
//   i2a::Rng rng(seed);
//   double x = rng.Uniform(0.25, 0.75);
//   int k = rng.UniformInt(0, 2);          // 0, 1 or 2
//   i2a::Rng child = rng.Fork("distractor");  // an independent stream named by purpose
#pragma once

#include <cstdint>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

namespace i2a {

class Rng {
 public:
  explicit Rng(uint64_t seed);

  // uniform in [lo, hi)
  double Uniform(double lo, double hi);
  // uniform integer in [lo, hi], both ends included
  int64_t UniformInt(int64_t lo, int64_t hi);
  // true with probability p
  bool Bernoulli(double p);
  // an index drawn with the given (non-negative, not all zero) weights
  size_t Weighted(const std::vector<double>& weights);
  // a new generator seeded from this one's seed and a name, independent of draws made so far
  Rng Fork(std::string_view name) const;
  uint64_t seed() const { return seed_; }

  template <typename T>
  const T& Choice(const std::vector<T>& items) {
    return items[static_cast<size_t>(UniformInt(0, static_cast<int64_t>(items.size()) - 1))];
  }
  // Fisher-Yates with this generator's draws
  template <typename T>
  void Shuffle(std::vector<T>& items) {
    for (size_t i = items.size(); i > 1; --i) {
      size_t j = static_cast<size_t>(UniformInt(0, static_cast<int64_t>(i) - 1));
      std::swap(items[i - 1], items[j]);
    }
  }

 private:
  uint64_t Next() { return engine_(); }
  uint64_t seed_;
  std::mt19937_64 engine_;
};

}  // namespace i2a
