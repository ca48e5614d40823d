// Closest points between the primitives of a triangle mesh: a point and a
// triangle (obstacle contact, the cloth's vertex-triangle self-collision) and
// two segments (the cloth's edge-edge self-collision). Each returns the
// weights of the primitives' vertices at the closest points, so that a force
// along the line between them can be shared out to the vertices (the distance's
// gradient with respect to a vertex is its weight times the unit vector).
#pragma once

#include "Vec3.h"

namespace cloth
{

/// Where on a triangle the closest point lies: a vertex (0..2), an edge
/// (3 + k, edge from vertex k to k + 1) or the face (6).
struct TrianglePoint
{
  Vec3 point;
  double weight[3]; // barycentric weights of the vertices
  int feature;
};

/// The point of triangle (a, b, c) nearest p (Ericson, Real-Time Collision
/// Detection, 5.1.5).
TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// The nearest points p0 + s (p1 - p0) and q0 + t (q1 - q0), s and t in [0, 1],
/// of two segments.
struct SegmentPoints
{
  double s, t;
  Vec3 onP, onQ;
};

/// Ericson 5.1.9; a degenerate (zero-length) segment is its point, parallel
/// segments give one of their nearest pairs.
SegmentPoints closestPointsOfSegments(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

} // namespace cloth
