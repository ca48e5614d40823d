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
#include "Parallel.h"
#include "ShearForce.h"
#include "StretchDamping.h"
#include "StretchForce.h"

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

void assembleForceJacobian(const ClothState& s, const ModelParameters& model, const ForceField& forces,
  JacobianForm form, ForceJacobian& out)
{
  prepareJacobianPattern(s.grid, out);
  std::fill(out.stiffness.valuePtr(), out.stiffness.valuePtr() + out.stiffness.nonZeros(), 0.0);
  std::fill(out.damping.valuePtr(), out.damping.valuePtr() + out.damping.nonZeros(), 0.0);
  const BlockWriter stiffness{ out, out.stiffness.valuePtr() };
  const BlockWriter damping{ out, out.damping.valuePtr() };
  const bool exact = form == JacobianForm::Exact;

  const ClothGrid& g = s.grid;
  const int nx = g.nx, ny = g.ny;
  const double sigma = g.spacing;
  const std::size_t row = static_cast<std::size_t>(nx);
  const SegmentTerms* segments = forces.segments.data();
  auto velocity = [&](std::size_t p) { return Vector3d(s.vx[p], s.vy[p], s.vz[p]); };

  const double bendWeft = model.bendingRigidityWeft;
  const double bendWarp = model.bendingRigidityWarp;
  const bool weftHysteresis = model.bendingHysteresisWeft > 0.0 && s.weftBranch.size() == s.size();
  const bool warpHysteresis = model.bendingHysteresisWarp > 0.0 && s.warpBranch.size() == s.size();
  const double kt = model.bendingHysteresisTransition;
  const double shear = model.shearRigidity;
  const bool shearHysteresis = model.shearHysteresis > 0.0 && s.quadrantBranch.size() == 4 * s.size();
  const double halfShearWidth = 0.5 * model.shearHysteresis;
  const double phit = model.shearHysteresisTransition;
  const double inverseDensity = 1.0 / model.arealDensity;

  auto centredOn = [&](int i, int j) {
    const std::size_t p = g.index(i, j);
    const Member centre{ p, 0, 0 };
    const Member east{ p + 1, 0, 1 }, west{ p - 1, 0, -1 }, north{ p + row, 1, 0 }, south{ p - row, -1, 0 };
    const SegmentTerms& own = segments[p];

    // Stretch segments east (k = 0) and north (k = 1) of p, with their damping.
    for (int k = 0; k < 2; ++k)
    {
      const bool present = own.inverseLength[k] > 0.0; // absent at the edges and outside a cut specimen
      if (!present)
      {
        continue;
      }
      const std::size_t q = k == 0 ? p + 1 : p + row;
      const Vector3d u = toEigen(own.unit[k]);
      const double inverseLength = own.inverseLength[k];
      const SegmentResponse elastic = stretchResponse(1.0 / inverseLength, sigma, model.c0);
      const double dampingCoefficient = stretchDampingForce(model.stretchDamping, s.mass[p], s.mass[q], 1.0);
      const Mat3 axial = u * u.transpose();
      const Mat3 transverse = inverseLength * across(u);
      const double tension = own.tension[k]; // elastic + damping
      Mat3 c = elastic.stiffness * axial + (exact ? tension : std::max(tension, 0.0)) * transverse;
      if (exact)
      {
        // The damping tension's change with the direction of the segment.
        c += dampingCoefficient * u * (transverse * (velocity(q) - velocity(p))).transpose();
      }
      addPairTerm(stiffness, p, q, k == 0 ? 0 : 1, k == 0 ? 1 : 0, c);
      addPairTerm(damping, p, q, k == 0 ? 0 : 1, k == 0 ? 1 : 0, dampingCoefficient * axial);
    }

    // Arms of p (as in the force assembly): unit vectors and inverse lengths.
    struct ArmData
    {
      Vec3 unit;
      double inverseLength = 0.0;
    } e, w, nn, so;
    if (j + 1 < nx)
    {
      e = { own.unit[0], own.inverseLength[0] };
    }
    if (j > 0)
    {
      w = { -1.0 * segments[p - 1].unit[0], segments[p - 1].inverseLength[0] };
    }
    if (i + 1 < ny)
    {
      nn = { own.unit[1], own.inverseLength[1] };
    }
    if (i > 0)
    {
      so = { -1.0 * segments[p - row].unit[1], segments[p - row].inverseLength[1] };
    }

    // Bending hinges: west-centre-east (weft) and south-centre-north (warp).
    auto hinge = [&](const ArmData& first, const Member& a, const ArmData& second, const Member& b,
                   double widthShare, double rigidity, bool loop, double width, const std::vector<double>& branches) {
      const Arms arms(first.unit, first.inverseLength, second.unit, second.inverseLength);
      ArmEndBlocks j;
      const double bend = widthShare * rigidity;
      if (bend > 0.0)
      {
        addScaled(j, -bend, exact ? cosineHessian(arms) : bendVectorGaussNewton(arms));
      }
      if (loop)
      {
        const double half = 0.5 * widthShare * width; // 2HB/2 on this hinge's width, N m / m
        const Vec3& normal = forces.sheetNormal[p];
        if (exact)
        {
          const ArmEndBlocks h = bendingHysteresisJacobian(
            first.unit, first.inverseLength, second.unit, second.inverseLength, normal, half * branches[p], sigma);
          addScaled(j, 1.0, h);
        }
        else
        {
          // sigma^2 dM/dK grad K grad K^T with grad K = (P1 n / l1, P2 n / l2) / sigma.
          const Vector3d nv = toEigen(normal);
          const Vector3d k1 = first.inverseLength * (arms.across1 * nv);
          const Vector3d k2 = second.inverseLength * (arms.across2 * nv);
          const double d = rateSign(k1, k2, velocity(a.index), velocity(p), velocity(b.index));
          addScaled(j, -half * branchTangent(branches[p], d, kt), outer(k1, k2));
        }
      }
      addArmTerm(stiffness, a, centre, b, j);
    };
    if ((bendWeft > 0.0 || weftHysteresis) && w.inverseLength > 0.0 && e.inverseLength > 0.0)
    {
      hinge(w, west, e, east, (i == 0 || i == ny - 1) ? 0.5 : 1.0, bendWeft, weftHysteresis,
        model.bendingHysteresisWeft, s.weftBranch);
    }
    if ((bendWarp > 0.0 || warpHysteresis) && so.inverseLength > 0.0 && nn.inverseLength > 0.0)
    {
      hinge(so, south, nn, north, (j == 0 || j == nx - 1) ? 0.5 : 1.0, bendWarp, warpHysteresis,
        model.bendingHysteresisWarp, s.warpBranch);
    }

    // Shear quadrants, in the CentreTerms order.
    if (shear > 0.0 || shearHysteresis)
    {
      const ArmData* quadrantArms[4][2] = { { &e, &nn }, { &nn, &w }, { &w, &so }, { &so, &e } };
      const Member* quadrantEnds[4][2] = { { &east, &north }, { &north, &west }, { &west, &south },
        { &south, &east } };
      const double scale = 0.25 * shear * sigma * sigma; // U = scale phi^2 / 2
      for (int k = 0; k < 4; ++k)
      {
        const ArmData& first = *quadrantArms[k][0];
        const ArmData& second = *quadrantArms[k][1];
        if (!(first.inverseLength > 0.0 && second.inverseLength > 0.0))
        {
          continue;
        }
        const Arms arms(first.unit, first.inverseLength, second.unit, second.inverseLength);
        const ShearAngle angle =
          shearAngle(armPair(first.unit, first.inverseLength, second.unit, second.inverseLength));
        // phi = asin(c): phi' = 1 / cos(phi), phi'' = c / cos(phi)^3.
        const double dPhi = angle.inverseSine;
        const double d2Phi = angle.cosine * dPhi * dPhi * dPhi;
        // Generalized force on phi (N m): the elastic scale phi, plus the
        // hysteretic (sigma^2 / 4) tauh; and its stiffness in phi (N m / rad).
        double generalized = scale * angle.phi;
        double stiffnessInPhi = scale;
        if (shearHysteresis)
        {
          const double branch = s.quadrantBranch[4 * p + static_cast<std::size_t>(k)];
          const double quarterCell = 0.25 * sigma * sigma;
          generalized += quarterCell * halfShearWidth * branch;
          if (!exact)
          {
            const double d = rateSign(
              arms.g1, arms.g2, velocity(quadrantEnds[k][0]->index), velocity(p), velocity(quadrantEnds[k][1]->index));
            stiffnessInPhi += quarterCell * halfShearWidth * branchTangent(branch, d, phit);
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
        addArmTerm(stiffness, *quadrantEnds[k][0], centre, *quadrantEnds[k][1], j);
      }
    }

    // Velocity-proportional forces on p alone: viscous damping and air drag.
    const double mp = s.mass[p];
    Mat3 drag = (-model.viscousDamping * mp) * Mat3::Identity();
    if (model.c3 > 0.0)
    {
      const Vec3 normal = surfaceNormal(e.inverseLength > 0.0 ? &e.unit : nullptr,
        w.inverseLength > 0.0 ? &w.unit : nullptr, nn.inverseLength > 0.0 ? &nn.unit : nullptr,
        so.inverseLength > 0.0 ? &so.unit : nullptr);
      const Vector3d n = toEigen(normal);
      const Vector3d relativeWind = toEigen(model.wind) - velocity(p);
      const double area = mp * inverseDensity;
      const double normalWind = n.dot(relativeWind);
      // F = C3 a |n.U| U, U = wind - v: dF/dv = -C3 a (|n.U| I + sign(n.U) U n^T).
      drag -= (model.c3 * area * std::abs(normalWind)) * Mat3::Identity();
      if (exact && normalWind != 0.0)
      {
        drag -= (model.c3 * area * (normalWind > 0.0 ? 1.0 : -1.0)) * relativeWind * n.transpose();
      }
    }
    damping.add(p, 0, 0, drag);

    // Self-collision (Definite only): R'' n n^T of each touching pair on p's
    // own block, the partner held. The pairs are outside the stencil; holding
    // the partner keeps the matrix definite and the repulsion implicit.
    if (!exact && forces.self.stiffness.size() == s.size())
    {
      const auto& k = forces.self.stiffness[p];
      Mat3 repulsion;
      repulsion << k[0], k[3], k[4], k[3], k[1], k[5], k[4], k[5], k[2];
      stiffness.add(p, 0, 0, -repulsion);
    }
  };

  for (int colour = 0; colour < 3; ++colour)
  {
    const long long rows = (ny - colour + 2) / 3; // rows colour, colour + 3, ...
    parallelFor(0, rows, [&](long long k) {
      const int i = colour + 3 * static_cast<int>(k);
      for (int j = 0; j < nx; ++j)
      {
        centredOn(i, j);
      }
    });
  }
}

} // namespace cloth
