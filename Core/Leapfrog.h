// Leapfrog in its velocity Verlet (kick-drift-kick) form, the second-order
// method section 3.5 recommends:
//   v(1/2) = v0 + (h/2) F(x0) / m,   x1 = x0 + h v(1/2),   v1 = v(1/2) + (h/2) F(x1) / m.
// For forces of the positions alone this is symplectic (energy stays bounded for
// any stable step, h omega < 2) and time-reversible, at one force evaluation per
// step: F(x1) is the next step's F(x0). The cloth's forces also depend on the
// velocities (stretch damping, air, viscous damping), which v1 is not yet known
// for; they are evaluated at the Euler prediction v0 + h F0 / m, which differs
// from v1 by O(h^2), so the method stays second order.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"

#include <vector>

namespace cloth
{

struct LeapfrogWorkspace
{
  std::vector<double> halfVx, halfVy, halfVz; // v(1/2), m/s
  // The velocities before the contact impulses of the step (Simulation adds
  // the impulses to v(1/2) as well), m/s.
  std::vector<double> beforeContactVx, beforeContactVy, beforeContactVz;
};

/// First kick and the drift: x1 = x0 + h v(1/2), keeping v(1/2) in ws, and
/// leaves the predicted velocity v0 + h F0 / m in the state for the force
/// evaluation at x1. Pinned particles stay at rest.
void leapfrogDrift(ClothState& state, const ForceField& forces, double h, LeapfrogWorkspace& ws);

/// Second kick with the forces at x1: v1 = v(1/2) + (h/2) F1 / m.
void leapfrogKick(ClothState& state, const ForceField& forces, double h, const LeapfrogWorkspace& ws);

} // namespace cloth
