// Assembly of dF/dx and dF/dv into the fixed 13-point block pattern. Each term
// (segment, hinge, quadrant, particle) is evaluated at its centre particle, as in
// ForceAssembly.cxx, and adds its blocks to the rows of its particles; the rows
// are processed in three colours (row index mod 3) so that the terms being
// added at the same time never share a matrix row: a term centred on row i
// touches rows i - 1 .. i + 1 only. The result does not depend on the thread
// count.
#include "ForceJacobian.h"

#include "AirResistance.h"
#include "ArmHessians.h"
#include "ArmPair.h"
#include "HingeShare.h"
#include "Parallel.h"
#include "ShearForce.h"
#include "StretchDamping.h"
#include "StretchForce.h"
#include "TermConstants.h"
#include "TwistForce.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace cloth
{

namespace
{

using Mat3 = Eigen::Matrix3d;
using Eigen::Vector3d;

/// Writes 3 x 3 blocks into the rows of one matrix.
struct BlockWriter
{
  const ForceJacobian& jacobian;
  double* values;

  /// Adds `block` to (particle p, its stencil neighbour at (di, dj)).
  void add(std::size_t p, int di, int dj, const Mat3& block) const
  {
    const int k = ForceJacobian::stencilIndex(di, dj);
    for (int a = 0; a < 3; ++a)
    {
      double* row = values + jacobian.entry(p, k, a, 0);
      row[0] += block(a, 0);
      row[1] += block(a, 1);
      row[2] += block(a, 2);
    }
  }
};

/// A particle of a term: its index and grid offset from the term's centre.
struct Member
{
  std::size_t index;
  int di, dj;
};

/// Adds a two-arm term's blocks on its ends a, b and centre o: with the forces
/// on o minus those on a and b, each block involving o follows from the end
/// blocks (dF/do = -(dF/da + dF/db)).
void addArmTerm(const BlockWriter& w, const Member& a, const Member& o, const Member& b, const ArmEndBlocks& j)
{
  const Mat3 ao = -(j.aa + j.ab), bo = -(j.ba + j.bb);
  const Mat3 oa = -(j.aa + j.ba), ob = -(j.ab + j.bb), oo = j.aa + j.ab + j.ba + j.bb;
  w.add(a.index, 0, 0, j.aa);
  w.add(a.index, b.di - a.di, b.dj - a.dj, j.ab);
  w.add(a.index, o.di - a.di, o.dj - a.dj, ao);
  w.add(b.index, a.di - b.di, a.dj - b.dj, j.ba);
  w.add(b.index, 0, 0, j.bb);
  w.add(b.index, o.di - b.di, o.dj - b.dj, bo);
  w.add(o.index, a.di, a.dj, oa);
  w.add(o.index, b.di, b.dj, ob);
  w.add(o.index, 0, 0, oo);
}

/// Adds a pair term whose block dF_p/d(x or v)_q is `c` (force on p +c, on q -c
/// along their relative coordinate): +-c in the four blocks.
void addPairTerm(const BlockWriter& w, std::size_t p, std::size_t q, int di, int dj, const Mat3& c)
{
  w.add(p, 0, 0, -c);
  w.add(p, di, dj, c);
  w.add(q, -di, -dj, c);
  w.add(q, 0, 0, -c);
}

/// Sign of the rate of a deformation with gradient (g1, g2) on the arm ends at
/// the velocities of a, centre o and b.
double rateSign(const Vector3d& g1, const Vector3d& g2, const Vector3d& va, const Vector3d& vo, const Vector3d& vb)
{
  const double rate = g1.dot(va - vo) + g2.dot(vb - vo);
  return rate > 0.0 ? 1.0 : (rate < 0.0 ? -1.0 : 0.0);
}

/// The branch rule's tangent ds/dx (1/unit of xt) on branch s moving in
/// direction d (HysteresisBranch.h): (d - s)/xt, and the steeper side for d = 0.
double branchTangent(double s, double direction, double transition)
{
  const double toward = direction != 0.0 ? 1.0 - s * direction : 1.0 + std::abs(s);
  return toward / transition;
}

} // namespace

void prepareJacobianPattern(const ClothGrid& grid, ForceJacobian& out)
{
  if (out.grid.nx == grid.nx && out.grid.ny == grid.ny && out.stiffness.rows() == 3 * static_cast<int>(grid.size()))
  {
    out.grid = grid;
    return;
  }
  out.grid = grid;
  const std::size_t n = grid.size();
  out.slot.assign(StencilSize * n, -1);
  std::vector<Eigen::Triplet<double>> pattern;
  pattern.reserve(9 * StencilSize * n);
  for (int i = 0; i < grid.ny; ++i)
  {
    for (int j = 0; j < grid.nx; ++j)
    {
      const std::size_t p = grid.index(i, j);
      // The existing neighbours in column order, which is the order of their
      // entries in a compressed row.
      std::vector<std::pair<std::size_t, int>> columns;
      for (int k = 0; k < StencilSize; ++k)
      {
        const int qi = i + StencilOffsets[k][0], qj = j + StencilOffsets[k][1];
        if (qi >= 0 && qi < grid.ny && qj >= 0 && qj < grid.nx)
        {
          columns.emplace_back(grid.index(qi, qj), k);
        }
      }
      std::sort(columns.begin(), columns.end());
      for (std::size_t c = 0; c < columns.size(); ++c)
      {
        out.slot[StencilSize * p + static_cast<std::size_t>(columns[c].second)] = static_cast<int>(c);
        for (int a = 0; a < 3; ++a)
        {
          for (int b = 0; b < 3; ++b)
          {
            pattern.emplace_back(static_cast<int>(3 * p) + a, static_cast<int>(3 * columns[c].first) + b, 0.0);
          }
        }
      }
    }
  }
  const int size = static_cast<int>(3 * n);
  out.stiffness.resize(size, size);
  out.stiffness.setFromTriplets(pattern.begin(), pattern.end());
  out.stiffness.makeCompressed();
  out.damping = out.stiffness;
}

ArmEndBlocks bendingHysteresisJacobian(
  const Vec3& e1, double inverseL1, const Vec3& e2, double inverseL2, const Vec3& normal, double mh, double sigma)
{
  // Force -sigma mh d(n.e1 + n.e2)/dx on the ends: its derivative is -sigma mh
  // times the Hessians of n.e1 (in a) and n.e2 (in b); n.e1 does not depend on b.
  const Vector3d n = toEigen(normal);
  ArmEndBlocks b;
  b.aa = (-sigma * mh) * unitDotHessian(toEigen(e1), inverseL1, n);
  b.bb = (-sigma * mh) * unitDotHessian(toEigen(e2), inverseL2, n);
  return b;
}

namespace
{

/// What the terms read and where they write, fetched once per assembly.
struct JacobianAssembly : TermConstants
{
  const ForceField& forces;
  const BlockWriter stiffness;
  const BlockWriter damping;
  const bool exact;
  const SegmentTerms* segments;

  JacobianAssembly(const ClothState& state, const ModelParameters& parameters, const ForceField& forceField,
    JacobianForm form, ForceJacobian& out)
    : TermConstants(state, parameters)
    , forces(forceField)
    , stiffness{ out, out.stiffness.valuePtr() }
    , damping{ out, out.damping.valuePtr() }
    , exact(form == JacobianForm::Exact)
    , segments(forces.segments.data())
  {
  }

  Vector3d velocity(std::size_t p) const { return Vector3d(s.vx[p], s.vy[p], s.vz[p]); }
};

/// An arm of the centre (as in the force assembly): unit vector and inverse
/// length, 0 where there is none.
struct ArmData
{
  Vec3 unit;
  double inverseLength = 0.0;
};

/// The particle the terms are centred on: its neighbours as term members and
/// its four arms.
struct Centre
{
  int i, j;
  std::size_t p;
  Member centre, east, west, north, south;
  ArmData eastArm, westArm, northArm, southArm;
};

Centre centreAt(const JacobianAssembly& c, int i, int j)
{
  const std::size_t p = c.g.index(i, j);
  const std::size_t row = c.row;
  const SegmentTerms* segments = c.segments;
  const SegmentTerms& own = segments[p];
  Centre o{ i, j, p, { p, 0, 0 }, { p + 1, 0, 1 }, { p - 1, 0, -1 }, { p + row, 1, 0 }, { p - row, -1, 0 }, {}, {},
    {}, {} };
  if (j + 1 < c.nx)
  {
    o.eastArm = { own.unit[0], own.inverseLength[0] };
  }
  if (j > 0)
  {
    o.westArm = { -1.0 * segments[p - 1].unit[0], segments[p - 1].inverseLength[0] };
  }
  if (i + 1 < c.ny)
  {
    o.northArm = { own.unit[1], own.inverseLength[1] };
  }
  if (i > 0)
  {
    o.southArm = { -1.0 * segments[p - row].unit[1], segments[p - row].inverseLength[1] };
  }
  return o;
}

/// Stretch segments east (k = 0) and north (k = 1) of p, with their damping.
void stretchSegments(const JacobianAssembly& c, std::size_t p)
{
  const SegmentTerms& own = c.segments[p];
  const bool exact = c.exact;
  for (int k = 0; k < 2; ++k)
  {
    const bool present = own.inverseLength[k] > 0.0; // absent at the edges and outside a cut specimen
    if (!present)
    {
      continue;
    }
    const std::size_t q = k == 0 ? p + 1 : p + c.row;
    const Vector3d u = toEigen(own.unit[k]);
    const double inverseLength = own.inverseLength[k];
    const SegmentResponse elastic = stretchResponse(1.0 / inverseLength, c.sigma, c.model.c0);
    const double dampingCoefficient = stretchDampingForce(c.model.stretchDamping, c.s.mass[p], c.s.mass[q], 1.0);
    const Mat3 axial = u * u.transpose();
    const Mat3 transverse = inverseLength * across(u);
    const double tension = own.tension[k]; // elastic + damping
    Mat3 m = elastic.stiffness * axial + (exact ? tension : std::max(tension, 0.0)) * transverse;
    if (exact)
    {
      // The damping tension's change with the direction of the segment.
      m += dampingCoefficient * u * (transverse * (c.velocity(q) - c.velocity(p))).transpose();
    }
    addPairTerm(c.stiffness, p, q, k == 0 ? 0 : 1, k == 0 ? 1 : 0, m);
    addPairTerm(c.damping, p, q, k == 0 ? 0 : 1, k == 0 ? 1 : 0, dampingCoefficient * axial);
  }
}

/// One family of bending hinges (weft or warp).
struct HingeFamily
{
  double rigidity;                      // elastic bending rigidity (model.bendingRigidity*)
  bool loop;                            // with hysteresis
  double width;                         // the loop's width 2HB (model.bendingHysteresis*)
  const std::vector<double>& branches; // its hysteresis branches (ClothState)
};

/// One bending hinge a-centre-b on the arms first (to a) and second (to b).
void bendingHinge(const JacobianAssembly& c, const Centre& o, const ArmData& first, const Member& a,
  const ArmData& second, const Member& b, const HingeShare& share, const HingeFamily& family)
{
  const std::size_t p = o.p;
  const bool exact = c.exact;
  const Arms arms(first.unit, first.inverseLength, second.unit, second.inverseLength);
  ArmEndBlocks j;
  const double bend = share.elastic * family.rigidity;
  if (bend > 0.0)
  {
    addScaled(j, -bend, exact ? cosineHessian(arms) : bendVectorGaussNewton(arms));
    if (c.model.stiffnessDamping > 0.0)
    {
      // MaterialDamping.h: -beta B J^T J v, in both forms (its change with
      // the positions is left out, as the stretch damping's in Definite).
      ArmEndBlocks damping;
      addScaled(damping, -c.model.stiffnessDamping * bend, bendVectorGaussNewton(arms));
      addArmTerm(c.damping, a, o.centre, b, damping);
    }
  }
  if (family.loop)
  {
    const double half = 0.5 * share.loop * family.width; // 2HB/2 on this hinge's width, N m / m
    const std::vector<double>& branches = family.branches;
    const Vec3& normal = c.forces.sheetNormal[p];
    if (exact)
    {
      const ArmEndBlocks h = bendingHysteresisJacobian(
        first.unit, first.inverseLength, second.unit, second.inverseLength, normal, half * branches[p], c.sigma);
      addScaled(j, 1.0, h);
    }
    else
    {
      // sigma^2 dM/dK grad K grad K^T with grad K = (P1 n / l1, P2 n / l2) / sigma.
      const Vector3d nv = toEigen(normal);
      const Vector3d k1 = first.inverseLength * (arms.across1 * nv);
      const Vector3d k2 = second.inverseLength * (arms.across2 * nv);
      const double d = rateSign(k1, k2, c.velocity(a.index), c.velocity(p), c.velocity(b.index));
      addScaled(j, -half * branchTangent(branches[p], d, c.kt), outer(k1, k2));
    }
  }
  addArmTerm(c.stiffness, a, o.centre, b, j);
}

/// Bending hinges: west-centre-east (weft) and south-centre-north (warp).
void bendingHinges(const JacobianAssembly& c, const Centre& o)
{
  const ModelParameters& model = c.model;
  if ((c.bendWeft > 0.0 || c.weftHysteresis) && o.westArm.inverseLength > 0.0 && o.eastArm.inverseLength > 0.0)
  {
    const HingeFamily weft{ c.bendWeft, c.weftHysteresis, model.bendingHysteresisWeft, c.s.weftBranch };
    bendingHinge(c, o, o.westArm, o.west, o.eastArm, o.east, weftHingeShare(c.s, o.i, o.j), weft);
  }
  if ((c.bendWarp > 0.0 || c.warpHysteresis) && o.southArm.inverseLength > 0.0 && o.northArm.inverseLength > 0.0)
  {
    const HingeFamily warp{ c.bendWarp, c.warpHysteresis, model.bendingHysteresisWarp, c.s.warpBranch };
    bendingHinge(c, o, o.southArm, o.south, o.northArm, o.north, warpHingeShare(c.s, o.i, o.j), warp);
  }
}

/// Shear quadrant k of the centre (ends a, b on the arms first, second), whose
/// elastic energy is U = scale phi^2 / 2.
void shearQuadrant(const JacobianAssembly& c, const Centre& o, int k, const ArmData& first, const Member& a,
  const ArmData& second, const Member& b, double scale)
{
  const std::size_t p = o.p;
  const bool exact = c.exact;
  const double sigma = c.sigma;
  const Arms arms(first.unit, first.inverseLength, second.unit, second.inverseLength);
  const ShearAngle angle = shearAngle(armPair(first.unit, first.inverseLength, second.unit, second.inverseLength));
  // phi = asin(c): phi' = 1 / cos(phi), phi'' = c / cos(phi)^3.
  const double dPhi = angle.inverseSine;
  const double d2Phi = angle.cosine * dPhi * dPhi * dPhi;
  // Generalized force on phi (N m): the elastic scale phi, plus the
  // hysteretic (sigma^2 / 4) tauh; and its stiffness in phi (N m / rad).
  double generalized = scale * angle.phi;
  double stiffnessInPhi = scale;
  if (c.shearHysteresis)
  {
    const double branch = c.s.quadrantBranch[4 * p + static_cast<std::size_t>(k)];
    const double quarterCell = 0.25 * sigma * sigma;
    generalized += quarterCell * c.halfShearWidth * branch;
    if (!exact)
    {
      const double d = rateSign(arms.g1, arms.g2, c.velocity(a.index), c.velocity(p), c.velocity(b.index));
      stiffnessInPhi += quarterCell * c.halfShearWidth * branchTangent(branch, d, c.phit);
    }
  }
  ArmEndBlocks j;
  if (exact)
  {
    // F = -Q dphi/dx: dF/dx = -(dQ/dphi phi'^2 + Q phi'') grad c grad c^T - Q phi' Hess c,
    // where only the elastic part of Q changes with phi (the branch is held).
    addScaled(j, -(scale * dPhi * dPhi + generalized * d2Phi), outer(arms.g1, arms.g2));
    addScaled(j, -generalized * dPhi, cosineHessian(arms));
  }
  else
  {
    addScaled(j, -stiffnessInPhi * dPhi * dPhi, outer(arms.g1, arms.g2));
  }
  addArmTerm(c.stiffness, a, o.centre, b, j);
  if (c.model.stiffnessDamping > 0.0)
  {
    // MaterialDamping.h: -beta G' grad phi grad phi^T v.
    ArmEndBlocks damping;
    addScaled(damping, -c.model.stiffnessDamping * scale * dPhi * dPhi, outer(arms.g1, arms.g2));
    addArmTerm(c.damping, a, o.centre, b, damping);
  }
}

/// Shear quadrants, in the CentreTerms order.
void shearQuadrants(const JacobianAssembly& c, const Centre& o)
{
  const ArmData* quadrantArms[4][2] = { { &o.eastArm, &o.northArm }, { &o.northArm, &o.westArm },
    { &o.westArm, &o.southArm }, { &o.southArm, &o.eastArm } };
  const Member* quadrantEnds[4][2] = { { &o.east, &o.north }, { &o.north, &o.west }, { &o.west, &o.south },
    { &o.south, &o.east } };
  const double scale = 0.25 * c.shear * c.sigma * c.sigma; // U = scale phi^2 / 2
  for (int k = 0; k < 4; ++k)
  {
    const ArmData& first = *quadrantArms[k][0];
    const ArmData& second = *quadrantArms[k][1];
    if (!(first.inverseLength > 0.0 && second.inverseLength > 0.0))
    {
      continue;
    }
    shearQuadrant(c, o, k, first, *quadrantEnds[k][0], second, *quadrantEnds[k][1], scale);
  }
}

/// The twist of the cell north-east of the centre (TwistForce.h), U = k V^2 / 2:
/// dF/dx = -k (grad V grad V^T + V Hess V); Definite keeps the first.
void twistCell(const JacobianAssembly& c, const Centre& o)
{
  std::size_t corner[4];
  if (!cellCorners(c.s, o.i, o.j, corner))
  {
    return;
  }
  static constexpr int Offset[4][2] = { { 0, 0 }, { 0, 1 }, { 1, 0 }, { 1, 1 } };
  const CellTwist cell = cellTwist(c.s, corner);
  for (int q = 0; q < 4; ++q)
  {
    const Vector3d scaled = -c.twist * toEigen(cell.gradient[q]);
    for (int r = 0; r < 4; ++r)
    {
      const Mat3 outerBlock = scaled * toEigen(cell.gradient[r]).transpose();
      Mat3 block = outerBlock;
      if (c.exact)
      {
        block -= (c.twist * cell.volume) * twistVolumeHessian(cell, q, r);
      }
      c.stiffness.add(corner[q], Offset[r][0] - Offset[q][0], Offset[r][1] - Offset[q][1], block);
      if (c.model.stiffnessDamping > 0.0)
      {
        // MaterialDamping.h: -beta k grad V grad V^T v.
        c.damping.add(corner[q], Offset[r][0] - Offset[q][0], Offset[r][1] - Offset[q][1],
          c.model.stiffnessDamping * outerBlock);
      }
    }
  }
}

/// Velocity-proportional forces on p alone: viscous damping and air drag.
void viscousAndAirDrag(const JacobianAssembly& c, const Centre& o)
{
  const ModelParameters& model = c.model;
  const std::size_t p = o.p;
  const double mp = c.s.mass[p];
  Mat3 drag = (-model.viscousDamping * mp) * Mat3::Identity();
  if (model.c3 > 0.0)
  {
    const Vec3 normal = surfaceNormal(o.eastArm.inverseLength > 0.0 ? &o.eastArm.unit : nullptr,
      o.westArm.inverseLength > 0.0 ? &o.westArm.unit : nullptr,
      o.northArm.inverseLength > 0.0 ? &o.northArm.unit : nullptr,
      o.southArm.inverseLength > 0.0 ? &o.southArm.unit : nullptr);
    const Vector3d n = toEigen(normal);
    const Vector3d relativeWind = toEigen(model.wind) - c.velocity(p);
    const double area = mp * c.inverseDensity;
    const double normalWind = n.dot(relativeWind);
    // F = C3 a |n.U| U, U = wind - v: dF/dv = -C3 a (|n.U| I + sign(n.U) U n^T).
    drag -= (model.c3 * area * std::abs(normalWind)) * Mat3::Identity();
    if (c.exact && normalWind != 0.0)
    {
      drag -= (model.c3 * area * (normalWind > 0.0 ? 1.0 : -1.0)) * relativeWind * n.transpose();
    }
  }
  c.damping.add(p, 0, 0, drag);
}

/// Self-collision (Definite only): R'' n n^T of each touching pair on p's
/// own block, the partner held. The pairs are outside the stencil; holding
/// the partner keeps the matrix definite and the repulsion implicit.
void selfRepulsionBlock(const JacobianAssembly& c, std::size_t p)
{
  if (!c.exact && c.forces.self.stiffness.size() == c.s.size())
  {
    const auto& k = c.forces.self.stiffness[p];
    Mat3 repulsion;
    repulsion << k[0], k[3], k[4], k[3], k[1], k[5], k[4], k[5], k[2];
    c.stiffness.add(p, 0, 0, -repulsion);
  }
}

/// Every term centred on particle (i, j), added to the rows of its particles.
void termsCentredOn(const JacobianAssembly& c, int i, int j)
{
  const Centre o = centreAt(c, i, j);
  stretchSegments(c, o.p);
  bendingHinges(c, o);
  if (c.shear > 0.0 || c.shearHysteresis)
  {
    shearQuadrants(c, o);
  }
  if (c.twist > 0.0)
  {
    twistCell(c, o);
  }
  viscousAndAirDrag(c, o);
  selfRepulsionBlock(c, o.p);
}

} // namespace

void assembleForceJacobian(const ClothState& s, const ModelParameters& model, const ForceField& forces,
  JacobianForm form, ForceJacobian& out)
{
  prepareJacobianPattern(s.grid, out);
  std::fill(out.stiffness.valuePtr(), out.stiffness.valuePtr() + out.stiffness.nonZeros(), 0.0);
  std::fill(out.damping.valuePtr(), out.damping.valuePtr() + out.damping.nonZeros(), 0.0);
  const JacobianAssembly c(s, model, forces, form, out);
  const int nx = c.nx, ny = c.ny;

  for (int colour = 0; colour < 3; ++colour)
  {
    const long long rows = (ny - colour + 2) / 3; // rows colour, colour + 3, ...
    parallelFor(0, rows, [&](long long k) {
      const int i = colour + 3 * static_cast<int>(k);
      for (int j = 0; j < nx; ++j)
      {
        termsCentredOn(c, i, j);
      }
    });
  }
}

} // namespace cloth
