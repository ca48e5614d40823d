// The step bound that keeps the layers from jumping through each other
// (section 3.4's self-collision at any thickness): the repulsion of
// SelfCollision.h only acts where a step ends, so a step long enough to carry
// a vertex from one side of a layer to the other would never see it. A step
// is accepted only if no pair of primitives (SelfCollisionSearch.h) can have
// closed more than half the gap it started with, anywhere along the step:
//   - the candidates are the pairs whose boxes swept over the step (less the
//     cloth's mean displacement, which moves no pair closer) come within the
//     thickness;
//   - for each, with its vertices moving on straight lines, the gap can close
//     by at most m = max_a |u_a - c| + max_b |u_b - c| (u the displacements
//     of the first and second primitive's vertices, c their mean: the
//     conservative bound of additive CCD, Li et al. 2021), which must not
//     exceed half the gap d0 at the step's start.
// A gap then never reaches zero, whatever the thickness, the integrator or
// the step: the bound is what makes the repulsion's barrier unbroken.
// Nor may a step (but Newton's) end a pair more than 2 % deeper inside the thickness than it
// started (LayerCrossing.cxx): the repulsion is so steep there that a step
// into it must be short for the force to be seen before it is huge.
#pragma once

#include "ClothState.h"
#include "SelfCollisionSearch.h"

namespace cloth
{

/// How far the step from (x0, y0, z0) to s's positions keeps the layers apart.
struct LayerCrossingCheck
{
  // The smallest over the candidates of (d0 / 2) / m (and of the depth
  // allowance over the depth): 1 when the step is safe; below, a shorter step
  // moving the cloth about this fraction as far would be.
  double safeFraction = 1.0;
  std::size_t candidates = 0;
};

/// What a step that cannot be made short enough tells the user.
inline const char* const LayerCrossingAdvice =
  "the cloth starts intersecting itself, or a part of it moves through another faster than MinTimeStep "
  "resolves: check the initial state, or lower MinTimeStep";

/// The check of the step for a cloth of thickness h (m); limitDepth for the
/// methods that do not see the repulsion's energy (all but the Newton step,
/// whose line search lowers the potential that holds it, and whose positions
/// are only converged to NewtonTolerance: the depth rule would refuse them).
LayerCrossingCheck checkLayerCrossing(const ClothState& s, const double* x0, const double* y0, const double* z0,
  double thickness, SelfCollisionSearch& search, bool limitDepth = true);

} // namespace cloth
