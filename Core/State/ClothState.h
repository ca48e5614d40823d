// The dynamic state of the cloth, structure-of-arrays: positions (m) and
// velocities (m/s) per particle, plus the fixed per-particle data the integrators
// need (mass in kg, pinned flag). Pinned particles keep their position exactly.
#pragma once

#include "ClothGrid.h"

#include <cstdint>
#include <vector>

namespace cloth
{

struct ClothState
{
  ClothGrid grid;
  std::vector<double> x, y, z;    // positions, m
  std::vector<double> vx, vy, vz; // velocities, m/s
  std::vector<double> mass;       // kg
  std::vector<std::uint8_t> pinned; // 1: position prescribed, never integrated
  // Which grid points are part of the cloth, for a specimen cut from the grid
  // (the Cusick disc): 0 marks a point outside it, which is pinned, has no
  // segment, hinge or quadrant, and is not output. Empty: the whole grid.
  std::vector<std::uint8_t> present;

  // Bending hysteresis (BendingHysteresis.h), per hinge at its centre particle:
  // the branch s in [-1, 1] and the signed curvature (1/m) at the last update.
  // Empty while the model has no hysteresis.
  std::vector<double> weftBranch, warpBranch;
  std::vector<double> weftCurvatureSeen, warpCurvatureSeen;
  // Shear hysteresis (ShearHysteresis.h), four quadrants per particle at
  // 4 p + k (k in the quadrantArms order): branch and shear angle (rad) at the
  // last update. Empty while the model has no shear hysteresis.
  std::vector<double> quadrantBranch, quadrantAngleSeen;

  double time = 0.0;           // simulated time, s
  long long stepCount = 0;     // steps taken since t = 0
  double lastTimeStep = 0.0;   // the most recent dt, s

  // A distributed run's piece of the cloth (HaloExchange.h): rows
  // [ownedRowFirst, ownedRowLast) of this grid are this process's own, the
  // others a halo copied from the neighbouring ranks, whose forces miss
  // neighbours; the summaries (ForceSummary, contact counts) are taken over the
  // owned rows alone. ownedRowLast 0: every row is owned (one process).
  int ownedRowFirst = 0;
  int ownedRowLast = 0;

  int firstOwnedRow() const { return ownedRowLast > 0 ? ownedRowFirst : 0; }
  int endOwnedRow() const { return ownedRowLast > 0 ? ownedRowLast : grid.ny; }
  /// The owned particles are [ownedBegin(), ownedEnd()) (rows are contiguous).
  std::size_t ownedBegin() const { return grid.index(firstOwnedRow(), 0); }
  std::size_t ownedEnd() const { return grid.index(endOwnedRow(), 0); }

  std::size_t size() const { return grid.size(); }
  bool isPresent(std::size_t p) const { return present.empty() || present[p] != 0; }
  /// True when the yarn segment between grid neighbours p and q exists.
  bool linked(std::size_t p, std::size_t q) const { return present.empty() || (present[p] && present[q]); }
};

/// Calls visit(corners) for each cell of the cloth: the grid cells whose four
/// corners are present, corners (i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)
/// as a const std::size_t[4] (counter-clockwise seen from the grid's normal).
template <class Visit>
void forEachCell(const ClothState& s, Visit&& visit)
{
  const ClothGrid& g = s.grid;
  for (int i = 0; i + 1 < g.ny; ++i)
  {
    for (int j = 0; j + 1 < g.nx; ++j)
    {
      const std::size_t c[4] = { g.index(i, j), g.index(i, j + 1), g.index(i + 1, j + 1), g.index(i + 1, j) };
      if (s.isPresent(c[0]) && s.isPresent(c[1]) && s.isPresent(c[2]) && s.isPresent(c[3]))
      {
        visit(c);
      }
    }
  }
}

/// A state on `grid` with every particle at the origin, at rest and free, and
/// the masses of section 3.4 for the areal density (kg/m^2): what each scene
/// builder starts from before placing and pinning the particles.
ClothState restingState(const ClothGrid& grid, double arealDensity);

} // namespace cloth
