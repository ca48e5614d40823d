// Gather-style force assembly over the particle grid, parallel over rows (Parallel.h),
// in three passes that each write only their own particle's memory:
//   0. every particle evaluates its east and north stretch segments (eq. 18, with
//      the section 4.1 damping): unit vector, length, tension, stiffness;
//   1. every particle evaluates the bending hinges and shear quadrants centred on
//      it, on those segments' unit vectors, advances their hysteresis branches
//      when asked, and stores the forces they exert on its neighbours
//      (CentreTerms);
//   2. every particle sums gravity, its four segments' tensions, air (eq. 21),
//      minus the reactions of its own hinges and quadrants, and what its
//      neighbours' hinges and quadrants exert on it.
// Each term (and each square root) is computed once, no two threads write the
// same memory, and the result does not depend on the number of threads.
#include "ForceAssembly.h"

#include "AirResistance.h"
#include "BendingForce.h"
#include "BendingHysteresis.h"
#include "HysteresisState.h"
#include "Parallel.h"
#include "ShearForce.h"
#include "ShearHysteresis.h"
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

/// One family of hysteresis branches (weft hinges, warp hinges or quadrants):
/// read from `branch`, and when `advanced` is set, advanced there
/// (HysteresisBranch.h) with the last deformation in `seen`.
struct BranchArray
{
  const double* branch = nullptr;
  double* advanced = nullptr; // the same array as branch, writable; null: read only
  double* seen = nullptr;

  /// The branch of `slot` once its deformation has moved to `now`.
  double at(std::size_t slot, double now, double transition, bool start) const
  {
    if (!advanced)
    {
      return branch[slot];
    }
    const double b = start ? 0.0 : advanceBranch(branch[slot], now - seen[slot], transition);
    advanced[slot] = b;
    seen[slot] = now;
    return b;
  }
};

struct HysteresisAccess
{
  BranchArray weft, warp, quadrant;
  bool start = false;
};

/// One arm from a centre particle: its unit vector, inverse length and far end.
struct Arm
{
  Vec3 unit;
  double inverseLength = 0.0;
  std::size_t end = 0;
};

ForceSummary assemble(const ClothState& s, const ModelParameters& model, double predictionStep,
  ForceField& out, const HysteresisAccess& hysteresis)
{
  const ClothGrid& g = s.grid;
  const int nx = g.nx;
  const int ny = g.ny;
  const double sigma = g.spacing;
  if (out.fx.size() != s.size() || out.segments.size() != s.size() || out.sheetNormal.size() != s.size())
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
  SegmentTerms* segments = out.segments.data();
  double* inverseMass = out.inverseMass.data();
  double* rootInverseMass = out.rootInverseMass.data();
  const Vec3 gravity = model.gravity;
  const double c0 = model.c0;
  const double damping = model.stretchDamping;
  const double c3 = model.c3;
  const Vec3 wind = model.wind;
  const double inverseDensity = 1.0 / model.arealDensity; // particle area = mass / w
  const double bendWeft = model.bendingRigidityWeft;
  const double bendWarp = model.bendingRigidityWarp;
  const double shear = model.shearRigidity;
  // Hysteresis needs its branch state; a state without it (never advanced) is
  // elastic.
  const bool weftHysteresis = model.bendingHysteresisWeft > 0.0 && s.weftBranch.size() == s.size();
  const bool warpHysteresis = model.bendingHysteresisWarp > 0.0 && s.warpBranch.size() == s.size();
  const double kt = model.bendingHysteresisTransition;
  const double hysteresisSlope = 1.0 / kt; // 1/Kt, m
  const bool shearHysteresis = model.shearHysteresis > 0.0 && s.quadrantBranch.size() == 4 * s.size();
  const double halfShearWidth = 0.5 * model.shearHysteresis;               // N/m
  const double phit = model.shearHysteresisTransition;
  const double shearSlope = 2.0 * halfShearWidth / phit; // N/m/rad
  double* shearAngleOut = out.shearAngle.data();
  double* weftCurvatureOut = out.weftCurvature.data();
  double* warpCurvatureOut = out.warpCurvature.data();
  Vec3* sheetNormalOut = out.sheetNormal.data();
  const std::size_t row = static_cast<std::size_t>(nx);

  // Per-row partial sums, added in row order afterwards: the energies come out
  // bit-identical whatever the number of threads.
  std::vector<RowAccumulator> rows(static_cast<std::size_t>(ny));

  // Pass 0: the east and north segment of every particle.
  parallelFor(0, ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    RowAccumulator& acc = rows[static_cast<std::size_t>(i)];
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      inverseMass[p] = 1.0 / m[p];
      rootInverseMass[p] = std::sqrt(inverseMass[p]);
      SegmentTerms& t = segments[p]; // in place, as the centre terms below
      t = SegmentTerms{};
      auto segment = [&](int k, std::size_t q) {
        const Vec3 d{ px[q] - px[p], py[q] - py[p], pz[q] - pz[p] };
        const double r = norm(d);
        const double inverseLength = 1.0 / r;
        const Vec3 u = inverseLength * d;
        const SegmentResponse now = stretchResponse(r, sigma, c0);
        const double closingSpeed = dot(Vec3{ vx[q] - vx[p], vy[q] - vy[p], vz[q] - vz[p] }, u);
        t.unit[k] = u;
        t.inverseLength[k] = inverseLength;
        t.tension[k] = now.force + stretchDampingForce(damping, m[p], m[q], closingSpeed);
        t.strain[k] = (r - sigma) / sigma;
        acc.stretchEnergy += now.energy;
        // Stiffness felt within the next step: axial d2U/dr2 at the predicted
        // lengths either side (it is 0 at sigma and grows away from it on both
        // wells, so its largest over [r - reach, r + reach] is at an end), and the
        // geometric (transverse) stiffness |F|/r.
        const double reach = predictionStep * std::abs(closingSpeed);
        const double longer = stretchResponse(r + reach, sigma, c0).stiffness;
        const double shorter = stretchResponse(std::max(r - reach, 0.5 * r), sigma, c0).stiffness;
        t.stiffness[k] = std::max({ longer, shorter, std::abs(now.force) * inverseLength });
      };
      // A cut specimen (ClothState::present) has no segment to a point outside it.
      if (j + 1 < nx && s.linked(p, p + 1))
      {
        segment(0, p + 1);
      }
      if (i + 1 < ny && s.linked(p, p + row))
      {
        segment(1, p + row);
      }
    }
  });

  // The four arms of particle p; inverseLength 0 where the grid (or the cut
  // specimen) has none.
  auto arms = [&](int i, int j, std::size_t p, Arm& east, Arm& west, Arm& north, Arm& south) {
    if (j + 1 < nx)
    {
      east = { segments[p].unit[0], segments[p].inverseLength[0], p + 1 };
    }
    if (j > 0)
    {
      west = { -1.0 * segments[p - 1].unit[0], segments[p - 1].inverseLength[0], p - 1 };
    }
    if (i + 1 < ny)
    {
      north = { segments[p].unit[1], segments[p].inverseLength[1], p + row };
    }
    if (i > 0)
    {
      south = { -1.0 * segments[p - row].unit[1], segments[p - row].inverseLength[1], p - row };
    }
  };

  // Pass 1: bending hinges and shear quadrants, each evaluated at its centre.
  const bool structural =
    bendWeft > 0.0 || bendWarp > 0.0 || shear > 0.0 || weftHysteresis || warpHysteresis || shearHysteresis;
  CentreTerms* terms = structural ? out.centreTerms.data() : nullptr;
  if (structural)
  {
    const bool start = hysteresis.start;
    parallelFor(0, ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
      RowAccumulator& acc = rows[static_cast<std::size_t>(i)];
      for (int j = 0; j < nx; ++j)
      {
        const std::size_t p = g.index(i, j);
        // Built in place: a local copy would be zeroed and then copied, 336
        // bytes twice per particle, which the profile showed as a hot spot.
        CentreTerms& t = terms[p];
        t = CentreTerms{};
        Arm east, west, north, south;
        arms(i, j, p, east, west, north, south);
        // The term's share of the stiffness bound, for each of its particles
        // (Gershgorin with the lightest of them: 1/m + 1/sqrt(m m') <= 2/m_min).
        auto share = [&](double& slot, double bound, std::size_t a, std::size_t b) {
          slot += 2.0 * bound * std::max(std::max(inverseMass[a], inverseMass[p]), inverseMass[b]);
        };
        const bool weftHinge =
          (bendWeft > 0.0 || weftHysteresis) && west.inverseLength > 0.0 && east.inverseLength > 0.0;
        const bool warpHinge =
          (bendWarp > 0.0 || warpHysteresis) && south.inverseLength > 0.0 && north.inverseLength > 0.0;
        double weftCurvature = 0.0, warpCurvature = 0.0;
        // The four quadrants (CentreTerms order): their arms and shear angles, and
        // from them the sheet normal the bending hysteresis needs, the normalised
        // mean of the unit shearing normals e1 x e2 / |e1 x e2| (section 3.4, as
        // AirResistance.h's surfaceNormal; |e1 x e2| = cos(phi) is at hand).
        const Arm* quadrantArms[4][2] = { { &east, &north }, { &north, &west }, { &west, &south },
          { &south, &east } };
        ArmPair pairs[4];
        ShearAngle angles[4];
        bool present[4] = { false, false, false, false };
        const bool shearing = shear > 0.0 || shearHysteresis;
        const bool needsNormal = (weftHysteresis && weftHinge) || (warpHysteresis && warpHinge);
        Vec3 normal;
        if (shearing || needsNormal)
        {
          for (int k = 0; k < 4; ++k)
          {
            const Arm& a = *quadrantArms[k][0];
            const Arm& b = *quadrantArms[k][1];
            present[k] = a.inverseLength > 0.0 && b.inverseLength > 0.0;
            if (present[k])
            {
              pairs[k] = armPair(a.unit, a.inverseLength, b.unit, b.inverseLength);
              angles[k] = shearAngle(pairs[k]);
              normal += angles[k].inverseSine * cross(pairs[k].e1, pairs[k].e2);
            }
          }
          const double length = norm(normal);
          normal = length > 1e-12 ? (1.0 / length) * normal : Vec3{};
        }
        if (needsNormal)
        {
          sheetNormalOut[p] = normal;
        }
        // One hinge (ends a and b around p): its elastic part and its loop, both
        // on the same arms; forces into slots, stiffness into omegaSlot. A weft
        // hinge stands for a strip of cloth sigma wide, half of that on the first
        // and last row (like the particle masses); likewise a warp hinge on the
        // first and last column.
        auto hinge = [&](const Arm& a, const Arm& b, double widthShare, double rigidity, bool loop,
                       double width, const BranchArray& branches, Vec3* slots, double& omegaSlot,
                       double& curvature) {
          const ArmPair pair = armPair(a.unit, a.inverseLength, b.unit, b.inverseLength);
          if (rigidity > 0.0)
          {
            const HingeResponse h = hingeResponse(pair, widthShare * rigidity, sigma);
            slots[0] += h.onFirst;
            slots[1] += h.onSecond;
            curvature = h.curvature;
            acc.bendingEnergy += h.energy;
            share(omegaSlot, h.stiffnessBound, a.end, b.end);
          }
          if (loop)
          {
            const double branch = branches.at(p, signedCurvature(pair, normal, sigma), kt, start);
            // The hysteretic moment (2HB/2) s, scaled by the width share.
            const double half = 0.5 * widthShare * width;
            const HysteresisForces f = bendingHysteresisForces(pair, normal, half * branch,
              2.0 * half * hysteresisSlope, sigma); // dM/dK <= 2 (2HB/2) / Kt
            slots[0] += f.onFirst;
            slots[1] += f.onSecond;
            share(omegaSlot, f.stiffnessBound, a.end, b.end);
          }
        };
        if (weftHinge)
        {
          hinge(west, east, (i == 0 || i == ny - 1) ? 0.5 : 1.0, bendWeft, weftHysteresis,
            model.bendingHysteresisWeft, hysteresis.weft, t.weftHinge, t.weftOmegaSquared, weftCurvature);
        }
        if (warpHinge)
        {
          hinge(south, north, (j == 0 || j == nx - 1) ? 0.5 : 1.0, bendWarp, warpHysteresis,
            model.bendingHysteresisWarp, hysteresis.warp, t.warpHinge, t.warpOmegaSquared, warpCurvature);
        }
        double angleSum = 0.0;
        int quadrants = 0;
        if (shearing)
        {
          for (int k = 0; k < 4; ++k)
          {
            if (!present[k])
            {
              continue;
            }
            const Arm& a = *quadrantArms[k][0];
            const Arm& b = *quadrantArms[k][1];
            const ArmPair& pair = pairs[k];
            const ShearAngle& angle = angles[k];
            const QuadrantResponse q = quadrantResponse(pair, angle, shear, sigma);
            t.quadrant[k][0] = q.onFirst;
            t.quadrant[k][1] = q.onSecond;
            acc.shearEnergy += q.energy;
            angleSum += std::abs(q.angle);
            ++quadrants;
            share(t.quadrantOmegaSquared[k], q.stiffnessBound, a.end, b.end);
            if (shearHysteresis)
            {
              const double branch = hysteresis.quadrant.at(4 * p + static_cast<std::size_t>(k), angle.phi, phit, start);
              const ShearHysteresisForces h =
                shearHysteresisForces(pair, angle, halfShearWidth * branch, shearSlope, sigma);
              t.quadrant[k][0] += h.onFirst;
              t.quadrant[k][1] += h.onSecond;
              share(t.quadrantOmegaSquared[k], h.stiffnessBound, a.end, b.end);
            }
          }
        }
        shearAngleOut[p] = quadrants > 0 ? angleSum / quadrants : 0.0;
        weftCurvatureOut[p] = weftCurvature;
        warpCurvatureOut[p] = warpCurvature;
      }
    });
  }
  else
  {
    std::fill(out.shearAngle.begin(), out.shearAngle.end(), 0.0);
    std::fill(out.weftCurvature.begin(), out.weftCurvature.end(), 0.0);
    std::fill(out.warpCurvature.begin(), out.warpCurvature.end(), 0.0);
  }

  // Pass 2: everything on each particle.
  parallelFor(0, ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    RowAccumulator acc = rows[static_cast<std::size_t>(i)]; // passes 0 and 1
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      const Vec3 pos{ px[p], py[p], pz[p] };
      const Vec3 vel{ vx[p], vy[p], vz[p] };
      const double mp = m[p];
      const double inverseMp = inverseMass[p];
      Vec3 force = mp * gravity - (mp * model.viscousDamping) * vel;
      double omegaSquared = 0.0;
      double strain = -1.0;
      Arm east, west, north, south;
      arms(i, j, p, east, west, north, south);

      // Segment k of particle owner, seen from p along arm (unit vector from p).
      auto segment = [&](const Arm& arm, std::size_t owner, int k) {
        const SegmentTerms& t = segments[owner];
        force += t.tension[k] * arm.unit;
        strain = std::max(strain, t.strain[k]);
        omegaSquared += t.stiffness[k] * (inverseMp + rootInverseMass[p] * rootInverseMass[arm.end]);
      };
      const bool hasEast = east.inverseLength > 0.0, hasWest = west.inverseLength > 0.0;
      const bool hasNorth = north.inverseLength > 0.0, hasSouth = south.inverseLength > 0.0;
      if (hasEast)
      {
        segment(east, p, 0);
      }
      if (hasWest)
      {
        segment(west, p - 1, 0);
      }
      if (hasNorth)
      {
        segment(north, p, 1);
      }
      if (hasSouth)
      {
        segment(south, p - row, 1);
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
        const Vec3 normal = surfaceNormal(hasEast ? &east.unit : nullptr, hasWest ? &west.unit : nullptr,
          hasNorth ? &north.unit : nullptr, hasSouth ? &south.unit : nullptr);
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
  });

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
  if (model.contact.selfCollision)
  {
    const SelfRepulsion repulsion =
      addSelfRepulsion(s, model, predictionStep, summary.speedMax, out.self, out.fx, out.fy, out.fz);
    summary.repulsionEnergy = repulsion.energy;
    summary.omegaSquaredMax = std::max(summary.omegaSquaredMax, repulsion.omegaSquaredMax);
  }
  else
  {
    out.self.pairs = 0;
    out.self.start.clear();
    out.self.stiffness.clear();
  }
  summary.finite = summary.finite && std::isfinite(summary.omegaSquaredMax) &&
    std::isfinite(summary.stretchEnergy) && std::isfinite(summary.bendingEnergy) &&
    std::isfinite(summary.shearEnergy) && std::isfinite(summary.repulsionEnergy);
  return summary;
}

} // namespace

ForceSummary computeForces(const ClothState& s, const ModelParameters& model,
  double predictionStep, ForceField& out)
{
  HysteresisAccess read;
  read.weft.branch = s.weftBranch.data();
  read.warp.branch = s.warpBranch.data();
  read.quadrant.branch = s.quadrantBranch.data();
  return assemble(s, model, predictionStep, out, read);
}

ForceSummary advanceHysteresisAndComputeForces(ClothState& s, const ModelParameters& model,
  double predictionStep, ForceField& out, bool start)
{
  prepareHysteresisState(s, model);
  HysteresisAccess advance;
  advance.start = start;
  advance.weft = { s.weftBranch.data(), s.weftBranch.data(), s.weftCurvatureSeen.data() };
  advance.warp = { s.warpBranch.data(), s.warpBranch.data(), s.warpCurvatureSeen.data() };
  advance.quadrant = { s.quadrantBranch.data(), s.quadrantBranch.data(), s.quadrantAngleSeen.data() };
  return assemble(s, model, predictionStep, out, advance);
}

} // namespace cloth
