// What every family of the generator draws with: a random stream read through the raw 64-bit
// generator only (so that a suite is the same whatever the standard library's distributions do),
// the per-scene seed, and the tally of why candidates were refused.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace segman::generator {

/// Random numbers from the raw 64-bit stream only, so that a suite is the same whatever the
/// standard library's distributions do.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double between(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<std::size_t>(below(static_cast<int>(i)))]);
  }

 private:
  std::mt19937_64 engine_;
};

/// SplitMix64: decorrelates the per-scene seeds of one suite seed.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The stream of scene `index` of the suite seeded `seed`.
inline Draw scene_draw(std::uint64_t seed, int index) { return Draw(mix(mix(seed) ^ static_cast<std::uint64_t>(index))); }

/// Why candidates were refused, counted, for the message when a scene cannot be made.
struct Refusals {
  std::map<std::string, int> counts;
  void add(const std::string& why) { ++counts[why]; }
  std::string most_common() const {
    std::string best;
    int n = 0;
    for (const auto& [why, k] : counts)
      if (k > n) best = why, n = k;
    return best.empty() ? "no candidate" : fmt::format("{} ({} of the candidates)", best, n);
  }
};

}  // namespace segman::generator
