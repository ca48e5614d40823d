// Triangle mesh obstacle: validation, pseudonormals, hierarchy and queries.
#include "TriangleMeshObstacle.h"

#include "ClosestPoints.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace cloth
{

namespace
{
constexpr int LeafSize = 4;

Vec3 unitOrZero(const Vec3& v)
{
  const double length = norm(v);
  return length > 0.0 ? (1.0 / length) * v : Vec3{};
}

Bounds triangleBox(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return { { std::min({ a.x, b.x, c.x }), std::min({ a.y, b.y, c.y }), std::min({ a.z, b.z, c.z }) },
    { std::max({ a.x, b.x, c.x }), std::max({ a.y, b.y, c.y }), std::max({ a.z, b.z, c.z }) } };
}

} // namespace

TriangleMeshObstacle::TriangleMeshObstacle(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles)
  : Vertices(std::move(vertices))
{
  const int n = static_cast<int>(Vertices.size());
  Bounds all{ { 1e300, 1e300, 1e300 }, { -1e300, -1e300, -1e300 } };
  for (const Vec3& v : Vertices)
  {
    if (!isFinite(v))
    {
      throw std::invalid_argument("the obstacle mesh has a vertex that is NaN or infinite");
    }
    all = merged(all, { v, v });
  }
  const double extent = n > 0 ? norm(all.high - all.low) : 0.0;
  // Relative to the mesh's size, so the test does not depend on its units.
  const double smallestArea = 1e-12 * extent * extent;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || t[k] >= n)
      {
        throw std::invalid_argument("the obstacle mesh has a triangle with vertex index " +
          std::to_string(t[k]) + ", outside 0.." + std::to_string(n - 1));
      }
    }
    const double twiceArea =
      norm(cross(Vertices[t[1]] - Vertices[t[0]], Vertices[t[2]] - Vertices[t[0]]));
    if (twiceArea > 2.0 * smallestArea)
    {
      Triangles.push_back(t);
    }
    else
    {
      ++Dropped;
    }
  }
  if (Triangles.empty())
  {
    throw std::invalid_argument(triangles.empty()
        ? "the obstacle has no triangles (an empty mesh, or points and lines only)"
        : "every triangle of the obstacle mesh has zero area (" + std::to_string(Dropped) +
          " degenerate triangles)");
  }

  // Edges and whether each is shared by exactly two triangles.
  std::map<std::pair<int, int>, int> edgeIndex;
  std::vector<int> edgeUses;
  TriangleEdges.resize(Triangles.size());
  for (std::size_t t = 0; t < Triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = Triangles[t][k], b = Triangles[t][(k + 1) % 3];
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = edgeIndex.emplace(key, static_cast<int>(edgeUses.size()));
      if (inserted)
      {
        edgeUses.push_back(0);
      }
      ++edgeUses[it->second];
      TriangleEdges[t][k] = it->second;
    }
  }
  Closed = std::all_of(edgeUses.begin(), edgeUses.end(), [](int uses) { return uses == 2; });
  EdgeNormals.resize(edgeUses.size());
  Velocities.assign(Vertices.size(), Vec3{});

  Order.resize(Triangles.size());
  for (std::size_t t = 0; t < Order.size(); ++t)
  {
    Order[t] = static_cast<int>(t);
  }
  Nodes.reserve(2 * Triangles.size());
  build(0, static_cast<int>(Triangles.size()));
  updateNormals();
}

int TriangleMeshObstacle::build(int first, int count)
{
  const int index = static_cast<int>(Nodes.size());
  Nodes.emplace_back();
  Bounds box = triangleBox(Vertices[Triangles[Order[first]][0]], Vertices[Triangles[Order[first]][1]],
    Vertices[Triangles[Order[first]][2]]);
  Bounds centres{ box.low, box.low };
  for (int k = first; k < first + count; ++k)
  {
    const auto& t = Triangles[Order[k]];
    const Bounds b = triangleBox(Vertices[t[0]], Vertices[t[1]], Vertices[t[2]]);
    box = merged(box, b);
    const Vec3 c = 0.5 * (b.low + b.high);
    centres = k == first ? Bounds{ c, c } : merged(centres, { c, c });
  }
  Nodes[index].box = box;
  if (count <= LeafSize)
  {
    Nodes[index].first = first;
    Nodes[index].count = count;
    return index;
  }
  // Median split along the longest axis of the triangles' box centres.
  const Vec3 size = centres.high - centres.low;
  const int axis = (size.x >= size.y && size.x >= size.z) ? 0 : (size.y >= size.z ? 1 : 2);
  auto centre = [&](int t) {
    const auto& tri = Triangles[t];
    const Bounds b = triangleBox(Vertices[tri[0]], Vertices[tri[1]], Vertices[tri[2]]);
    return axis == 0 ? b.low.x + b.high.x : (axis == 1 ? b.low.y + b.high.y : b.low.z + b.high.z);
  };
  const int half = count / 2;
  std::nth_element(Order.begin() + first, Order.begin() + first + half, Order.begin() + first + count,
    [&](int a, int b) { return centre(a) < centre(b); });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  Nodes[index].first = left;
  Nodes[index].right = right;
  Nodes[index].count = 0;
  return index;
}

void TriangleMeshObstacle::refit()
{
  // Children are built after their parent, so a backward sweep sees them first.
  for (int k = static_cast<int>(Nodes.size()) - 1; k >= 0; --k)
  {
    Node& node = Nodes[k];
    if (node.count > 0)
    {
      const auto& t0 = Triangles[Order[node.first]];
      Bounds box = triangleBox(Vertices[t0[0]], Vertices[t0[1]], Vertices[t0[2]]);
      for (int j = node.first + 1; j < node.first + node.count; ++j)
      {
        const auto& t = Triangles[Order[j]];
        box = merged(box, triangleBox(Vertices[t[0]], Vertices[t[1]], Vertices[t[2]]));
      }
      node.box = box;
    }
    else
    {
      node.box = merged(Nodes[node.first].box, Nodes[node.right].box);
    }
  }
}

void TriangleMeshObstacle::updateNormals()
{
  FaceNormals.resize(Triangles.size());
  std::fill(EdgeNormals.begin(), EdgeNormals.end(), Vec3{});
  VertexNormals.assign(Vertices.size(), Vec3{});
  for (std::size_t t = 0; t < Triangles.size(); ++t)
  {
    const auto& tri = Triangles[t];
    const Vec3 n = unitOrZero(cross(Vertices[tri[1]] - Vertices[tri[0]], Vertices[tri[2]] - Vertices[tri[0]]));
    FaceNormals[t] = n;
    for (int k = 0; k < 3; ++k)
    {
      EdgeNormals[TriangleEdges[t][k]] += n;
      // Angle-weighted: the face's angle at this vertex.
      const Vec3 e1 = unitOrZero(Vertices[tri[(k + 1) % 3]] - Vertices[tri[k]]);
      const Vec3 e2 = unitOrZero(Vertices[tri[(k + 2) % 3]] - Vertices[tri[k]]);
      const double angle = std::acos(std::max(-1.0, std::min(1.0, dot(e1, e2))));
      VertexNormals[tri[k]] += angle * n;
    }
  }
}

void TriangleMeshObstacle::setMotion(double t0, std::vector<Vec3> begin, double t1, std::vector<Vec3> end)
{
  if (begin.size() != Vertices.size() || end.size() != Vertices.size())
  {
    throw std::invalid_argument("a moving obstacle must keep its vertex count (" +
      std::to_string(Vertices.size()) + ")");
  }
  if (!(t1 > t0))
  {
    throw std::invalid_argument("a moving obstacle needs its second time after the first");
  }
  // Checked before anything changes, so that a refused motion leaves the
  // obstacle as it was.
  std::vector<Vec3> velocities(Vertices.size());
  double speedMax = 0.0;
  for (std::size_t v = 0; v < Vertices.size(); ++v)
  {
    if (!isFinite(begin[v]) || !isFinite(end[v]))
    {
      throw std::invalid_argument("the obstacle mesh has a vertex that is NaN or infinite");
    }
    velocities[v] = (1.0 / (t1 - t0)) * (end[v] - begin[v]);
    const double speed = norm(velocities[v]);
    if (!std::isfinite(speed))
    {
      throw std::invalid_argument(
        "the obstacle mesh moves too far too fast: a vertex's speed is not a finite number of m/s");
    }
    speedMax = std::max(speedMax, speed);
  }
  T0 = t0;
  T1 = t1;
  SpeedMax = speedMax;
  Velocities = std::move(velocities);
  Begin = std::move(begin);
  End = std::move(end);
  moveTo(t0);
}

void TriangleMeshObstacle::moveTo(double time)
{
  if (Begin.empty())
  {
    return;
  }
  const double s = std::max(0.0, std::min(1.0, (time - T0) / (T1 - T0)));
  for (std::size_t v = 0; v < Vertices.size(); ++v)
  {
    Vertices[v] = Begin[v] + s * (End[v] - Begin[v]);
  }
  refit();
  updateNormals();
}

bool TriangleMeshObstacle::nearest(const Vec3& p, double reach, SurfacePoint& out) const
{
  double best = reach;
  int bestTriangle = -1;
  TrianglePoint bestPoint{};
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = Nodes[stack[--top]];
    if (node.box.distanceTo(p) > best)
    {
      continue;
    }
    if (node.count == 0)
    {
      // Nearer child first, so the other is more often pruned.
      const double dl = Nodes[node.first].box.distanceTo(p), dr = Nodes[node.right].box.distanceTo(p);
      stack[top++] = dl <= dr ? node.right : node.first;
      stack[top++] = dl <= dr ? node.first : node.right;
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k)
    {
      const auto& t = Triangles[Order[k]];
      const TrianglePoint c = closestPointOnTriangle(p, Vertices[t[0]], Vertices[t[1]], Vertices[t[2]]);
      const double d = norm(p - c.point);
      if (d <= best)
      {
        best = d;
        bestTriangle = Order[k];
        bestPoint = c;
      }
    }
  }
  if (bestTriangle < 0)
  {
    return false;
  }
  const auto& t = Triangles[bestTriangle];
  const int f = bestPoint.feature;
  const Vec3 pseudonormal = f < 3 ? VertexNormals[t[f]]
                                  : (f < 6 ? EdgeNormals[TriangleEdges[bestTriangle][f - 3]]
                                           : FaceNormals[bestTriangle]);
  const Vec3 offset = p - bestPoint.point;
  double sign = 1.0;
  if (Closed && dot(offset, pseudonormal) < 0.0)
  {
    sign = -1.0;
  }
  out.distance = sign * best;
  // On the surface itself the offset has no direction: the pseudonormal does.
  out.normal = best > 1e-12 * (1.0 + norm(p)) ? (sign / best) * offset : unitOrZero(pseudonormal);
  out.velocity = bestPoint.weight[0] * Velocities[t[0]] + bestPoint.weight[1] * Velocities[t[1]] +
    bestPoint.weight[2] * Velocities[t[2]];
  return true;
}

Bounds TriangleMeshObstacle::bounds() const
{
  return Nodes.front().box;
}

} // namespace cloth
