// Reproducible random numbers: std::mt19937_64 bits, own conversions, splitmix64 seeding.
#include "skylink/mobility/random.hpp"

#include <limits>

namespace skylink {

std::size_t Rng::uniform_index(std::size_t n) {
  // Accept only draws below the largest multiple of n, so every residue is equally likely.
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - (max % range + 1) % range;  // largest multiple of n, - 1
  std::uint64_t bits = next_u64();
  while (bits > limit) bits = next_u64();
  return static_cast<std::size_t>(bits % range);
}

// Steele, Lea, Flood, OOPSLA 2014: state += golden gamma, then the variant-13 mix.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t Rng::derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ stream);
}

}  // namespace skylink
