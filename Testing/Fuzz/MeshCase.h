// The input of the obstacle mesh fuzz target (FuzzMeshObstacle.cxx) as text,
// so that a failing case can be read, kept and replayed: one command a line,
// numbers as C hex floats (exact) or nan / inf:
//   v X Y Z          a vertex (m)
//   t A B C          a triangle (vertex indices, any int)
//   q X Y Z REACH    a nearest-point query (after the mesh is built)
//   e X Y Z          a vertex of the motion's end position
//   motion T0 T1     setMotion(T0, the vertices, T1, the e vertices so far)
//   at T             moveTo(T)
// The mesh is built from the v and t lines; the other lines then run in order.
#pragma once

#include "Vec3.h"

#include <array>
#include <random>
#include <string>
#include <vector>

namespace cloth
{
namespace fuzz
{

struct MeshCommand
{
  enum class Kind
  {
    Query,  // point, reach
    Motion, // t0, t1, end
    MoveTo  // time
  };
  Kind kind;
  Vec3 point;
  double a = 0.0, b = 0.0; // reach; t0 and t1; time
  std::vector<Vec3> end;
};

struct MeshCase
{
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<MeshCommand> commands;
};

/// A random case: a triangle soup, a grid patch or a closed octahedron, at a
/// random scale and place, with now and then NaN, infinite, huge or repeated
/// vertices, indices out of range, repeated indices, a motion and queries near
/// and far from the surface with reaches from 0 to infinity.
MeshCase randomMeshCase(std::mt19937_64& rng);

std::string toText(const MeshCase& c);
/// The case of toText's text (an unknown line: std::runtime_error).
MeshCase fromText(const std::string& text);

} // namespace fuzz
} // namespace cloth
