// Gather-style force assembly over the particle grid, parallel over rows (Parallel.h),
// in three passes that each write only their own particle's memory:
//   0. every particle evaluates its east and north stretch segments (eq. 18, with
//      the section 4.1 damping): unit vector, length, tension, stiffness;
//   1. every particle evaluates the bending hinges and shear quadrants centred on
//      it (and the twist of the cell north-east of it), on those segments' unit
//      vectors, advances their hysteresis branches
//      when asked, and stores the forces they exert on its neighbours
//      (CentreTerms);
//   2. every particle sums gravity, its four segments' tensions, air (eq. 21),
//      minus the reactions of its own hinges and quadrants, and what its
//      neighbours' hinges and quadrants exert on it.
// Each term (and each square root) is computed once, no two threads write the
// same memory, and the result does not depend on the number of threads.
#include "ForceAssembly.h"

#include "MaterialDamping.h"

#include "AirResistance.h"
#include "BendingForce.h"
#include "BendingHysteresis.h"
#include "HingeShare.h"
#include "HysteresisState.h"
#include "Parallel.h"
#include "ShearForce.h"
#include "ShearHysteresis.h"
#include "StretchDamping.h"
#include "StretchForce.h"
#include "TermConstants.h"
#include "TwistForce.h"

#include <algorithm>
#include <cmath>

namespace cloth
{

namespace
{

struct RowAccumulator
{
  double omegaSquaredMax = 0.0;
  // The largest of a particle's shares of the elastic hinges', cells' and
  // quadrants' stiffness bound, rad^2/s^2: what StiffnessDamping multiplies
  // into a rate.
  double termOmegaSquaredMax = 0.0;
  double speedMax = 0.0;
  double accelerationMax = 0.0;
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

/// What the three passes read and write, fetched once per assembly: the state's
/// and the output's arrays and the model's constants.
struct Assembly : TermConstants
{
  const double predictionStep; // s
  const double* px;
  const double* py;
  const double* pz;
  const double* vx;
  const double* vy;
  const double* vz;
  const double* m;
  const std::uint8_t* pinned;
  double* fx;
  double* fy;
  double* fz;
  double* strainOut;
  SegmentTerms* segments;
  double* inverseMass;
  double* rootInverseMass;
  const Vec3 gravity;
  const double c0;
  const double damping;
  const double stiffnessDamping; // beta, s (MaterialDamping.h)
  const double c3;
  const Vec3 wind;
  const double hysteresisSlope; // 1/Kt, m
  const double shearSlope; // N/m/rad
  double* shearAngleOut;
  double* weftCurvatureOut;
  double* warpCurvatureOut;
  Vec3* sheetNormalOut;
  const HysteresisAccess& hysteresis;
  // Pass 1's output, null when the model has no bending, shear or hysteresis.
  CentreTerms* terms = nullptr;

  Assembly(const ClothState& state, const ModelParameters& parameters, double prediction, ForceField& out,
    const HysteresisAccess& access)
    : TermConstants(state, parameters)
    , predictionStep(prediction)
    , px(s.x.data())
    , py(s.y.data())
    , pz(s.z.data())
    , vx(s.vx.data())
    , vy(s.vy.data())
    , vz(s.vz.data())
    , m(s.mass.data())
    , pinned(s.pinned.data())
    , fx(out.fx.data())
    , fy(out.fy.data())
    , fz(out.fz.data())
    , strainOut(out.strain.data())
    , segments(out.segments.data())
    , inverseMass(out.inverseMass.data())
    , rootInverseMass(out.rootInverseMass.data())
    , gravity(model.gravity)
    , c0(model.c0)
    , damping(model.stretchDamping)
    , stiffnessDamping(model.stiffnessDamping)
    , c3(model.c3)
    , wind(model.wind)
    , hysteresisSlope(1.0 / kt)
    , shearSlope(2.0 * halfShearWidth / phit)
    , shearAngleOut(out.shearAngle.data())
    , weftCurvatureOut(out.weftCurvature.data())
    , warpCurvatureOut(out.warpCurvature.data())
    , sheetNormalOut(out.sheetNormal.data())
    , hysteresis(access)
  {
  }
};

/// A particle with its four arms; inverseLength 0 where the grid (or the cut
/// specimen) has none.
struct Site
{
  int i = 0, j = 0;
  std::size_t p = 0;
  Arm east, west, north, south;

  bool hasEast() const { return east.inverseLength > 0.0; }
  bool hasWest() const { return west.inverseLength > 0.0; }
  bool hasNorth() const { return north.inverseLength > 0.0; }
  bool hasSouth() const { return south.inverseLength > 0.0; }
};

/// The particle at row i, column j and its arms, from pass 0's segments.
Site siteAt(const Assembly& c, int i, int j)
{
  Site site;
  site.i = i;
  site.j = j;
  const std::size_t p = c.g.index(i, j);
  site.p = p;
  const SegmentTerms* segments = c.segments;
  if (j + 1 < c.nx)
  {
    site.east = { segments[p].unit[0], segments[p].inverseLength[0], p + 1 };
  }
  if (j > 0)
  {
    site.west = { -1.0 * segments[p - 1].unit[0], segments[p - 1].inverseLength[0], p - 1 };
  }
  if (i + 1 < c.ny)
  {
    site.north = { segments[p].unit[1], segments[p].inverseLength[1], p + c.row };
  }
  if (i > 0)
  {
    site.south = { -1.0 * segments[p - c.row].unit[1], segments[p - c.row].inverseLength[1], p - c.row };
  }
  return site;
}

// ---- Pass 0: stretch segments ----------------------------------------------

/// Segment k of particle p, to q (eq. 18 with the section 4.1 damping), into t.
void stretchSegment(const Assembly& c, RowAccumulator& acc, SegmentTerms& t, int k, std::size_t p, std::size_t q)
{
  const double* px = c.px;
  const double* py = c.py;
  const double* pz = c.pz;
  const double* vx = c.vx;
  const double* vy = c.vy;
  const double* vz = c.vz;
  const double sigma = c.sigma;
  const Vec3 d{ px[q] - px[p], py[q] - py[p], pz[q] - pz[p] };
  const double r = norm(d);
  const double inverseLength = 1.0 / r;
  const Vec3 u = inverseLength * d;
  const SegmentResponse now = stretchResponse(r, sigma, c.c0);
  const double closingSpeed = dot(Vec3{ vx[q] - vx[p], vy[q] - vy[p], vz[q] - vz[p] }, u);
  t.unit[k] = u;
  t.inverseLength[k] = inverseLength;
  t.tension[k] = now.force + stretchDampingForce(c.damping, c.m[p], c.m[q], closingSpeed);
  t.strain[k] = (r - sigma) / sigma;
  acc.stretchEnergy += now.energy;
  // Stiffness felt within the next step: axial d2U/dr2 at the predicted
  // lengths either side (it is 0 at sigma and grows away from it on both
  // wells, so its largest over [r - reach, r + reach] is at an end), and the
  // geometric (transverse) stiffness |F|/r.
  const double reach = c.predictionStep * std::abs(closingSpeed);
  const double longer = stretchResponse(r + reach, sigma, c.c0).stiffness;
  const double shorter = stretchResponse(std::max(r - reach, 0.5 * r), sigma, c.c0).stiffness;
  t.stiffness[k] = std::max({ longer, shorter, std::abs(now.force) * inverseLength });
}

/// Pass 0 on row i: the east and north segment of every particle, and its
/// inverse masses.
void stretchSegmentsRow(const Assembly& c, int i, RowAccumulator& acc)
{
  for (int j = 0; j < c.nx; ++j)
  {
    const std::size_t p = c.g.index(i, j);
    c.inverseMass[p] = 1.0 / c.m[p];
    c.rootInverseMass[p] = std::sqrt(c.inverseMass[p]);
    SegmentTerms& t = c.segments[p]; // in place, as the centre terms below
    t = SegmentTerms{};
    // A cut specimen (ClothState::present) has no segment to a point outside it.
    if (j + 1 < c.nx && c.s.linked(p, p + 1))
    {
      stretchSegment(c, acc, t, 0, p, p + 1);
    }
    if (i + 1 < c.ny && c.s.linked(p, p + c.row))
    {
      stretchSegment(c, acc, t, 1, p, p + c.row);
    }
  }
}

// ---- Pass 1: bending hinges and shear quadrants at their centres -----------

/// Pass 1 at one centre particle: its site, the terms it stores and the row's
/// sums.
struct CentrePass
{
  const Assembly& c;
  const Site& site;
  CentreTerms& t;
  RowAccumulator& acc;

  /// The velocity of particle q relative to the centre, m/s.
  Vec3 relativeVelocity(std::size_t q) const
  {
    const std::size_t p = site.p;
    return { c.vx[q] - c.vx[p], c.vy[q] - c.vy[p], c.vz[q] - c.vz[p] };
  }

  /// Adds a term's share of the stiffness bound, for each of its particles
  /// (Gershgorin with the lightest of them: 1/m + 1/sqrt(m m') <= 2/m_min).
  void share(OmegaShare& slot, double bound, std::size_t a, std::size_t b) const
  {
    const double* inverseMass = c.inverseMass;
    slot.all += 2.0 * bound * std::max(std::max(inverseMass[a], inverseMass[site.p]), inverseMass[b]);
  }

  /// The largest eigenvalue of M^-1 k G G^T for a rank-one elastic term of
  /// stiffness k and gradient (ga, go, gb) on the ends and the centre,
  /// k sum |g_i|^2 / m_i, into slot.elastic: summed over the terms on each
  /// particle it bounds the damped terms' M^-1 K (x^T K x = sum_t k (g_t.x)^2
  /// <= sum_p |x_p|^2 sum_{t on p} k |g_t|^2 by Cauchy-Schwarz).
  void dampedShare(OmegaShare& slot, double k, double ga, double go, double gb, std::size_t a, std::size_t b) const
  {
    const double* inverseMass = c.inverseMass;
    slot.elastic += k * (ga * inverseMass[a] + go * inverseMass[site.p] + gb * inverseMass[b]);
  }
};

/// The four quadrants of a centre (CentreTerms order): their arms, and where
/// both arms exist, the arm pair and its shear angle.
struct Quadrants
{
  const Arm* arms[4][2];
  ArmPair pairs[4];
  ShearAngle angles[4];
  bool present[4] = { false, false, false, false };

  explicit Quadrants(const Site& site)
    : arms{ { &site.east, &site.north }, { &site.north, &site.west }, { &site.west, &site.south },
      { &site.south, &site.east } }
  {
  }

  /// Evaluates the present quadrants' arm pairs and angles, and from them returns
  /// the sheet normal the bending hysteresis needs, the normalised mean of the
  /// unit shearing normals e1 x e2 / |e1 x e2| (section 3.4, as AirResistance.h's
  /// surfaceNormal; |e1 x e2| = cos(phi) is at hand).
  Vec3 evaluate()
  {
    Vec3 normal;
    for (int k = 0; k < 4; ++k)
    {
      const Arm& a = *arms[k][0];
      const Arm& b = *arms[k][1];
      present[k] = a.inverseLength > 0.0 && b.inverseLength > 0.0;
      if (present[k])
      {
        pairs[k] = armPair(a.unit, a.inverseLength, b.unit, b.inverseLength);
        angles[k] = shearAngle(pairs[k]);
        normal += angles[k].inverseSine * cross(pairs[k].e1, pairs[k].e2);
      }
    }
    const double length = norm(normal);
    return length > 1e-12 ? (1.0 / length) * normal : Vec3{};
  }
};

/// One family of bending hinges (weft or warp) as pass 1 evaluates it.
struct HingeFamily
{
  double rigidity;             // elastic bending rigidity (model.bendingRigidity*)
  bool loop;                   // with hysteresis
  double width;                // the loop's width 2HB (model.bendingHysteresis*)
  const BranchArray& branches; // its hysteresis branches
};

/// One hinge (ends a and b around the centre): its elastic part and its loop,
/// both on the same arms; forces into slots, stiffness into omegaSlot. A weft
/// hinge stands for a strip of cloth sigma wide, half of that on the first
/// and last row (like the particle masses); likewise a warp hinge on the
/// first and last column.
void bendingHinge(const CentrePass& at, const Vec3& normal, const Arm& a, const Arm& b, const HingeShare& share,
  const HingeFamily& family, Vec3* slots, OmegaShare& omegaSlot, double& curvature)
{
  const Assembly& c = at.c;
  const ArmPair pair = armPair(a.unit, a.inverseLength, b.unit, b.inverseLength);
  if (family.rigidity > 0.0)
  {
    const double rigidity = share.elastic * family.rigidity;
    const HingeResponse h = hingeResponse(pair, rigidity, c.sigma);
    slots[0] += h.onFirst;
    slots[1] += h.onSecond;
    if (c.stiffnessDamping > 0.0)
    {
      const TermDamping d = hingeDamping(pair, c.stiffnessDamping * rigidity,
        at.relativeVelocity(a.end), at.relativeVelocity(b.end));
      slots[0] += d.onFirst;
      slots[1] += d.onSecond;
    }
    curvature = h.curvature;
    at.acc.bendingEnergy += h.energy;
    at.share(omegaSlot, h.stiffnessBound, a.end, b.end);
    // B J^T J, J = (P1 / l1, -(P1 / l1 + P2 / l2), P2 / l2): |P|_F^2 = 2 per arm.
    const double l1 = pair.inverseL1, l2 = pair.inverseL2;
    at.dampedShare(omegaSlot, rigidity, 2.0 * l1 * l1, 2.0 * (l1 + l2) * (l1 + l2),
      2.0 * l2 * l2, a.end, b.end);
  }
  if (family.loop)
  {
    const double branch =
      family.branches.at(at.site.p, signedCurvature(pair, normal, c.sigma), c.kt, c.hysteresis.start);
    // The hysteretic moment (2HB/2) s, scaled by the hinge's loop share.
    const double half = 0.5 * share.loop * family.width;
    const HysteresisForces f = bendingHysteresisForces(pair, normal, half * branch,
      2.0 * half * c.hysteresisSlope, c.sigma); // dM/dK <= 2 (2HB/2) / Kt
    slots[0] += f.onFirst;
    slots[1] += f.onSecond;
    at.share(omegaSlot, f.stiffnessBound, a.end, b.end);
  }
}

/// The present shear quadrants of the centre, elastic and hysteretic, into
/// at.t; returns their mean |phi| (0 without quadrants).
double shearQuadrants(const CentrePass& at, const Quadrants& quadrants)
{
  const Assembly& c = at.c;
  CentreTerms& t = at.t;
  double angleSum = 0.0;
  int count = 0;
  for (int k = 0; k < 4; ++k)
  {
    if (!quadrants.present[k])
    {
      continue;
    }
    const Arm& a = *quadrants.arms[k][0];
    const Arm& b = *quadrants.arms[k][1];
    const ArmPair& pair = quadrants.pairs[k];
    const ShearAngle& angle = quadrants.angles[k];
    const QuadrantResponse q = quadrantResponse(pair, angle, c.shear, c.sigma);
    t.quadrant[k][0] = q.onFirst;
    t.quadrant[k][1] = q.onSecond;
    if (c.stiffnessDamping > 0.0)
    {
      const TermDamping d = quadrantDamping(pair, angle, c.stiffnessDamping * 0.25 * c.shear * c.sigma * c.sigma,
        at.relativeVelocity(a.end), at.relativeVelocity(b.end));
      t.quadrant[k][0] += d.onFirst;
      t.quadrant[k][1] += d.onSecond;
    }
    at.acc.shearEnergy += q.energy;
    angleSum += std::abs(q.angle);
    ++count;
    at.share(t.quadrantOmegaSquared[k], q.stiffnessBound, a.end, b.end);
    {
      // G' grad phi grad phi^T, grad phi = (g1, -(g1 + g2), g2) / cos phi.
      const Vec3 g1 = pair.cosineGradientFirst(), g2 = pair.cosineGradientSecond();
      const double turn = angle.inverseSine * angle.inverseSine;
      at.dampedShare(t.quadrantOmegaSquared[k], 0.25 * c.shear * c.sigma * c.sigma, turn * dot(g1, g1),
        turn * dot(g1 + g2, g1 + g2), turn * dot(g2, g2), a.end, b.end);
    }
    if (c.shearHysteresis)
    {
      const double branch = c.hysteresis.quadrant.at(
        4 * at.site.p + static_cast<std::size_t>(k), angle.phi, c.phit, c.hysteresis.start);
      const ShearHysteresisForces h =
        shearHysteresisForces(pair, angle, c.halfShearWidth * branch, c.shearSlope, c.sigma);
      t.quadrant[k][0] += h.onFirst;
      t.quadrant[k][1] += h.onSecond;
      at.share(t.quadrantOmegaSquared[k], h.stiffnessBound, a.end, b.end);
    }
  }
  return count > 0 ? angleSum / count : 0.0;
}

/// The twist of the cell north-east of particle (i, j) (TwistForce.h), when the
/// cell exists: the forces on its other three corners into at.t (the centre
/// takes minus their sum), its energy with the bending's.
void twistCell(const CentrePass& at, int i, int j)
{
  const Assembly& c = at.c;
  std::size_t corner[4];
  if (!cellCorners(c.s, i, j, corner))
  {
    return;
  }
  const CellTwist cell = cellTwist(c.s, corner);
  const double generalized = c.twist * cell.volume; // dU/dV, J/m^3
  for (int k = 0; k < 3; ++k)
  {
    at.t.twist[k] = -generalized * cell.gradient[k + 1];
  }
  if (c.stiffnessDamping > 0.0)
  {
    Vec3 velocity[4], damping[4];
    for (int q = 0; q < 4; ++q)
    {
      velocity[q] = { c.vx[corner[q]], c.vy[corner[q]], c.vz[corner[q]] };
    }
    twistDamping(cell, c.stiffnessDamping * c.twist, velocity, damping);
    for (int k = 0; k < 3; ++k)
    {
      at.t.twist[k] += damping[k + 1];
    }
  }
  at.acc.bendingEnergy += 0.5 * generalized * cell.volume;
  double inverseMass = 0.0;
  for (const std::size_t q : corner)
  {
    inverseMass = std::max(inverseMass, c.inverseMass[q]);
  }
  double damped = 0.0; // k sum |grad V_q|^2 / m_q, as CentrePass::dampedShare
  for (int q = 0; q < 4; ++q)
  {
    damped += c.twist * dot(cell.gradient[q], cell.gradient[q]) * c.inverseMass[corner[q]];
  }
  at.t.twistOmegaSquared = { 2.0 * twistStiffnessBound(cell, c.twist) * inverseMass, damped };
}

/// Pass 1 at particle (i, j): the hinges and quadrants centred on it, with the
/// forces they exert on its neighbours stored in its CentreTerms.
void centreTermsAt(const Assembly& c, int i, int j, RowAccumulator& acc)
{
  const Site site = siteAt(c, i, j);
  const std::size_t p = site.p;
  // Built in place: a local copy would be zeroed and then copied, 336
  // bytes twice per particle, which the profile showed as a hot spot.
  CentreTerms& t = c.terms[p];
  t = CentreTerms{};
  const CentrePass at{ c, site, t, acc };
  const bool weftHinge =
    (c.bendWeft > 0.0 || c.weftHysteresis) && site.hasWest() && site.hasEast();
  const bool warpHinge =
    (c.bendWarp > 0.0 || c.warpHysteresis) && site.hasSouth() && site.hasNorth();
  double weftCurvature = 0.0, warpCurvature = 0.0;
  Quadrants quadrants(site);
  const bool shearing = c.shear > 0.0 || c.shearHysteresis;
  const bool needsNormal = (c.weftHysteresis && weftHinge) || (c.warpHysteresis && warpHinge);
  Vec3 normal;
  if (shearing || needsNormal)
  {
    normal = quadrants.evaluate();
  }
  if (needsNormal)
  {
    c.sheetNormalOut[p] = normal;
  }
  if (weftHinge)
  {
    const HingeFamily weft{ c.bendWeft, c.weftHysteresis, c.model.bendingHysteresisWeft, c.hysteresis.weft };
    bendingHinge(at, normal, site.west, site.east, weftHingeShare(c.s, i, j), weft, t.weftHinge,
      t.weftOmegaSquared, weftCurvature);
  }
  if (warpHinge)
  {
    const HingeFamily warp{ c.bendWarp, c.warpHysteresis, c.model.bendingHysteresisWarp, c.hysteresis.warp };
    bendingHinge(at, normal, site.south, site.north, warpHingeShare(c.s, i, j), warp, t.warpHinge,
      t.warpOmegaSquared, warpCurvature);
  }
  c.shearAngleOut[p] = shearing ? shearQuadrants(at, quadrants) : 0.0;
  if (c.twist > 0.0)
  {
    twistCell(at, i, j);
  }
  c.weftCurvatureOut[p] = weftCurvature;
  c.warpCurvatureOut[p] = warpCurvature;
}

// ---- Pass 2: gather everything on each particle ----------------------------

/// Pass 2's sums on one particle.
struct Gathered
{
  Vec3 force;                // N
  double omegaSquared = 0.0; // rad^2/s^2
  double dampedOmegaSquared = 0.0; // the hinges', cells' and quadrants' elastic shares (OmegaShare)

  void add(const OmegaShare& share)
  {
    omegaSquared += share.all;
    dampedOmegaSquared += share.elastic;
  }
  double strain = -1.0;
};

/// Segment k of particle owner, seen from p along arm (unit vector from p).
void gatherSegment(const Assembly& c, std::size_t p, const Arm& arm, std::size_t owner, int k, Gathered& sum)
{
  const SegmentTerms& t = c.segments[owner];
  sum.force += t.tension[k] * arm.unit;
  sum.strain = std::max(sum.strain, t.strain[k]);
  sum.omegaSquared += t.stiffness[k] * (c.inverseMass[p] + c.rootInverseMass[p] * c.rootInverseMass[arm.end]);
}

/// The four segments of the particle.
void gatherSegments(const Assembly& c, const Site& site, Gathered& sum)
{
  const std::size_t p = site.p;
  if (site.hasEast())
  {
    gatherSegment(c, p, site.east, p, 0, sum);
  }
  if (site.hasWest())
  {
    gatherSegment(c, p, site.west, p - 1, 0, sum);
  }
  if (site.hasNorth())
  {
    gatherSegment(c, p, site.north, p, 1, sum);
  }
  if (site.hasSouth())
  {
    gatherSegment(c, p, site.south, p - c.row, 1, sum);
  }
}

/// The hinges and quadrants that act on the particle: its own and its
/// neighbours' (pass 1).
void gatherCentreTerms(const Assembly& c, const Site& site, Gathered& sum)
{
  const CentreTerms* terms = c.terms;
  const std::size_t p = site.p;
  // Own hinges and quadrants: the centre takes minus the forces on the ends.
  const CentreTerms& own = terms[p];
  Vec3 reaction = own.weftHinge[0] + own.weftHinge[1] + own.warpHinge[0] + own.warpHinge[1] + own.twist[0] +
    own.twist[1] + own.twist[2];
  for (const auto& q : own.quadrant)
  {
    reaction += q[0] + q[1];
  }
  sum.force -= reaction;
  sum.add(own.totalOmegaSquared());
  // Neighbours' terms with p as an arm end (see CentreTerms for the slots),
  // with the stiffness shares of exactly those terms.
  if (site.hasEast())
  {
    const CentreTerms& t = terms[p + 1]; // p is its west end
    sum.force += t.weftHinge[0] + t.quadrant[1][1] + t.quadrant[2][0];
    sum.add(t.weftOmegaSquared + t.quadrantOmegaSquared[1] + t.quadrantOmegaSquared[2]);
  }
  if (site.hasWest())
  {
    const CentreTerms& t = terms[p - 1]; // p is its east end
    sum.force += t.weftHinge[1] + t.quadrant[0][0] + t.quadrant[3][1];
    sum.add(t.weftOmegaSquared + t.quadrantOmegaSquared[0] + t.quadrantOmegaSquared[3]);
  }
  if (site.hasNorth())
  {
    const CentreTerms& t = terms[p + c.row]; // p is its south end
    sum.force += t.warpHinge[0] + t.quadrant[2][1] + t.quadrant[3][0];
    sum.add(t.warpOmegaSquared + t.quadrantOmegaSquared[2] + t.quadrantOmegaSquared[3]);
  }
  if (site.hasSouth())
  {
    const CentreTerms& t = terms[p - c.row]; // p is its north end
    sum.force += t.warpHinge[1] + t.quadrant[0][1] + t.quadrant[1][0];
    sum.add(t.warpOmegaSquared + t.quadrantOmegaSquared[0] + t.quadrantOmegaSquared[1]);
  }
  // The twist cells p is the east, north or north-east corner of (zero where
  // a cell does not exist).
  if (c.twist > 0.0)
  {
    const bool west = site.j > 0, south = site.i > 0;
    const CentreTerms* cells[3] = { west ? &terms[p - 1] : nullptr, south ? &terms[p - c.row] : nullptr,
      west && south ? &terms[p - c.row - 1] : nullptr };
    for (int k = 0; k < 3; ++k)
    {
      if (cells[k])
      {
        sum.force += cells[k]->twist[k];
        sum.add(cells[k]->twistOmegaSquared);
      }
    }
  }
}

/// Air resistance (eq. 21) on the particle moving at vel with mass mp.
void gatherAir(const Assembly& c, const Site& site, const Vec3& vel, double mp, Gathered& sum, RowAccumulator& acc)
{
  const Vec3 normal = surfaceNormal(site.hasEast() ? &site.east.unit : nullptr,
    site.hasWest() ? &site.west.unit : nullptr, site.hasNorth() ? &site.north.unit : nullptr,
    site.hasSouth() ? &site.south.unit : nullptr);
  const Vec3 relativeWind = c.wind - vel;
  sum.force += airForce(c.c3, mp * c.inverseDensity, normal, relativeWind);
  if (!c.pinned[site.p])
  {
    acc.airSpeedMax = std::max(acc.airSpeedMax, norm(relativeWind));
  }
}

/// Pass 2 at particle (i, j): gravity, viscous damping, its four segments,
/// the hinges and quadrants acting on it and air, into its force; and its
/// share of the row's sums.
void gatherParticle(const Assembly& c, int i, int j, RowAccumulator& acc)
{
  const Site site = siteAt(c, i, j);
  const std::size_t p = site.p;
  const Vec3 pos{ c.px[p], c.py[p], c.pz[p] };
  const Vec3 vel{ c.vx[p], c.vy[p], c.vz[p] };
  const double mp = c.m[p];
  Gathered sum{ mp * c.gravity - (mp * c.model.viscousDamping) * vel };
  gatherSegments(c, site, sum);
  if (c.terms)
  {
    gatherCentreTerms(c, site, sum);
  }
  if (c.c3 > 0.0)
  {
    gatherAir(c, site, vel, mp, sum, acc);
  }

  const Vec3& force = sum.force;
  c.fx[p] = force.x;
  c.fy[p] = force.y;
  c.fz[p] = force.z;
  c.strainOut[p] = sum.strain;
  acc.strainMax = std::max(acc.strainMax, sum.strain);
  acc.gravityEnergy -= mp * dot(c.gravity, pos);
  acc.finite = acc.finite && isFinite(force) && isFinite(pos) && isFinite(vel);
  if (!c.pinned[p])
  {
    const double speedSquared = dot(vel, vel);
    acc.kineticEnergy += 0.5 * mp * speedSquared;
    acc.speedMax = std::max(acc.speedMax, std::sqrt(speedSquared));
    acc.accelerationMax = std::max(acc.accelerationMax, norm(force) / mp);
    acc.omegaSquaredMax = std::max(acc.omegaSquaredMax, sum.omegaSquared);
    acc.termOmegaSquaredMax = std::max(acc.termOmegaSquaredMax, sum.dampedOmegaSquared);
  }
}

// ---- The summary -----------------------------------------------------------

/// The owned rows' partial sums (every row but in a distributed run, whose
/// halo rows miss neighbours: ClothState::ownedRowFirst), added in row order.
ForceSummary sumRows(const Assembly& c, const std::vector<RowAccumulator>& rows)
{
  ForceSummary summary;
  summary.strainMax = -1.0;
  for (int i = c.s.firstOwnedRow(); i < c.s.endOwnedRow(); ++i)
  {
    const RowAccumulator& r = rows[static_cast<std::size_t>(i)];
    summary.omegaSquaredMax = std::max(summary.omegaSquaredMax, r.omegaSquaredMax);
    summary.speedMax = std::max(summary.speedMax, r.speedMax);
    summary.accelerationMax = std::max(summary.accelerationMax, r.accelerationMax);
    // |d(|n.U| U)/dU| <= 2 |U| and area / mass = 1 / w for every particle;
    // beta K / m <= beta omega^2 for the damped terms (MaterialDamping.h).
    summary.dampingRateMax = std::max(summary.dampingRateMax,
      2.0 * c.c3 * r.airSpeedMax * c.inverseDensity + c.model.viscousDamping +
        c.stiffnessDamping * r.termOmegaSquaredMax);
    summary.strainMax = std::max(summary.strainMax, r.strainMax);
    summary.stretchEnergy += r.stretchEnergy;
    summary.bendingEnergy += r.bendingEnergy;
    summary.shearEnergy += r.shearEnergy;
    summary.gravityEnergy += r.gravityEnergy;
    summary.kineticEnergy += r.kineticEnergy;
    summary.finite = summary.finite && r.finite;
  }
  return summary;
}

/// Self-collision repulsion, added to the forces when the model has it.
void selfCollision(const Assembly& c, ForceField& out, ForceSummary& summary)
{
  if (c.model.contact.selfCollision)
  {
    const SelfRepulsion repulsion =
      addSelfRepulsion(c.s, c.model, c.predictionStep, summary.speedMax, out.self, out.fx, out.fy, out.fz);
    summary.repulsionEnergy = repulsion.energy;
    summary.omegaSquaredMax = std::max(summary.omegaSquaredMax, repulsion.omegaSquaredMax);
  }
  else
  {
    out.self.pairs = 0;
    out.self.touching.clear();
    out.self.count.clear();
    out.self.stiffness.clear();
  }
}

ForceSummary assemble(const ClothState& s, const ModelParameters& model, double predictionStep,
  ForceField& out, const HysteresisAccess& hysteresis)
{
  if (out.fx.size() != s.size() || out.segments.size() != s.size() || out.sheetNormal.size() != s.size())
  {
    out.resize(s.size());
  }
  Assembly c(s, model, predictionStep, out, hysteresis);
  const int nx = c.nx;
  const int ny = c.ny;

  // Per-row partial sums, added in row order afterwards: the energies come out
  // bit-identical whatever the number of threads.
  std::vector<RowAccumulator> rows(static_cast<std::size_t>(ny));

  // Pass 0: the east and north segment of every particle.
  parallelFor(0, ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    stretchSegmentsRow(c, i, rows[static_cast<std::size_t>(i)]);
  });

  // Pass 1: bending hinges, shear quadrants and twist cells, each evaluated at
  // its centre (a cell at its south-west corner).
  const bool structural = c.bendWeft > 0.0 || c.bendWarp > 0.0 || c.twist > 0.0 || c.shear > 0.0 ||
    c.weftHysteresis || c.warpHysteresis || c.shearHysteresis;
  c.terms = structural ? out.centreTerms.data() : nullptr;
  if (structural)
  {
    parallelFor(0, ny, [&](long long rowIndex) {
      const int i = static_cast<int>(rowIndex);
      RowAccumulator& acc = rows[static_cast<std::size_t>(i)];
      for (int j = 0; j < nx; ++j)
      {
        centreTermsAt(c, i, j, acc);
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
      gatherParticle(c, i, j, acc);
    }
    rows[static_cast<std::size_t>(i)] = acc;
  });

  ForceSummary summary = sumRows(c, rows);
  selfCollision(c, out, summary);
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
