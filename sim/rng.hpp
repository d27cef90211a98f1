// Rng: portable seeded randomness for worlds, placements and trials.
//
// Why our own: the std distributions (uniform_int_distribution, ...) are
// implementation-defined and differ between standard libraries, so a seed
// would give different worlds on different machines. Everything here is
// specified bit for bit:
//   engine   xoshiro256** 1.0 (Blackman & Vigna, "Scrambled linear
//            pseudorandom number generators", 2021), its 256-bit state
//            seeded from the 64-bit seed by splitmix64, as the authors advise;
//   uniform  (x >> 11) * 2^-53: the top 53 bits, exactly representable;
//   below    Lemire, "Fast random integer generation in an interval"
//            (ACM TOMACS 2019): multiply-shift with rejection, unbiased;
//   shuffle  Fisher-Yates from the back, j = below(i + 1).
// Trap: the sequence is part of the contract (golden traces depend on it);
// changing any of these changes every seeded world.
#pragma once

#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

namespace courier {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& word : state_) word = splitmix64(seed);
  }

  // The next raw 64-bit output of xoshiro256**.
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1), a multiple of 2^-53.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }

  // Uniform in [0, n), unbiased. Precondition: n > 0.
  std::uint64_t below(std::uint64_t n) {
    assert(n > 0);
    std::uint64_t low = 0;
    std::uint64_t high = mul_high(next(), n, low);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
      while (low < threshold) high = mul_high(next(), n, low);
    }
    return high;
  }

  // Uniform in [lo, hi], both inclusive. Precondition: lo <= hi.
  int between(int lo, int hi) {
    assert(lo <= hi);
    const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
    return static_cast<int>(lo + static_cast<std::int64_t>(below(span)));
  }

  // Every permutation equally likely (given a perfect engine).
  template <class T>
  void shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i) {
      const auto j = static_cast<std::size_t>(below(i));
      using std::swap;
      swap(items[i - 1], items[j]);
    }
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  // The 128-bit product a * b: returns the high word, stores the low word.
  // Written with 32-bit halves so it needs no compiler extension.
  static std::uint64_t mul_high(std::uint64_t a, std::uint64_t b, std::uint64_t& low) {
    const std::uint64_t a_lo = a & 0xffffffffULL, a_hi = a >> 32;
    const std::uint64_t b_lo = b & 0xffffffffULL, b_hi = b >> 32;
    const std::uint64_t lo_lo = a_lo * b_lo;
    const std::uint64_t hi_lo = a_hi * b_lo;
    const std::uint64_t lo_hi = a_lo * b_hi;
    const std::uint64_t hi_hi = a_hi * b_hi;
    const std::uint64_t cross = (lo_lo >> 32) + (hi_lo & 0xffffffffULL) + lo_hi;
    low = (cross << 32) | (lo_lo & 0xffffffffULL);
    return hi_hi + (hi_lo >> 32) + (cross >> 32);
  }

  std::uint64_t state_[4];
};

}  // namespace courier
