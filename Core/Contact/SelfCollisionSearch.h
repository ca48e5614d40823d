// The pairs of the cloth's own primitives that may touch (section 3.4's
// self-collision, with thin layers): each vertex against each triangle and
// each edge against each edge, the grid cells cut into two triangles. Pairs
// within the bending stencil (a vertex of one within |di|, |dj| <= 2 of a
// vertex of the other) are left out: the internal forces act between them.
// Points and triangles alone miss two layers crossing edge to edge, and
// particles alone (the first self-collision) let a fold pass through the
// middle of a cell once the thickness is below about 0.7 Spacing.
//
// The broad phase is a BoxHash of the primitives' boxes: at one configuration
// (the repulsion's search) or swept over a step (LayerCrossing.h).
#pragma once

#include "BoxHash.h"
#include "ClothState.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace cloth
{

/// Two primitives and their closest points: the first primitive's vertices
/// have weights >= 0 summing to 1, the second's weights <= 0 summing to -1,
/// so sum(weight[k] * x[vertex[k]]) is the vector between the closest points.
struct PrimitivePair
{
  std::uint32_t vertex[4];
  double weight[4];
  Vec3 normal;     // unit, from the second primitive toward the first
  double distance; // m
  bool edgeEdge;   // two edges (else a vertex, first, and a triangle)
};

/// True when p and q are within the bending stencil of each other (|di| and
/// |dj| <= 2): such pairs are no candidates.
bool gridNeighbours(const ClothGrid& grid, std::size_t p, std::size_t q);

class SelfCollisionSearch
{
public:
  /// Candidates among the primitives at s's positions, their boxes grown by
  /// `margin` (m) on every side: every pair closer than 2 margin is one (and
  /// some farther).
  void findNear(const ClothState& s, double margin);

  /// Candidates over a step from (x0, y0, z0) to s's positions: the boxes
  /// of each primitive's motion less the cloth's mean displacement (a common
  /// translation changes no distance, and a falling sheet then sweeps no
  /// volume), grown by `margin`. A pair that is no candidate stays farther
  /// apart than 2 margin all through the step, its vertices moving on lines.
  void findSwept(const ClothState& s, const double* x0, const double* y0, const double* z0, double margin);

  std::size_t candidates() const { return PointTriangle.size() + EdgeEdge.size(); }
  /// Candidates 0 .. pointTriangles() - 1 are vertex-triangle pairs, the rest edge-edge.
  std::size_t pointTriangles() const { return PointTriangle.size(); }

  /// Candidate k's closest points with the vertices at (x, y, z).
  PrimitivePair closest(std::size_t k, const double* x, const double* y, const double* z) const;

  /// The candidate's vertices (4; a vertex-triangle pair's first is the vertex).
  std::array<std::uint32_t, 4> vertices(std::size_t k) const;

private:
  void buildPrimitives(const ClothState& s);
  /// The candidates from the boxes filled into the two hashes.
  void search(const ClothState& s, double cell);

  std::size_t Particles = 0; // the primitives below are those of this many particles' grid
  std::vector<std::array<std::uint32_t, 3>> Triangles;
  std::vector<std::array<std::uint32_t, 2>> Edges;
  BoxHash VertexTriangleHash; // the vertices' boxes, then the triangles'
  BoxHash EdgeHash;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> PointTriangle; // (vertex, triangle)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> EdgeEdge;      // (edge, edge)
};

} // namespace cloth
