// Velocity Verlet halves, parallel over particles (Parallel.h).
#include "Leapfrog.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace cloth
{

void leapfrogDrift(ClothState& s, const ForceField& f, double h, LeapfrogWorkspace& ws)
{
  const long long n = static_cast<long long>(s.size());
  ws.halfVx.resize(s.size());
  ws.halfVy.resize(s.size());
  ws.halfVz.resize(s.size());
  parallelFor(0, n, [&](long long q) {
    const std::size_t p = static_cast<std::size_t>(q);
    const double free = s.pinned[p] ? 0.0 : 1.0;
    const double hOverM = free * h / s.mass[p];
    ws.halfVx[p] = free * (s.vx[p] + 0.5 * hOverM * f.fx[p]);
    ws.halfVy[p] = free * (s.vy[p] + 0.5 * hOverM * f.fy[p]);
    ws.halfVz[p] = free * (s.vz[p] + 0.5 * hOverM * f.fz[p]);
    s.x[p] += h * ws.halfVx[p];
    s.y[p] += h * ws.halfVy[p];
    s.z[p] += h * ws.halfVz[p];
    s.vx[p] = free * (s.vx[p] + hOverM * f.fx[p]);
    s.vy[p] = free * (s.vy[p] + hOverM * f.fy[p]);
    s.vz[p] = free * (s.vz[p] + hOverM * f.fz[p]);
  }, ParticleGrain);
}

void leapfrogKick(ClothState& s, const ForceField& f, double h, const LeapfrogWorkspace& ws)
{
  const long long n = static_cast<long long>(s.size());
  parallelFor(0, n, [&](long long q) {
    const std::size_t p = static_cast<std::size_t>(q);
    const double free = s.pinned[p] ? 0.0 : 1.0;
    const double halfHOverM = free * 0.5 * h / s.mass[p];
    s.vx[p] = ws.halfVx[p] + halfHOverM * f.fx[p];
    s.vy[p] = ws.halfVy[p] + halfHOverM * f.fy[p];
    s.vz[p] = ws.halfVz[p] + halfHOverM * f.fz[p];
  }, ParticleGrain);
}

void updateKinematics(const ClothState& s, ForceSummary& summary)
{
  double kinetic = 0.0, speedMax = 0.0;
  // Over the owned particles: in a distributed run the halo's velocities
  // are the neighbours' to count (ClothState::ownedRowFirst).
  for (std::size_t p = s.ownedBegin(); p < s.ownedEnd(); ++p)
  {
    if (!s.pinned[p])
    {
      const double speedSquared = s.vx[p] * s.vx[p] + s.vy[p] * s.vy[p] + s.vz[p] * s.vz[p];
      kinetic += 0.5 * s.mass[p] * speedSquared;
      speedMax = std::max(speedMax, std::sqrt(speedSquared));
    }
  }
  summary.kineticEnergy = kinetic;
  summary.speedMax = speedMax;
  summary.finite = summary.finite && std::isfinite(kinetic);
}

void LeapfrogStepper::beforeContacts(const ClothState& s)
{
  Verlet.beforeContactVx = s.vx;
  Verlet.beforeContactVy = s.vy;
  Verlet.beforeContactVz = s.vz;
}

void LeapfrogStepper::afterContacts(const ClothState& s)
{
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    Verlet.halfVx[p] += s.vx[p] - Verlet.beforeContactVx[p];
    Verlet.halfVy[p] += s.vy[p] - Verlet.beforeContactVy[p];
    Verlet.halfVz[p] += s.vz[p] - Verlet.beforeContactVz[p];
  }
}

void LeapfrogStepper::afterForces(StepContext& c, double h)
{
  // The second kick needs the forces at the new positions.
  leapfrogKick(c.state, c.forces, h, Verlet);
  updateKinematics(c.state, c.summary);
}

} // namespace cloth
