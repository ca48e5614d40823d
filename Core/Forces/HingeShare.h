// How much of its sigma x sigma patch a bending hinge stands for, as factors
// on the rigidity B and on the loop width 2HB (BendingForce.h,
// BendingHysteresis.h). Every pass over the hinges (the force assembly, the
// semi-implicit Jacobian, the Newton step's potential) takes its factors from
// here.
//   - A hinge on an edge yarn (the weft hinges of the first and last rows, the
//     warp hinges of the first and last columns) has a patch sigma/2 wide, as
//     the edge particles have half the mass: both factors 1/2.
//   - A hinge at a clamp edge, whose centre and one end are pinned and whose
//     other end is free: the half of its patch inside the clamp cannot bend,
//     so the hinge's turn phi happens over the free half, sigma/2 long, where
//     the curvature is phi / (sigma/2). The elastic energy of that half patch,
//     sigma (sigma/2) B (2 phi / sigma)^2 / 2, is twice the hinge's B phi^2 / 2,
//     so the elastic factor doubles. Without it the clamp sits in effect
//     sigma/2 inside the clamp, the strip is sigma/2 too long and the droop
//     converges at first order in sigma (the cantilever against the heavy
//     elastica, Testing/Core/TestCantilever.cxx). The hysteretic moment of the
//     loop's saturated branch does not depend on the curvature, so the same
//     moment holds over the shorter half patch and the loop factor stays.
// A pinned centre with both ends free is a point support (a pin carries no
// moment): no change.
#pragma once

#include "ClothState.h"

#include <cstddef>

namespace cloth
{

struct HingeShare
{
  double elastic = 1.0; // factor on B
  double loop = 1.0;    // factor on the loop width 2HB
};

/// The factors of a hinge on an edge yarn or not, away from any clamp.
inline HingeShare hingeShare(bool edgeYarn)
{
  const double width = edgeYarn ? 0.5 : 1.0;
  return { width, width };
}

/// The factors of the hinge first-centre-second, whose yarn runs along an
/// edge of the sheet when edgeYarn.
inline HingeShare hingeShare(
  const ClothState& s, bool edgeYarn, std::size_t first, std::size_t centre, std::size_t second)
{
  HingeShare share = hingeShare(edgeYarn);
  if (s.pinned[centre] && s.pinned[first] != s.pinned[second])
  {
    share.elastic *= 2.0; // a clamp edge
  }
  return share;
}

/// The hinge of the weft (west, centre, east) or the warp (south, centre,
/// north) centred on row i, column j. A weft hinge exists only for
/// 0 < j < nx - 1 and a warp hinge for 0 < i < ny - 1; where there is none,
/// only the edge factor is given.
inline HingeShare gridHingeShare(const ClothState& s, int i, int j, bool weft)
{
  const ClothGrid& g = s.grid;
  const bool edgeYarn = weft ? (i == 0 || i == g.ny - 1) : (j == 0 || j == g.nx - 1);
  const bool exists = weft ? (j > 0 && j < g.nx - 1) : (i > 0 && i < g.ny - 1);
  if (!exists)
  {
    return hingeShare(edgeYarn);
  }
  const std::size_t p = g.index(i, j);
  const std::size_t along = weft ? 1 : static_cast<std::size_t>(g.nx);
  return hingeShare(s, edgeYarn, p - along, p, p + along);
}

inline HingeShare weftHingeShare(const ClothState& s, int i, int j)
{
  return gridHingeShare(s, i, j, true);
}

inline HingeShare warpHingeShare(const ClothState& s, int i, int j)
{
  return gridHingeShare(s, i, j, false);
}

} // namespace cloth
