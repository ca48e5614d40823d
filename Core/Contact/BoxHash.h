// The broad phase of the self-collision: axis-aligned boxes filed under every
// cubic cell they cover, in a hash table (Teschner et al. 2003, "Optimized
// Spatial Hashing for Collision Detection of Deformable Objects"). Two boxes
// can overlap only if they share a cell; a pair is reported in one cell only
// (the first cell of their common range), so each overlapping pair is found
// once. Building and the search are linear in the cells covered: the cell is
// about a primitive's size, and a box much longer than the others (a fast
// vertex's sweep) widens the cells rather than filling thousands of them.
#pragma once

#include "Obstacle.h"
#include "Parallel.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace cloth
{

class BoxHash
{
public:
  /// The boxes to file (m) and a group tag for each (overlappingPairs), filled
  /// in place by the caller before build(): the hash keeps them, and they are
  /// not copied.
  std::vector<Bounds>& boxes() { return Boxes; }
  std::vector<std::uint8_t>& groups() { return Group; }

  /// Files boxes()[k] under the cells of edge at least `cell` (m, > 0) that it
  /// covers. Boxes that are not finite are left out; groups() must have one
  /// tag per box.
  void build(double cell);

  /// Each pair of overlapping boxes (k < l) from different groups (or of any
  /// groups when !acrossGroupsOnly) for which accept(k, l) holds, appended to
  /// `pairs` in an order that does not depend on the thread count. accept is
  /// called from several threads and must only read.
  template <class Accept>
  void overlappingPairs(bool acrossGroupsOnly, Accept&& accept, std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) const;

  /// The cell edge used, m.
  double cellSize() const { return Cell; }

private:
  struct Key
  {
    std::int64_t i, j, k;
  };
  Key keyOf(const Vec3& p) const;
  std::size_t bucketOf(const Key& c) const
  {
    // Teschner's primes, then mixed (MurmurHash3's finaliser): their XOR
    // alone keeps the low bits of neighbouring cells alike, and a sheet's
    // cells then crowd a few buckets.
    std::uint64_t h = static_cast<std::uint64_t>(c.i) * 73856093ULL ^
      static_cast<std::uint64_t>(c.j) * 19349663ULL ^ static_cast<std::uint64_t>(c.k) * 83492791ULL;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    return static_cast<std::size_t>(h & Mask);
  }
  /// The pairs of one bucket (Start[b] .. Start[b + 1]).
  template <class Accept>
  void bucketPairs(std::size_t b, bool acrossGroupsOnly, Accept& accept,
    std::vector<std::pair<std::uint32_t, std::uint32_t>>& out) const;

  double Cell = 1.0;
  double InverseCell = 1.0;
  std::uint64_t Mask = 0;
  std::vector<Bounds> Boxes;
  std::vector<std::uint8_t> Group;
  std::vector<Key> FirstCell;             // per box: its lowest cell
  std::vector<std::uint32_t> Start;       // bucket b: entries Start[b] .. Start[b + 1] - 1
  std::vector<std::uint32_t> EntryBox;    // entries: the box
  std::vector<Key> EntryCell;             // entries: the cell
  std::vector<Key> LastCell;              // per box: its highest cell (build's workspace)
  mutable std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> Found; // per chunk of buckets
};

template <class Accept>
void BoxHash::bucketPairs(std::size_t b, bool acrossGroupsOnly, Accept& accept,
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& out) const
{
  for (std::uint32_t e = Start[b]; e < Start[b + 1]; ++e)
  {
    const Key& cell = EntryCell[e];
    const std::uint32_t k = EntryBox[e];
    for (std::uint32_t f = e + 1; f < Start[b + 1]; ++f)
    {
      const Key& other = EntryCell[f];
      const std::uint32_t l = EntryBox[f];
      if (other.i != cell.i || other.j != cell.j || other.k != cell.k || (acrossGroupsOnly && Group[k] == Group[l]))
      {
        continue;
      }
      const Bounds& p = Boxes[k];
      const Bounds& q = Boxes[l];
      if (p.low.x > q.high.x || q.low.x > p.high.x || p.low.y > q.high.y || q.low.y > p.high.y ||
        p.low.z > q.high.z || q.low.z > p.high.z)
      {
        continue;
      }
      // Reported in the first cell both cover only.
      const Key& a = FirstCell[k];
      const Key& c = FirstCell[l];
      if (std::max(a.i, c.i) != cell.i || std::max(a.j, c.j) != cell.j || std::max(a.k, c.k) != cell.k)
      {
        continue;
      }
      const std::uint32_t low = std::min(k, l), high = std::max(k, l);
      if (accept(low, high))
      {
        out.emplace_back(low, high);
      }
    }
  }
}

template <class Accept>
void BoxHash::overlappingPairs(
  bool acrossGroupsOnly, Accept&& accept, std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) const
{
  pairs.clear();
  if (Start.size() < 2)
  {
    return;
  }
  const long long buckets = static_cast<long long>(Start.size() - 1);
  constexpr long long Grain = 1024;
  const long long chunks = (buckets + Grain - 1) / Grain;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found(static_cast<std::size_t>(chunks));
  parallelFor(0, chunks, [&](long long chunk) {
    auto& out = found[static_cast<std::size_t>(chunk)];
    const long long last = std::min(buckets, (chunk + 1) * Grain);
    for (long long b = chunk * Grain; b < last; ++b)
    {
      bucketPairs(static_cast<std::size_t>(b), acrossGroupsOnly, accept, out);
    }
  });
  for (const auto& chunk : found)
  {
    pairs.insert(pairs.end(), chunk.begin(), chunk.end());
  }
}

} // namespace cloth
