// Fuzz target of the triangle mesh obstacle (TriangleMeshObstacle.h): meshes
// from vertex and triangle arrays with degenerate, non-finite and
// out-of-range entries (MeshCase.h), their distance queried, moved and
// queried again. The constructor and setMotion may refuse with
// std::invalid_argument; a query never throws and answers within its reach.
#include "FuzzDriver.h"
#include "MeshCase.h"
#include "TriangleMeshObstacle.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace
{

using cloth::Vec3;
using cloth::fuzz::MeshCase;
using cloth::fuzz::MeshCommand;
using cloth::fuzz::require;

/// Below this size (m) squared distances cannot overflow, so a query's answer
/// can be checked against the vertices.
constexpr double Checkable = 1e100;

bool hasBadIndex(const MeshCase& c)
{
  const int n = static_cast<int>(c.vertices.size());
  return std::any_of(c.triangles.begin(), c.triangles.end(), [n](const std::array<int, 3>& t) {
    return std::any_of(t.begin(), t.end(), [n](int k) { return k < 0 || k >= n; });
  });
}

bool hasNonFinite(const std::vector<Vec3>& vertices)
{
  return std::any_of(vertices.begin(), vertices.end(), [](const Vec3& v) { return !cloth::isFinite(v); });
}

/// The obstacle, or none when the constructor refused as documented: with
/// a message, and always for a non-finite vertex or an index out of range.
std::optional<cloth::TriangleMeshObstacle> build(const MeshCase& c)
{
  const bool mustRefuse = hasNonFinite(c.vertices) || hasBadIndex(c);
  std::optional<cloth::TriangleMeshObstacle> mesh;
  const auto outcome = cloth::fuzz::acceptedOrRejected([&] { mesh.emplace(c.vertices, c.triangles); });
  require(!(mustRefuse && outcome == cloth::fuzz::Outcome::Accepted),
    "accepted a mesh with a non-finite vertex or a vertex index out of range");
  if (mesh)
  {
    require(mesh->triangleCount() + static_cast<std::size_t>(mesh->droppedTriangles()) == c.triangles.size(),
      "kept and dropped triangles do not add up to the mesh's");
    const cloth::Bounds box = mesh->bounds();
    require(cloth::isFinite(box.low) && cloth::isFinite(box.high), "the bounds of a finite mesh are not finite");
  }
  return mesh;
}

/// The distance from p to the nearest vertex of a triangle: the surface is
/// at least that close.
double nearestVertex(const MeshCase& c, const Vec3& p)
{
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : c.triangles)
  {
    for (int k : t)
    {
      nearest = std::min(nearest, cloth::norm(p - c.vertices[k]));
    }
  }
  return nearest;
}

/// One query: no throw, and a reported point within reach, with a distance
/// that is a number, a normal of at most unit length and a finite velocity; on a
/// fixed mesh with every triangle kept, found whenever a vertex is within
/// reach and no farther than that vertex.
void query(const cloth::TriangleMeshObstacle& mesh, const MeshCase& c, const MeshCommand& q, bool atBuild)
{
  cloth::SurfacePoint out;
  const bool found = mesh.nearest(q.point, q.a, out);
  if (found)
  {
    // Past 1e154 m a squared distance overflows, so an infinite reach may
    // report an infinite distance; never a NaN.
    require(!std::isnan(out.distance), "a nearest point at a distance that is NaN");
    require(!(std::abs(out.distance) > q.a * (1.0 + 1e-12)), "a nearest point beyond the reach");
    require(cloth::isFinite(out.normal) && cloth::norm(out.normal) <= 1.0 + 1e-9,
      "a normal that is not finite or longer than 1");
    require(cloth::isFinite(out.velocity), "a surface velocity that is not finite");
  }
  const cloth::Bounds box = mesh.bounds();
  const double size = std::max(cloth::norm(box.low), cloth::norm(box.high));
  if (!atBuild || mesh.droppedTriangles() > 0 || !(size < Checkable) || !(q.a < Checkable) ||
    !(cloth::norm(q.point) < Checkable))
  {
    return;
  }
  const double vertex = nearestVertex(c, q.point);
  const double slack = 1e-9 * (size + cloth::norm(q.point));
  if (vertex + slack < q.a)
  {
    require(found, "no nearest point although a vertex is within reach");
    require(std::abs(out.distance) <= vertex + slack, "a nearest point farther than a vertex of the mesh");
  }
}

/// setMotion refuses, as documented, a vertex count that changes, a second
/// time not after the first and a non-finite vertex (and may refuse a speed
/// that overflows), and a refused motion changes nothing.
void setMotion(cloth::TriangleMeshObstacle& mesh, const MeshCase& c, const MeshCommand& m)
{
  const bool mustRefuse = m.end.size() != c.vertices.size() || !(m.b > m.a) || hasNonFinite(m.end);
  const double speedBefore = mesh.speedMax();
  const auto outcome = cloth::fuzz::acceptedOrRejected([&] { mesh.setMotion(m.a, c.vertices, m.b, m.end); });
  require(!(mustRefuse && outcome == cloth::fuzz::Outcome::Accepted),
    "setMotion accepted a count change, times out of order or a non-finite vertex");
  require(outcome == cloth::fuzz::Outcome::Accepted || mesh.speedMax() == speedBefore,
    "a refused setMotion changed the obstacle's speed");
  require(std::isfinite(mesh.speedMax()), "an accepted motion whose speed is not finite");
}

cloth::fuzz::Outcome feed(const std::string& input)
{
  const MeshCase c = cloth::fuzz::fromText(input);
  std::optional<cloth::TriangleMeshObstacle> mesh = build(c);
  if (!mesh)
  {
    return cloth::fuzz::Outcome::Rejected;
  }
  bool atBuild = true; // the vertices are still those of the case
  for (const MeshCommand& command : c.commands)
  {
    switch (command.kind)
    {
      case MeshCommand::Kind::Query:
        query(*mesh, c, command, atBuild);
        break;
      case MeshCommand::Kind::Motion:
        setMotion(*mesh, c, command);
        atBuild = false;
        break;
      case MeshCommand::Kind::MoveTo:
        mesh->moveTo(command.a);
        require(cloth::isFinite(mesh->bounds().low) && cloth::isFinite(mesh->bounds().high),
          "the bounds after moveTo are not finite");
        atBuild = false;
    }
  }
  return cloth::fuzz::Outcome::Accepted;
}

} // namespace

int main(int argc, char** argv)
{
  const cloth::fuzz::FuzzTarget target{ "FuzzMeshObstacle",
    [](std::mt19937_64& rng) { return cloth::fuzz::toText(cloth::fuzz::randomMeshCase(rng)); }, feed };
  return cloth::fuzz::runFuzzer(argc, argv, target);
}
