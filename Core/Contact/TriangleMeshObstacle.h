// An obstacle given as a triangle mesh (any surface from the pipeline: a sphere
// or box source, an STL/OBJ/VTP mesh). The nearest point is exact (closest
// point on each triangle, Ericson, "Real-Time Collision Detection" 5.1.5), found
// through a bounding-volume hierarchy of the triangles, so a query costs about
// log(triangles). The sign of the distance comes from angle-weighted
// pseudonormals (Baerentzen and Aanaes 2005), which is exact for a closed
// (watertight) mesh; an open mesh (a plane patch, a surface with holes) has no
// inside, so its distance is unsigned and the cloth is kept `thickness` away
// on either side. A moving mesh is given its vertices at two times and
// interpolated linearly in between (moveTo), the hierarchy refitted each step.
#pragma once

#include "Obstacle.h"

#include <array>
#include <vector>

namespace cloth
{

class TriangleMeshObstacle : public Obstacle
{
public:
  /// Vertices in m and triangles as vertex indices. Throws std::invalid_argument
  /// for a non-finite vertex, an index out of range, or when no triangle with a
  /// non-zero area is left after the degenerate ones are dropped.
  TriangleMeshObstacle(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles);

  /// The vertices at time t0 are `begin` and at t1 `end` (same count as the
  /// mesh, t1 > t0, s); moveTo interpolates linearly and holds the ends outside
  /// [t0, t1]. Throws std::invalid_argument, and changes nothing, on a count
  /// mismatch, t1 not after t0, a non-finite vertex or a speed that is not
  /// finite.
  void setMotion(double t0, std::vector<Vec3> begin, double t1, std::vector<Vec3> end);

  void moveTo(double time) override;
  bool nearest(const Vec3& p, double reach, SurfacePoint& out) const override;
  Bounds bounds() const override;
  double speedMax() const override { return SpeedMax; }
  ObstacleShape shape() const override { return { ObstacleShape::Kind::Mesh, Vec3{}, 0.0, 0.0, Bounds{} }; }

  /// Triangles dropped at construction for having (nearly) zero area.
  int droppedTriangles() const { return Dropped; }
  std::size_t triangleCount() const { return Triangles.size(); }
  /// True when every edge is shared by exactly two triangles (signed distance).
  bool closed() const { return Closed; }

private:
  struct Node
  {
    Bounds box;
    int first = 0; // leaf: first position in Order; inner node: left child
    int count = 0; // triangles in a leaf, 0 for an inner node
    int right = 0; // inner node: right child
  };
  int build(int first, int count);
  void refit();
  void updateNormals();

  std::vector<Vec3> Vertices;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::array<int, 3>> TriangleEdges; // edge index of (v0 v1), (v1 v2), (v2 v0)
  std::vector<Vec3> FaceNormals, EdgeNormals, VertexNormals; // pseudonormals
  std::vector<int> Order;                                   // triangles in leaf order
  std::vector<Node> Nodes;
  std::vector<Vec3> Velocities; // per vertex, m/s
  std::vector<Vec3> Begin, End;
  double T0 = 0.0, T1 = 0.0;
  double SpeedMax = 0.0;
  int Dropped = 0;
  bool Closed = false;
};

} // namespace cloth
