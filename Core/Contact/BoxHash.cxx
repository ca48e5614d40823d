// Filing boxes under the cells they cover: a stable counting sort by bucket.
#include "BoxHash.h"

#include <cmath>

namespace cloth
{

namespace
{
bool finiteBox(const Bounds& b)
{
  return isFinite(b.low) && isFinite(b.high);
}

/// A box's cells per axis when its longest side is `cells` cells: boxes up to
/// this many cells long keep the cell; a longer one widens it for all.
constexpr double LongestBoxInCells = 8.0;
} // namespace

BoxHash::Key BoxHash::keyOf(const Vec3& p) const
{
  // Clamped far beyond any cloth, so that the cast stays defined.
  auto index = [&](double v) {
    return static_cast<std::int64_t>(std::floor(std::clamp(v * InverseCell, -1e15, 1e15)));
  };
  return { index(p.x), index(p.y), index(p.z) };
}

void BoxHash::build(double cell)
{
  double longest = 0.0;
  for (const Bounds& b : Boxes)
  {
    if (finiteBox(b))
    {
      longest = std::max({ longest, b.high.x - b.low.x, b.high.y - b.low.y, b.high.z - b.low.z });
    }
  }
  Cell = std::max(cell, longest / LongestBoxInCells);
  InverseCell = 1.0 / Cell;

  const std::size_t n = Boxes.size();
  FirstCell.resize(n);
  std::vector<Key>& lastCell = LastCell;
  lastCell.resize(n);
  std::size_t entries = 0;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!finiteBox(Boxes[k]))
    {
      FirstCell[k] = { 0, 0, 0 };
      lastCell[k] = { 0, 0, -1 }; // no cell
      continue;
    }
    FirstCell[k] = keyOf(Boxes[k].low);
    lastCell[k] = keyOf(Boxes[k].high);
    entries += static_cast<std::size_t>((lastCell[k].i - FirstCell[k].i + 1) *
      (lastCell[k].j - FirstCell[k].j + 1) * (lastCell[k].k - FirstCell[k].k + 1));
  }
  std::size_t buckets = 1;
  while (buckets < 2 * entries)
  {
    buckets *= 2;
  }
  Mask = buckets - 1;
  Start.assign(buckets + 1, 0);
  auto forEachCellOf = [&](std::size_t k, auto&& visit) {
    for (std::int64_t i = FirstCell[k].i; i <= lastCell[k].i; ++i)
    {
      for (std::int64_t j = FirstCell[k].j; j <= lastCell[k].j; ++j)
      {
        for (std::int64_t l = FirstCell[k].k; l <= lastCell[k].k; ++l)
        {
          visit(Key{ i, j, l });
        }
      }
    }
  };
  for (std::size_t k = 0; k < n; ++k)
  {
    forEachCellOf(k, [&](const Key& c) { ++Start[bucketOf(c) + 1]; });
  }
  for (std::size_t b = 0; b < buckets; ++b)
  {
    Start[b + 1] += Start[b];
  }
  EntryBox.resize(entries);
  EntryCell.resize(entries);
  std::vector<std::uint32_t> next(Start.begin(), Start.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
  {
    forEachCellOf(k, [&](const Key& c) {
      const std::uint32_t e = next[bucketOf(c)]++;
      EntryBox[e] = static_cast<std::uint32_t>(k);
      EntryCell[e] = c;
    });
  }
}

} // namespace cloth
