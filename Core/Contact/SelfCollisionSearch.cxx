// The grid's triangles and edges, their boxes, and the candidate pairs the
// box hash finds among them.
#include "SelfCollisionSearch.h"

#include "ClosestPoints.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace cloth
{

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
const Bounds NoBox{ { NaN, NaN, NaN }, { NaN, NaN, NaN } };

Bounds grown(Bounds b, double margin)
{
  b.low -= Vec3{ margin, margin, margin };
  b.high += Vec3{ margin, margin, margin };
  return b;
}

/// Where the vertices are at the two ends of what a box covers: one
/// configuration (start == end) or a step.
struct Ends
{
  const double *x0, *y0, *z0;
  const double *x1, *y1, *z1;
  Vec3 shift; // subtracted from the end positions

  Vec3 start(std::size_t p) const { return { x0[p], y0[p], z0[p] }; }
  Vec3 end(std::size_t p) const { return Vec3{ x1[p], y1[p], z1[p] } - shift; }
};

template <std::size_t N>
Bounds boxOf(const std::array<std::uint32_t, N>& vertices, const Ends& at, double margin)
{
  Bounds b{ at.start(vertices[0]), at.start(vertices[0]) };
  for (std::uint32_t v : vertices)
  {
    b = merged(b, { at.start(v), at.start(v) });
    b = merged(b, { at.end(v), at.end(v) });
  }
  return grown(b, margin);
}

/// The longest edge at the start positions, m: the cell of the box hash.
double longestEdge(const std::vector<std::array<std::uint32_t, 2>>& edges, const Ends& at)
{
  double longest = 0.0;
  for (const auto& e : edges)
  {
    const double length = norm(at.start(e[0]) - at.start(e[1]));
    if (std::isfinite(length))
    {
      longest = std::max(longest, length);
    }
  }
  return longest;
}
} // namespace

bool gridNeighbours(const ClothGrid& g, std::size_t p, std::size_t q)
{
  const long long nx = g.nx;
  const long long di = static_cast<long long>(p) / nx - static_cast<long long>(q) / nx;
  const long long dj = static_cast<long long>(p) % nx - static_cast<long long>(q) % nx;
  return std::llabs(di) <= 2 && std::llabs(dj) <= 2;
}

void SelfCollisionSearch::buildPrimitives(const ClothState& s)
{
  if (Particles == s.size())
  {
    return;
  }
  const ClothGrid& g = s.grid;
  Triangles.clear();
  Edges.clear();
  for (int i = 0; i < g.ny; ++i)
  {
    for (int j = 0; j < g.nx; ++j)
    {
      const auto p = static_cast<std::uint32_t>(g.index(i, j));
      if (j + 1 < g.nx && s.linked(p, p + 1))
      {
        Edges.push_back({ p, p + 1 });
      }
      if (i + 1 < g.ny && s.linked(p, p + static_cast<std::uint32_t>(g.nx)))
      {
        Edges.push_back({ p, p + static_cast<std::uint32_t>(g.nx) });
      }
    }
  }
  forEachCell(s, [&](const std::size_t c[4]) {
    const std::uint32_t a = static_cast<std::uint32_t>(c[0]), b = static_cast<std::uint32_t>(c[1]),
                        d = static_cast<std::uint32_t>(c[2]), e = static_cast<std::uint32_t>(c[3]);
    Triangles.push_back({ a, b, d });
    Triangles.push_back({ a, d, e });
    Edges.push_back({ a, d }); // the diagonal the two triangles share
  });
  Particles = s.size();
}

void SelfCollisionSearch::findNear(const ClothState& s, double margin)
{
  // A step that goes nowhere: every box is of one configuration.
  findSwept(s, s.x.data(), s.y.data(), s.z.data(), margin);
}

void SelfCollisionSearch::findSwept(
  const ClothState& s, const double* x0, const double* y0, const double* z0, double margin)
{
  buildPrimitives(s);
  const std::size_t n = s.size();
  Vec3 mean{};
  std::size_t counted = 0;
  for (std::size_t p = 0; p < n; ++p)
  {
    if (s.isPresent(p))
    {
      mean += Vec3{ s.x[p] - x0[p], s.y[p] - y0[p], s.z[p] - z0[p] };
      ++counted;
    }
  }
  const Vec3 shift = counted > 0 ? (1.0 / static_cast<double>(counted)) * mean : Vec3{};
  const Ends at{ x0, y0, z0, s.x.data(), s.y.data(), s.z.data(), shift };
  std::vector<Bounds>& vertexTriangleBoxes = VertexTriangleHash.boxes();
  vertexTriangleBoxes.resize(n + Triangles.size());
  for (std::size_t p = 0; p < n; ++p)
  {
    vertexTriangleBoxes[p] =
      s.isPresent(p) ? boxOf(std::array<std::uint32_t, 1>{ static_cast<std::uint32_t>(p) }, at, margin) : NoBox;
  }
  for (std::size_t t = 0; t < Triangles.size(); ++t)
  {
    vertexTriangleBoxes[n + t] = boxOf(Triangles[t], at, margin);
  }
  std::vector<Bounds>& edgeBoxes = EdgeHash.boxes();
  edgeBoxes.resize(Edges.size());
  for (std::size_t e = 0; e < Edges.size(); ++e)
  {
    edgeBoxes[e] = boxOf(Edges[e], at, margin);
  }
  search(s, longestEdge(Edges, at) + 2.0 * margin);
}

void SelfCollisionSearch::search(const ClothState& s, double cell)
{
  const ClothGrid& g = s.grid;
  const std::size_t n = s.size();
  auto neighbours = [&](std::uint32_t p, std::uint32_t q) { return gridNeighbours(g, p, q); };
  // A cell no smaller than a thousandth of the sheet's spacing: a cloth whose
  // edges all collapsed to a point still gets a finite table.
  cell = std::max(cell, 1e-3 * g.spacing);

  std::vector<std::uint8_t>& groups = VertexTriangleHash.groups();
  groups.resize(n + Triangles.size());
  std::fill(groups.begin(), groups.begin() + static_cast<long>(n), 0);
  std::fill(groups.begin() + static_cast<long>(n), groups.end(), 1);
  VertexTriangleHash.build(cell);
  // Vertices come first: in a pair (k, l), k is the vertex, l - n the triangle.
  VertexTriangleHash.overlappingPairs(true, [&](std::uint32_t v, std::uint32_t l) {
    const auto& t = Triangles[l - n];
    return !neighbours(v, t[0]) && !neighbours(v, t[1]) && !neighbours(v, t[2]);
  }, PointTriangle);
  for (auto& pair : PointTriangle)
  {
    pair.second -= static_cast<std::uint32_t>(n);
  }

  EdgeHash.groups().assign(Edges.size(), 0);
  EdgeHash.build(cell);
  EdgeHash.overlappingPairs(false, [&](std::uint32_t k, std::uint32_t l) {
    const auto& a = Edges[k];
    const auto& b = Edges[l];
    return !neighbours(a[0], b[0]) && !neighbours(a[0], b[1]) && !neighbours(a[1], b[0]) &&
      !neighbours(a[1], b[1]);
  }, EdgeEdge);
}

std::array<std::uint32_t, 4> SelfCollisionSearch::vertices(std::size_t k) const
{
  if (k < PointTriangle.size())
  {
    const auto& t = Triangles[PointTriangle[k].second];
    return { PointTriangle[k].first, t[0], t[1], t[2] };
  }
  const auto& pair = EdgeEdge[k - PointTriangle.size()];
  return { Edges[pair.first][0], Edges[pair.first][1], Edges[pair.second][0], Edges[pair.second][1] };
}

PrimitivePair SelfCollisionSearch::closest(std::size_t k, const double* x, const double* y, const double* z) const
{
  const std::array<std::uint32_t, 4> v = vertices(k);
  auto at = [&](std::uint32_t p) { return Vec3{ x[p], y[p], z[p] }; };
  PrimitivePair pair{ { v[0], v[1], v[2], v[3] }, {}, {}, 0.0, k >= PointTriangle.size() };
  Vec3 between;
  if (k < PointTriangle.size())
  {
    const TrianglePoint c = closestPointOnTriangle(at(v[0]), at(v[1]), at(v[2]), at(v[3]));
    between = at(v[0]) - c.point;
    pair.weight[0] = 1.0;
    pair.weight[1] = -c.weight[0];
    pair.weight[2] = -c.weight[1];
    pair.weight[3] = -c.weight[2];
  }
  else
  {
    const SegmentPoints c = closestPointsOfSegments(at(v[0]), at(v[1]), at(v[2]), at(v[3]));
    between = c.onP - c.onQ;
    pair.weight[0] = 1.0 - c.s;
    pair.weight[1] = c.s;
    pair.weight[2] = -(1.0 - c.t);
    pair.weight[3] = -c.t;
  }
  pair.distance = norm(between);
  pair.normal = pair.distance > 0.0 ? (1.0 / pair.distance) * between : Vec3{};
  return pair;
}

} // namespace cloth
