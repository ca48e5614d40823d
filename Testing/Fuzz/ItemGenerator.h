// The random generator of one item (a fuzz input, a parameter case) of a
// seeded run: each item has its own, seeded from the run's seed and the item's
// index, so that one item can be made again without those before it.
#pragma once

#include <cstdint>
#include <random>

namespace cloth
{
namespace fuzz
{

inline std::mt19937_64 itemGenerator(std::uint64_t seed, long long index)
{
  std::seed_seq sequence{ static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
    static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(static_cast<std::uint64_t>(index) >> 32) };
  return std::mt19937_64(sequence);
}

} // namespace fuzz
} // namespace cloth
