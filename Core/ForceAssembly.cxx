// Gather-style force assembly over the particle grid (eq. 18 for the segments,
// F = m g for gravity, section 4.1 damping), OpenMP-parallel over rows.
#include "ForceAssembly.h"

#include "AirResistance.h"
#include "BendingForce.h"
#include "StretchDamping.h"
#include "StretchForce.h"

#include <algorithm>
#include <cmath>

namespace cloth
{

namespace
{

struct RowAccumulator
{
  double omegaSquaredMax = 0.0;
  double speedMax = 0.0;
  double airSpeedMax = 0.0;
  double strainMax = -1.0;
  double stretchEnergy = 0.0;
  double bendingEnergy = 0.0;
  double gravityEnergy = 0.0;
  double kineticEnergy = 0.0;
  bool finite = true;
};

} // namespace

ForceSummary computeForces(const ClothState& s, const ModelParameters& model,
  double predictionStep, ForceField& out)
{
  const ClothGrid& g = s.grid;
  const int nx = g.nx;
  const int ny = g.ny;
  const double sigma = g.spacing;
  if (out.fx.size() != s.size())
  {
    out.resize(s.size());
  }

  const double* px = s.x.data();
  const double* py = s.y.data();
  const double* pz = s.z.data();
  const double* vx = s.vx.data();
  const double* vy = s.vy.data();
  const double* vz = s.vz.data();
  const double* m = s.mass.data();
  const std::uint8_t* pinned = s.pinned.data();
  double* fx = out.fx.data();
  double* fy = out.fy.data();
  double* fz = out.fz.data();
  double* strainOut = out.strain.data();
  const Vec3 gravity = model.gravity;
  const double c0 = model.c0;
  const double damping = model.stretchDamping;
  const double c3 = model.c3;
  const Vec3 wind = model.wind;
  const double inverseDensity = 1.0 / model.arealDensity; // particle area = mass / w
  const double bendWeft = model.bendingRigidityWeft;
  const double bendWarp = model.bendingRigidityWarp;
  const auto position = [&](std::size_t q) { return Vec3{ px[q], py[q], pz[q] }; };

  // Per-row partial sums, added in row order afterwards: the energies come out
  // bit-identical whatever the number of threads.
  std::vector<RowAccumulator> rows(static_cast<std::size_t>(ny));

#pragma omp parallel for schedule(static)
  for (int i = 0; i < ny; ++i)
  {
    RowAccumulator acc;
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      const Vec3 pos{ px[p], py[p], pz[p] };
      const Vec3 vel{ vx[p], vy[p], vz[p] };
      const double mp = m[p];
      Vec3 force = mp * gravity;
      double omegaSquared = 0.0;
      double strain = -1.0;

      // Returns the unit vector from p to q, which the air term reuses.
      auto segment = [&](std::size_t q) {
        const Vec3 d{ px[q] - pos.x, py[q] - pos.y, pz[q] - pos.z };
        const double r = norm(d);
        const Vec3 u = (1.0 / r) * d;
        const SegmentResponse now = stretchResponse(r, sigma, c0);
        const double closingSpeed = dot(Vec3{ vx[q] - vel.x, vy[q] - vel.y, vz[q] - vel.z }, u);
        const double mq = m[q];
        const double tension = now.force + stretchDampingForce(damping, mp, mq, closingSpeed);
        force += tension * u;
        acc.stretchEnergy += 0.5 * now.energy; // each segment is visited from both ends
        strain = std::max(strain, (r - sigma) / sigma);

        // Stiffness felt within the next step: axial d2U/dr2 at the predicted
        // lengths either side, and the geometric (transverse) stiffness |F|/r.
        const double reach = predictionStep * std::abs(closingSpeed);
        const double longer = stretchResponse(r + reach, sigma, c0).stiffness;
        const double shorter = stretchResponse(std::max(r - reach, 0.5 * r), sigma, c0).stiffness;
        const double k = std::max({ now.stiffness, longer, shorter, std::abs(now.force) / r });
        omegaSquared += k * (1.0 / mp + 1.0 / std::sqrt(mp * mq));
        return u;
      };

      const std::size_t row = static_cast<std::size_t>(nx);
      Vec3 east, west, north, south;
      const bool hasEast = j + 1 < nx, hasWest = j > 0, hasNorth = i + 1 < ny, hasSouth = i > 0;
      if (hasEast)
      {
        east = segment(p + 1);
      }
      if (hasWest)
      {
        west = segment(p - 1);
      }
      if (hasNorth)
      {
        north = segment(p + row);
      }
      if (hasSouth)
      {
        south = segment(p - row);
      }

      // Bending: the three hinges along each yarn direction that p belongs to,
      // centred at p - stride, p and p + stride; p is the second end, the centre
      // or the first end of them (first end = the lower index).
      auto hinges = [&](int along, int count, std::size_t stride, double rigidity) {
        for (int centre = along - 1; centre <= along + 1; ++centre)
        {
          if (centre < 1 || centre > count - 2)
          {
            continue;
          }
          const std::size_t c = centre > along ? p + stride : (centre < along ? p - stride : p);
          const HingeResponse h =
            hingeResponse(position(c - stride), position(c), position(c + stride), rigidity, sigma);
          if (centre == along)
          {
            force -= h.onFirst + h.onSecond;
            acc.bendingEnergy += h.energy;
          }
          else
          {
            force += (centre > along) ? h.onFirst : h.onSecond;
          }
          // Gershgorin with the hinge's lightest mass: 1/mp + 1/sqrt(mp mq) <= 2/mMin.
          const double mMin = std::min({ m[c - stride], m[c], m[c + stride] });
          omegaSquared += 2.0 * h.stiffnessBound / mMin;
        }
      };
      if (bendWeft > 0.0)
      {
        hinges(j, nx, 1, bendWeft);
      }
      if (bendWarp > 0.0)
      {
        hinges(i, ny, row, bendWarp);
      }

      if (c3 > 0.0)
      {
        const Vec3 normal = surfaceNormal(hasEast ? &east : nullptr, hasWest ? &west : nullptr,
          hasNorth ? &north : nullptr, hasSouth ? &south : nullptr);
        const Vec3 relativeWind = wind - vel;
        force += airForce(c3, mp * inverseDensity, normal, relativeWind);
        if (!pinned[p])
        {
          acc.airSpeedMax = std::max(acc.airSpeedMax, norm(relativeWind));
        }
      }

      fx[p] = force.x;
      fy[p] = force.y;
      fz[p] = force.z;
      strainOut[p] = strain;
      acc.strainMax = std::max(acc.strainMax, strain);
      acc.gravityEnergy -= mp * dot(gravity, pos);
      acc.finite = acc.finite && isFinite(force) && isFinite(pos) && isFinite(vel);
      if (!pinned[p])
      {
        const double speedSquared = dot(vel, vel);
        acc.kineticEnergy += 0.5 * mp * speedSquared;
        acc.speedMax = std::max(acc.speedMax, std::sqrt(speedSquared));
        acc.omegaSquaredMax = std::max(acc.omegaSquaredMax, omegaSquared);
      }
    }
    rows[static_cast<std::size_t>(i)] = acc;
  }

  ForceSummary summary;
  summary.strainMax = -1.0;
  for (const RowAccumulator& r : rows)
  {
    summary.omegaSquaredMax = std::max(summary.omegaSquaredMax, r.omegaSquaredMax);
    summary.speedMax = std::max(summary.speedMax, r.speedMax);
    // |d(|n.U| U)/dU| <= 2 |U| and area / mass = 1 / w for every particle.
    summary.airDampingRateMax =
      std::max(summary.airDampingRateMax, 2.0 * c3 * r.airSpeedMax * inverseDensity);
    summary.strainMax = std::max(summary.strainMax, r.strainMax);
    summary.stretchEnergy += r.stretchEnergy;
    summary.bendingEnergy += r.bendingEnergy;
    summary.gravityEnergy += r.gravityEnergy;
    summary.kineticEnergy += r.kineticEnergy;
    summary.finite = summary.finite && r.finite;
  }
  summary.finite = summary.finite && std::isfinite(summary.omegaSquaredMax) &&
    std::isfinite(summary.stretchEnergy) && std::isfinite(summary.bendingEnergy);
  return summary;
}

} // namespace cloth
