// Gather-style force assembly over the particle grid, OpenMP-parallel over rows,
// in two passes that each write only their own particle's memory:
//   1. every particle evaluates the bending hinges and shear quadrants centred on
//      it and stores the forces they exert on its neighbours (CentreTerms);
//   2. every particle sums gravity, its four stretch segments (eq. 18, with the
//      section 4.1 damping), air (eq. 21), minus the reactions of its own hinges
//      and quadrants, and what its neighbours' hinges and quadrants exert on it.
// Each term is computed once, no two threads write the same memory, and the
// result does not depend on the number of threads.
#include "ForceAssembly.h"

#include "AirResistance.h"
#include "BendingForce.h"
#include "BendingHysteresis.h"
#include "ShearHysteresis.h"
#include "ShearForce.h"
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
  double shearEnergy = 0.0;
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
  const double shear = model.shearRigidity;
  // Hysteresis needs its branch state; a state without it (not yet advanced)
  // is elastic.
  const bool weftHysteresis = model.bendingHysteresisWeft > 0.0 && s.weftBranch.size() == s.size();
  const bool warpHysteresis = model.bendingHysteresisWarp > 0.0 && s.warpBranch.size() == s.size();
  const double hysteresisSlope = 1.0 / model.bendingHysteresisTransition; // 1/Kt, m
  const bool shearHysteresis = model.shearHysteresis > 0.0 && s.quadrantBranch.size() == 4 * s.size();
  const double halfShearWidth = 0.5 * model.shearHysteresis;               // N/m
  const double shearSlope = 2.0 * halfShearWidth / model.shearHysteresisTransition; // N/m/rad
  double* shearAngleOut = out.shearAngle.data();
  double* weftCurvatureOut = out.weftCurvature.data();
  double* warpCurvatureOut = out.warpCurvature.data();
  const auto position = [&](std::size_t q) { return Vec3{ px[q], py[q], pz[q] }; };

  // Per-row partial sums, added in row order afterwards: the energies come out
  // bit-identical whatever the number of threads.
  std::vector<RowAccumulator> rows(static_cast<std::size_t>(ny));

  // Pass 1: bending hinges and shear quadrants, each evaluated at its centre.
  const bool structural =
    bendWeft > 0.0 || bendWarp > 0.0 || shear > 0.0 || weftHysteresis || warpHysteresis || shearHysteresis;
  CentreTerms* terms = structural ? out.centreTerms.data() : nullptr;
  if (structural)
  {
#pragma omp parallel for schedule(static)
    for (int i = 0; i < ny; ++i)
    {
      RowAccumulator& acc = rows[static_cast<std::size_t>(i)];
      const std::size_t row = static_cast<std::size_t>(nx);
      for (int j = 0; j < nx; ++j)
      {
        const std::size_t p = g.index(i, j);
        CentreTerms t{};
        const Vec3 centre = position(p);
        // The term's share of the stiffness bound, for each of its particles
        // (Gershgorin with the lightest of them: 1/m + 1/sqrt(m m') <= 2/m_min).
        auto share = [&](double& slot, double bound, std::size_t a, std::size_t b) {
          slot += 2.0 * bound / std::min({ m[a], m[p], m[b] });
        };
        // A weft hinge stands for a strip of cloth sigma wide, half of that on the
        // first and last row (like the particle masses); likewise a warp hinge on
        // the first and last column.
        double weftCurvature = 0.0, warpCurvature = 0.0;
        Vec3 normal;
        if ((weftHysteresis && j > 0 && j + 1 < nx) || (warpHysteresis && i > 0 && i + 1 < ny))
        {
          normal = gridNormal(s, i, j);
        }
        // The hysteretic moment (2HB/2) s of a hinge, scaled by its width share.
        // One hinge (ends a and b around p): its elastic part and its loop, both
        // on the same arms; forces into slots, stiffness into omegaSlot.
        auto hinge = [&](std::size_t a, std::size_t b, double widthShare, double rigidity, bool loop,
                       double width, double branch, Vec3* slots, double& omegaSlot, double& curvature) {
          const ArmPair arms = armPair(position(a), centre, position(b));
          if (rigidity > 0.0)
          {
            const HingeResponse h = hingeResponse(arms, widthShare * rigidity, sigma);
            slots[0] += h.onFirst;
            slots[1] += h.onSecond;
            curvature = h.curvature;
            acc.bendingEnergy += h.energy;
            share(omegaSlot, h.stiffnessBound, a, b);
          }
          if (loop)
          {
            // The hysteretic moment (2HB/2) s, scaled by the width share.
            const double half = 0.5 * widthShare * width;
            const HysteresisForces f = bendingHysteresisForces(arms, normal, half * branch,
              2.0 * half * hysteresisSlope, sigma); // dM/dK <= 2 (2HB/2) / Kt
            slots[0] += f.onFirst;
            slots[1] += f.onSecond;
            share(omegaSlot, f.stiffnessBound, a, b);
          }
        };
        const double weftShare = (i == 0 || i == ny - 1) ? 0.5 : 1.0;
        const double warpShare = (j == 0 || j == nx - 1) ? 0.5 : 1.0;
        if ((bendWeft > 0.0 || weftHysteresis) && j > 0 && j + 1 < nx)
        {
          hinge(p - 1, p + 1, weftShare, bendWeft, weftHysteresis, model.bendingHysteresisWeft,
            weftHysteresis ? s.weftBranch[p] : 0.0, t.weftHinge, t.weftOmegaSquared, weftCurvature);
        }
        if ((bendWarp > 0.0 || warpHysteresis) && i > 0 && i + 1 < ny)
        {
          hinge(p - row, p + row, warpShare, bendWarp, warpHysteresis, model.bendingHysteresisWarp,
            warpHysteresis ? s.warpBranch[p] : 0.0, t.warpHinge, t.warpOmegaSquared, warpCurvature);
        }
        double angleSum = 0.0;
        int quadrants = 0;
        if (shear > 0.0 || shearHysteresis)
        {
          // (present, first arm end, second arm end) in the CentreTerms order.
          const auto arms = quadrantArms(g, i, j);
          for (int k = 0; k < 4; ++k)
          {
            if (!arms[k].present)
            {
              continue;
            }
            const ArmPair quadrant = armPair(position(arms[k].first), centre, position(arms[k].second));
            const QuadrantResponse q = quadrantResponse(quadrant, shear, sigma);
            t.quadrant[k][0] = q.onFirst;
            t.quadrant[k][1] = q.onSecond;
            acc.shearEnergy += q.energy;
            angleSum += std::abs(q.angle);
            ++quadrants;
            share(t.quadrantOmegaSquared[k], q.stiffnessBound, arms[k].first, arms[k].second);
            if (shearHysteresis)
            {
              const ShearHysteresisForces h = shearHysteresisForces(
                quadrant, halfShearWidth * s.quadrantBranch[4 * p + k], shearSlope, sigma);
              t.quadrant[k][0] += h.onFirst;
              t.quadrant[k][1] += h.onSecond;
              share(t.quadrantOmegaSquared[k], h.stiffnessBound, arms[k].first, arms[k].second);
            }
          }
        }
        shearAngleOut[p] = quadrants > 0 ? angleSum / quadrants : 0.0;
        weftCurvatureOut[p] = weftCurvature;
        warpCurvatureOut[p] = warpCurvature;
        terms[p] = t;
      }
    }
  }
  else
  {
    std::fill(out.shearAngle.begin(), out.shearAngle.end(), 0.0);
    std::fill(out.weftCurvature.begin(), out.weftCurvature.end(), 0.0);
    std::fill(out.warpCurvature.begin(), out.warpCurvature.end(), 0.0);
  }

#pragma omp parallel for schedule(static)
  for (int i = 0; i < ny; ++i)
  {
    RowAccumulator acc = rows[static_cast<std::size_t>(i)]; // pass 1's energies
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      const Vec3 pos{ px[p], py[p], pz[p] };
      const Vec3 vel{ vx[p], vy[p], vz[p] };
      const double mp = m[p];
      Vec3 force = mp * gravity - (mp * model.viscousDamping) * vel;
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

      if (terms)
      {
        // Own hinges and quadrants: the centre takes minus the forces on the ends.
        const CentreTerms& own = terms[p];
        Vec3 reaction = own.weftHinge[0] + own.weftHinge[1] + own.warpHinge[0] + own.warpHinge[1];
        for (const auto& q : own.quadrant)
        {
          reaction += q[0] + q[1];
        }
        force -= reaction;
        omegaSquared += own.totalOmegaSquared();
        // Neighbours' terms with p as an arm end (see CentreTerms for the slots),
        // with the stiffness shares of exactly those terms.
        if (hasEast)
        {
          const CentreTerms& t = terms[p + 1]; // p is its west end
          force += t.weftHinge[0] + t.quadrant[1][1] + t.quadrant[2][0];
          omegaSquared += t.weftOmegaSquared + t.quadrantOmegaSquared[1] + t.quadrantOmegaSquared[2];
        }
        if (hasWest)
        {
          const CentreTerms& t = terms[p - 1]; // p is its east end
          force += t.weftHinge[1] + t.quadrant[0][0] + t.quadrant[3][1];
          omegaSquared += t.weftOmegaSquared + t.quadrantOmegaSquared[0] + t.quadrantOmegaSquared[3];
        }
        if (hasNorth)
        {
          const CentreTerms& t = terms[p + row]; // p is its south end
          force += t.warpHinge[0] + t.quadrant[2][1] + t.quadrant[3][0];
          omegaSquared += t.warpOmegaSquared + t.quadrantOmegaSquared[2] + t.quadrantOmegaSquared[3];
        }
        if (hasSouth)
        {
          const CentreTerms& t = terms[p - row]; // p is its north end
          force += t.warpHinge[1] + t.quadrant[0][1] + t.quadrant[1][0];
          omegaSquared += t.warpOmegaSquared + t.quadrantOmegaSquared[0] + t.quadrantOmegaSquared[1];
        }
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
    summary.dampingRateMax = std::max(
      summary.dampingRateMax, 2.0 * c3 * r.airSpeedMax * inverseDensity + model.viscousDamping);
    summary.strainMax = std::max(summary.strainMax, r.strainMax);
    summary.stretchEnergy += r.stretchEnergy;
    summary.bendingEnergy += r.bendingEnergy;
    summary.shearEnergy += r.shearEnergy;
    summary.gravityEnergy += r.gravityEnergy;
    summary.kineticEnergy += r.kineticEnergy;
    summary.finite = summary.finite && r.finite;
  }
  summary.finite = summary.finite && std::isfinite(summary.omegaSquaredMax) &&
    std::isfinite(summary.stretchEnergy) && std::isfinite(summary.bendingEnergy) &&
    std::isfinite(summary.shearEnergy);
  return summary;
}

} // namespace cloth
