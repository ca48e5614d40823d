// The implicit Euler step's incremental potential: its energy, gradient and
// positive definite Hessian on the fixed block pattern (IncrementalPotential.h).
#include "IncrementalPotential.h"

#include "AirResistance.h"
#include "ArmHessians.h"
#include "ArmPair.h"
#include "GridStencil.h"
#include "HingeShare.h"
#include "HysteresisBranch.h"
#include "ObstacleBarrier.h"
#include "Parallel.h"
#include "SelfCollision.h"
#include "ShearForce.h"
#include "StretchDamping.h"
#include "StretchForce.h"
#include "TwistForce.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cloth
{

namespace
{

/// The three members of each centre term, as (di, dj) from the centre: first
/// end, centre, second end; in the order of the Terms of a centre (the weft and
/// warp hinges, then the quadrants east-north, north-west, west-south and
/// south-east, as ForceAssembly.h's CentreTerms).
constexpr int TermMembers[IncrementalPotential::TermsPerCentre][3][2] = {
  { { 0, -1 }, { 0, 0 }, { 0, 1 } }, // weft hinge: west, centre, east
  { { -1, 0 }, { 0, 0 }, { 1, 0 } }, // warp hinge: south, centre, north
  { { 0, 1 }, { 0, 0 }, { 1, 0 } },  // east-north
  { { 1, 0 }, { 0, 0 }, { 0, -1 } }, // north-west
  { { 0, -1 }, { 0, 0 }, { -1, 0 } }, // west-south
  { { -1, 0 }, { 0, 0 }, { 0, 1 } }, // south-east
};

/// The centres whose terms can involve a particle: itself and its four
/// neighbours, as (di, dj) from it.
constexpr int Centres[5][2] = { { 0, 0 }, { 0, 1 }, { 0, -1 }, { 1, 0 }, { -1, 0 } };

/// Whether a row keeps its block against the particle (di, dj) away: the
/// centre and those after it in row-major order; BlockStencilMatrix.h stores
/// the others as their mirrors' transposes (HessianRow::store).
constexpr bool keptByRow(int di, int dj)
{
  return di > 0 || (di == 0 && dj >= 0);
}

/// The member of term t (at a centre (dci, dcj) from the particle) that the
/// particle is, or -1.
int roleIn(int t, int dci, int dcj)
{
  for (int m = 0; m < 3; ++m)
  {
    if (TermMembers[t][m][0] == -dci && TermMembers[t][m][1] == -dcj)
    {
      return m;
    }
  }
  return -1;
}

/// Which arm-end blocks of a term a row needs: F_aa, F_ab (with F_ba, its
/// transpose), F_bb.
struct NeededBlocks
{
  bool aa = false, ab = false, bb = false;
};

/// A term's second derivatives in its two arm ends, in the Definite or the
/// Exact form (IncrementalPotential.h, Term); of the Definite form only the
/// blocks a row needs.
ArmEndBlocks termBlocks(const IncrementalPotential::Term& t, const Vec3& sheetNormal, bool exact, NeededBlocks need)
{
  ArmEndBlocks blocks;
  if (!exact)
  {
    // s g g^T + B J^T J, J = (P1 / l1, P2 / l2): P1 P1 = P1, and
    // P1 P2 = I - e1 e1^T - e2 e2^T + (e1.e2) e1 e2^T.
    const Eigen::Vector3d g1 = toEigen(t.g1), g2 = toEigen(t.g2);
    const Eigen::Vector3d e1 = toEigen(t.e1), e2 = toEigen(t.e2);
    const double b = t.rigidity;
    if (need.aa)
    {
      blocks.aa = t.outer * (g1 * g1.transpose());
      if (b > 0.0)
      {
        blocks.aa += (b * t.inverseL1 * t.inverseL1) * (Block3::Identity() - e1 * e1.transpose());
      }
    }
    if (need.bb)
    {
      blocks.bb = t.outer * (g2 * g2.transpose());
      if (b > 0.0)
      {
        blocks.bb += (b * t.inverseL2 * t.inverseL2) * (Block3::Identity() - e2 * e2.transpose());
      }
    }
    if (need.ab)
    {
      blocks.ab = t.outer * (g1 * g2.transpose());
      if (b > 0.0)
      {
        blocks.ab += (b * t.inverseL1 * t.inverseL2) * (Block3::Identity() - e1 * e1.transpose() -
                                                         e2 * e2.transpose() + e1.dot(e2) * (e1 * e2.transpose()));
      }
      blocks.ba = blocks.ab.transpose();
    }
    return blocks;
  }
  const Arms arms(t.e1, t.inverseL1, t.e2, t.inverseL2);
  addScaled(blocks, t.exactOuter, outer(toEigen(t.g1), toEigen(t.g2)));
  if (t.cosine != 0.0)
  {
    addScaled(blocks, t.cosine, cosineHessian(arms));
  }
  if (t.normal != 0.0)
  {
    const Eigen::Vector3d n = toEigen(sheetNormal);
    blocks.aa += t.normal * unitDotHessian(arms.e1, arms.inverseL1, n);
    blocks.bb += t.normal * unitDotHessian(arms.e2, arms.inverseL2, n);
  }
  return blocks;
}

/// For each centre around a particle (Centres) and term there: the particle's
/// role (-1: not a member), which members' blocks its row keeps (the centre and
/// those after it in row-major order; BlockStencilMatrix.h stores the others as
/// their mirrors' transposes), and the arm-end blocks those need.
struct RowTerms
{
  int role[5][IncrementalPotential::TermsPerCentre];
  bool member[5][IncrementalPotential::TermsPerCentre][3];
  NeededBlocks need[5][IncrementalPotential::TermsPerCentre];
};

const RowTerms& rowTerms()
{
  static const RowTerms table = [] {
    RowTerms r{};
    for (int c = 0; c < 5; ++c)
    {
      for (int t = 0; t < IncrementalPotential::TermsPerCentre; ++t)
      {
        const int role = roleIn(t, Centres[c][0], Centres[c][1]);
        r.role[c][t] = role;
        if (role < 0)
        {
          continue;
        }
        bool kept[3];
        for (int m = 0; m < 3; ++m)
        {
          const int di = Centres[c][0] + TermMembers[t][m][0], dj = Centres[c][1] + TermMembers[t][m][1];
          kept[m] = keptByRow(di, dj);
          r.member[c][t][m] = kept[m];
        }
        // Members 0, 1, 2 are a, o, b (memberBlock's sums).
        NeededBlocks& n = r.need[c][t];
        if (role == 0)
        {
          n.aa = kept[0] || kept[1];
          n.ab = kept[1] || kept[2];
        }
        else if (role == 2)
        {
          n.bb = kept[2] || kept[1];
          n.ab = kept[0] || kept[1];
        }
        else
        {
          n.aa = kept[0] || kept[1];
          n.bb = kept[2] || kept[1];
          n.ab = kept[0] || kept[1] || kept[2];
        }
      }
    }
    return r;
  }();
  return table;
}

/// Block (role, member) of a term from its arm-end blocks; members 0, 1, 2 are
/// the first end, the centre and the second end, the centre's blocks minus
/// the sum over both ends (the term depends on the arm vectors only).
Block3 memberBlock(const ArmEndBlocks& b, int role, int member)
{
  const Block3* f[2][2] = { { &b.aa, &b.ab }, { &b.ba, &b.bb } };
  auto sum = [&](int arm, int m) -> Block3 {
    // Arm `arm` of the role against member m.
    if (m == 1)
    {
      return -(*f[arm][0] + *f[arm][1]);
    }
    return *f[arm][m / 2];
  };
  if (role == 1)
  {
    return -(sum(0, member) + sum(1, member));
  }
  return sum(role / 2, member);
}

/// Arm k of a term (0: first, 2: second) from the centre's arms.
struct Arm
{
  Vec3 unit;
  double inverseLength = 0.0; // 0: no arm
};

using Term = IncrementalPotential::Term;
using CentreTerms = std::array<Term, IncrementalPotential::TermsPerCentre>;

/// The drag coefficient C3 a |n0.U0| (kg/s) of particle p at the step's start
/// (AirResistance.h): n0 from the start's segment directions, U0 = wind - v0.
double startDragCoefficient(const ModelParameters& model, const ClothState& s, const ForceField& forces, std::size_t p)
{
  const std::size_t row = static_cast<std::size_t>(s.grid.nx);
  const SegmentTerms& t = forces.segments[p];
  const std::size_t j = p % row;
  const Vec3 east = t.unit[0], north = t.unit[1];
  const Vec3 west = j > 0 ? -1.0 * forces.segments[p - 1].unit[0] : Vec3{};
  const Vec3 south = p >= row ? -1.0 * forces.segments[p - row].unit[1] : Vec3{};
  const bool hasWest = j > 0 && forces.segments[p - 1].inverseLength[0] > 0.0;
  const bool hasSouth = p >= row && forces.segments[p - row].inverseLength[1] > 0.0;
  const Vec3 normal = surfaceNormal(t.inverseLength[0] > 0.0 ? &east : nullptr, hasWest ? &west : nullptr,
    t.inverseLength[1] > 0.0 ? &north : nullptr, hasSouth ? &south : nullptr);
  const Vec3 relativeWind = model.wind - Vec3{ s.vx[p], s.vy[p], s.vz[p] };
  return model.c3 * (s.mass[p] / model.arealDensity) * std::abs(dot(normal, relativeWind));
}

/// The nearest point of any obstacle's surface within `reach` (m) of x; its
/// distance infinite where there is none.
SurfacePoint nearestSurface(const ObstacleSet& obstacles, const Vec3& x, double reach)
{
  SurfacePoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const auto& obstacle : obstacles)
  {
    SurfacePoint sp;
    if (obstacle->nearest(x, reach, sp) && sp.distance < best.distance)
    {
      best = sp;
    }
  }
  return best;
}

/// The four arms of a centre at the trial positions, from its own segments
/// and its west and south neighbours'; an absent arm has no length.
struct CentreArms
{
  Arm east, west, north, south;
};

CentreArms centreArms(
  const std::vector<std::array<IncrementalPotential::Segment, 2>>& segments, std::size_t p, int i, int j, int nx, int ny)
{
  const std::size_t row = static_cast<std::size_t>(nx);
  CentreArms arms;
  if (j + 1 < nx)
  {
    arms.east = { segments[p][0].unit, segments[p][0].inverseLength };
  }
  if (j > 0)
  {
    arms.west = { -1.0 * segments[p - 1][0].unit, segments[p - 1][0].inverseLength };
  }
  if (i + 1 < ny)
  {
    arms.north = { segments[p][1].unit, segments[p][1].inverseLength };
  }
  if (i > 0)
  {
    arms.south = { -1.0 * segments[p - row][1].unit, segments[p - row][1].inverseLength };
  }
  return arms;
}

/// What every centre of a pass shares: the model, the state (its hysteresis
/// branches), the sheet normals n0 held from the step's start.
struct CentreInputs
{
  const ModelParameters& m;
  const ClothState& s;
  const std::vector<Vec3>& sheetNormal;
  double sigma;       // the grid spacing, m
  double quarterCell; // sigma^2 / 4, m^2
  bool shearLoop;     // the shear hysteresis is on
};

/// One yarn direction's hinges (weft or warp): the elastic rigidity and, when
/// `loop`, the bending hysteresis with the state's branches.
struct HingeYarn
{
  double rigidity; // B, N m
  bool loop;
  double width; // 2HB, N
  const std::vector<double>& branch;
  const std::vector<double>& seen;
};

/// Hinges: elastic B (1 + e1.e2) and the loop sigma^2 (2HB/2) Phi(K - K0), of
/// the hinge at centre p between arms a and b; its energy (J) added to `energy`.
void bendingHinge(Term& t, const Arm& a, const Arm& b, const HingeShare& share, const HingeYarn& yarn,
  const CentreInputs& c, std::size_t p, double& energy)
{
  const ModelParameters& m = c.m;
  const double sigma = c.sigma;
  const double rigidity = yarn.rigidity;
  const bool loop = yarn.loop;
  if (!(a.inverseLength > 0.0 && b.inverseLength > 0.0) || (rigidity <= 0.0 && !loop))
  {
    return;
  }
  const ArmPair pair = armPair(a.unit, a.inverseLength, b.unit, b.inverseLength);
  t = Term{};
  t.active = true;
  t.rigidity = share.elastic * rigidity;
  t.e1 = a.unit;
  t.e2 = b.unit;
  t.inverseL1 = a.inverseLength;
  t.inverseL2 = b.inverseLength;
  t.onFirst = t.rigidity * pair.cosineGradientFirst();
  t.onSecond = t.rigidity * pair.cosineGradientSecond();
  t.cosine = t.rigidity;
  energy += t.rigidity * (1.0 + pair.cosine);
  if (loop)
  {
    const Vec3& normal = c.sheetNormal[p];
    const double half = 0.5 * share.loop * yarn.width; // 2HB/2 on this hinge's width, N
    const double curvature = dot(normal, pair.e1 + pair.e2) / sigma;
    const BranchPotential loopNow =
      branchPotential(yarn.branch[p], curvature - yarn.seen[p], m.bendingHysteresisTransition);
    // dK/da = (n - (n.e1) e1) / (sigma l1): force sigma^2 half s dK/dx.
    t.g1 = pair.inverseL1 * (normal - dot(normal, pair.e1) * pair.e1);
    t.g2 = pair.inverseL2 * (normal - dot(normal, pair.e2) * pair.e2);
    t.onFirst += (sigma * half * loopNow.branch) * t.g1;
    t.onSecond += (sigma * half * loopNow.branch) * t.g2;
    t.outer = half * loopNow.stiffness;
    t.exactOuter = t.outer;
    t.normal = sigma * half * loopNow.branch;
    energy += sigma * sigma * half * loopNow.potential;
  }
}

/// One quadrant between arms a and b (both present), its loop's branch at
/// `slot` of the state's quadrants; its energy (J) added to `energy`.
void shearQuadrant(Term& t, const Arm& a, const Arm& b, const CentreInputs& c, std::size_t slot, double& energy)
{
  const ModelParameters& m = c.m;
  const ClothState& s = c.s;
  const double quarterCell = c.quarterCell;
  const ArmPair pair = armPair(a.unit, a.inverseLength, b.unit, b.inverseLength);
  const ShearAngle angle = shearAngle(pair);
  double generalized = quarterCell * m.shearRigidity * angle.phi; // dU/dphi, N m
  double stiffness = quarterCell * m.shearRigidity;               // d2U/dphi2
  energy += 0.5 * quarterCell * m.shearRigidity * angle.phi * angle.phi;
  if (c.shearLoop)
  {
    const double half = 0.5 * m.shearHysteresis;
    const BranchPotential loopNow =
      branchPotential(s.quadrantBranch[slot], angle.phi - s.quadrantAngleSeen[slot], m.shearHysteresisTransition);
    generalized += quarterCell * half * loopNow.branch;
    stiffness += quarterCell * half * loopNow.stiffness;
    energy += quarterCell * half * loopNow.potential;
  }
  // phi = asin(e1.e2): dphi/dx = grad(e1.e2) / cos(phi).
  t = Term{};
  t.active = true;
  t.e1 = a.unit;
  t.e2 = b.unit;
  t.inverseL1 = a.inverseLength;
  t.inverseL2 = b.inverseLength;
  t.g1 = pair.cosineGradientFirst();
  t.g2 = pair.cosineGradientSecond();
  t.onFirst = (generalized * angle.inverseSine) * t.g1;
  t.onSecond = (generalized * angle.inverseSine) * t.g2;
  // U(phi(c)): U'' phi'^2 grad c grad c^T + U' phi'' (the same) + U' phi' Hess c,
  // phi' = 1 / cos(phi), phi'' = c / cos(phi)^3; Definite keeps the first.
  const double dPhi = angle.inverseSine;
  t.outer = stiffness * dPhi * dPhi;
  t.elasticOuter = quarterCell * m.shearRigidity * dPhi * dPhi;
  t.exactOuter = t.outer + generalized * angle.cosine * dPhi * dPhi * dPhi;
  t.cosine = generalized * dPhi;
}

/// Quadrants: (sigma^2/4) (G phi^2 / 2 + (2HG/2) Phi(phi - phi0)), the four at
/// centre p into its terms 2 to 5; their energy (J) added to `energy`.
void shearQuadrants(CentreTerms& terms, const CentreArms& arms, const CentreInputs& c, std::size_t p, double& energy)
{
  const Arm* pairs[4][2] = { { &arms.east, &arms.north }, { &arms.north, &arms.west }, { &arms.west, &arms.south },
    { &arms.south, &arms.east } };
  for (int k = 0; k < 4; ++k)
  {
    const Arm& a = *pairs[k][0];
    const Arm& b = *pairs[k][1];
    if (!(a.inverseLength > 0.0 && b.inverseLength > 0.0))
    {
      continue;
    }
    shearQuadrant(terms[static_cast<std::size_t>(2 + k)], a, b, c, 4 * p + static_cast<std::size_t>(k), energy);
  }
}

/// The cells a particle is a corner of, as (di, dj) from it to the cell's
/// south-west corner, in the order of the particle's corner in each (a, b, c,
/// e of TwistForce.h): its own cell, then west, south and south-west.
constexpr int CellsOf[4][2] = { { 0, 0 }, { 0, -1 }, { -1, 0 }, { -1, -1 } };
/// A cell's corners as (di, dj) from its south-west corner.
constexpr int CellCorners[4][2] = { { 0, 0 }, { 0, 1 }, { 1, 0 }, { 1, 1 } };

/// The twist of the cell at south-west corner p (row i, column j), when its
/// four sides exist; its energy (J) added to `energy`.
void cellTwistTerm(IncrementalPotential::Cell& cell, const ClothState& s, int i, int j, double scale, double& energy)
{
  std::size_t corner[4];
  cell.active = scale > 0.0 && cellCorners(s, i, j, corner);
  if (!cell.active)
  {
    return;
  }
  cell.scale = scale;
  cell.twist = cellTwist(s, corner);
  energy += 0.5 * scale * cell.twist.volume * cell.twist.volume;
}

/// One particle's row of the Hessian (N/m), in double, stored once at the end.
struct HessianRow
{
  const ClothGrid& g;
  const std::vector<std::uint8_t>& fixed;
  int i, j;
  Block3 block[StencilSize];

  HessianRow(const ClothGrid& grid, const std::vector<std::uint8_t>& fixedPoints, int rowI, int rowJ)
    : g(grid)
    , fixed(fixedPoints)
    , i(rowI)
    , j(rowJ)
  {
    for (Block3& b : block)
    {
      b.setZero();
    }
  }

  Block3& centre() { return block[StencilCentre]; }

  /// Adds `b` to the block against the particle (di, dj) away, unless it is fixed.
  void add(int di, int dj, const Block3& b)
  {
    if (!fixed[g.index(i + di, j + dj)])
    {
      block[stencilSlot(di, dj)] += b;
    }
  }

  void store(BlockStencilMatrix& hessian, long long node) const
  {
    for (int k = 0; k < StencilSize; ++k)
    {
      if (hessian.isUpperOrCentre(k)) // the others are their mirrors' transposes
      {
        hessian.setBlock(node, k, block[k]);
      }
    }
  }
};

/// Segments: C = S'' u u^T + (S'/r)(I - u u^T) + (c/h) u0 u0^T, +C on the
/// particle, -C to the neighbour (di, dj) away; Definite clamps S'/r at >= 0 (a
/// compressed segment's transverse stiffness is negative). u0 and c (kg/s):
/// the segment's damping direction and coefficient.
void addSegmentBlocks(HessianRow& row, const IncrementalPotential::Segment& t, const Vec3& dampingDirection,
  double dampingCoefficient, double h, bool exact, int di, int dj)
{
  if (!(t.inverseLength > 0.0))
  {
    return;
  }
  const double transverse = (exact ? t.tension : std::max(t.tension, 0.0)) * t.inverseLength;
  const Eigen::Vector3d u = toEigen(t.unit), u0 = toEigen(dampingDirection);
  const Block3 c = (t.axial - transverse) * (u * u.transpose()) + transverse * Block3::Identity() +
    (dampingCoefficient / h) * (u0 * u0.transpose());
  row.centre() += c;
  if (keptByRow(di, dj)) // (di, dj) is never the centre; the lower one is its mirror's transpose
  {
    row.add(di, dj, -c);
  }
}

/// Term t at the centre c (as (di, dj) from the particle), of which the particle
/// is member `role`: its blocks against the members the row keeps.
void addTermBlocks(HessianRow& row, const Term& term, const Vec3& sheetNormal, const int* c, int t, int role,
  const bool* kept, NeededBlocks need, bool exact)
{
  if (!exact && !(term.rigidity > 0.0))
  {
    // A rank-one term (a quadrant, a loop-only hinge): s G_role G_member^T.
    const Eigen::Vector3d g[3] = { toEigen(term.g1), -toEigen(term.g1 + term.g2), toEigen(term.g2) };
    const Eigen::Vector3d scaled = term.outer * g[role];
    for (int member = 0; member < 3; ++member)
    {
      if (kept[member])
      {
        row.add(c[0] + TermMembers[t][member][0], c[1] + TermMembers[t][member][1], scaled * g[member].transpose());
      }
    }
    return;
  }
  const ArmEndBlocks ends = termBlocks(term, sheetNormal, exact, need);
  for (int member = 0; member < 3; ++member)
  {
    if (kept[member])
    {
      row.add(c[0] + TermMembers[t][member][0], c[1] + TermMembers[t][member][1], memberBlock(ends, role, member));
    }
  }
}

/// Hinges and quadrants: row `role` of each term's blocks, those the row keeps.
/// With materialDamping, the Gauss-Newton blocks of the elastic bending and
/// shear alone (MaterialDamping.h): the loops' parts left out.
void addCentreTermBlocks(HessianRow& row, const std::vector<CentreTerms>& terms, const std::vector<Vec3>& sheetNormal,
  bool exact, bool materialDamping = false)
{
  const int nx = row.g.nx, ny = row.g.ny;
  const RowTerms& table = rowTerms();
  for (int centreIndex = 0; centreIndex < 5; ++centreIndex)
  {
    const int* c = Centres[centreIndex];
    const int ci = row.i + c[0], cj = row.j + c[1];
    if (ci < 0 || ci >= ny || cj < 0 || cj >= nx)
    {
      continue;
    }
    const std::size_t centre = row.g.index(ci, cj);
    const auto& centreTerms = terms[centre];
    for (int t = 0; t < IncrementalPotential::TermsPerCentre; ++t)
    {
      const Term& term = centreTerms[static_cast<std::size_t>(t)];
      const int role = table.role[centreIndex][t];
      if (!term.active || role < 0)
      {
        continue;
      }
      if (materialDamping)
      {
        Term elastic = term;
        elastic.outer = elastic.elasticOuter;
        addTermBlocks(row, elastic, sheetNormal[centre], c, t, role, table.member[centreIndex][t],
          table.need[centreIndex][t], false);
        continue;
      }
      addTermBlocks(row, term, sheetNormal[centre], c, t, role, table.member[centreIndex][t],
        table.need[centreIndex][t], exact);
    }
  }
}

/// The cells' twist: row `role` of k (grad V grad V^T + [exact] V Hess V) of
/// each cell the particle is a corner of.
void addCellBlocks(HessianRow& row, const std::vector<IncrementalPotential::Cell>& cells, bool exact)
{
  const int nx = row.g.nx, ny = row.g.ny;
  for (int role = 0; role < 4; ++role)
  {
    const int ci = row.i + CellsOf[role][0], cj = row.j + CellsOf[role][1];
    if (ci < 0 || cj < 0 || ci + 1 >= ny || cj + 1 >= nx)
    {
      continue;
    }
    const IncrementalPotential::Cell& cell = cells[row.g.index(ci, cj)];
    if (!cell.active)
    {
      continue;
    }
    const Eigen::Vector3d mine = cell.scale * toEigen(cell.twist.gradient[role]);
    for (int corner = 0; corner < 4; ++corner)
    {
      const int di = CellsOf[role][0] + CellCorners[corner][0], dj = CellsOf[role][1] + CellCorners[corner][1];
      if (!keptByRow(di, dj))
      {
        continue;
      }
      Block3 block = mine * toEigen(cell.twist.gradient[corner]).transpose();
      if (exact)
      {
        block += (cell.scale * cell.twist.volume) * twistVolumeHessian(cell.twist, role, corner);
      }
      row.add(di, dj, block);
    }
  }
}

/// Adds the symmetric block k = (xx, yy, zz, xy, xz, yz) to `target`.
void addSymmetric(Block3& target, const std::array<double, 6>& k)
{
  Block3 block;
  block << k[0], k[3], k[4], k[3], k[1], k[5], k[4], k[5], k[2];
  target += block;
}

} // namespace

ImplicitStage backwardEulerStage(const ClothState& s, const ModelParameters& model, double h)
{
  ImplicitStage stage;
  stage.span = h;
  stage.inertiaScale = h * h;
  stage.velocityTime = h;
  const std::size_t n = s.size();
  stage.predicted.resize(n);
  stage.velocityBase.resize(n);
  const Vec3 gravityDrop = (h * h) * model.gravity;
  for (std::size_t p = 0; p < n; ++p)
  {
    const Vec3 x0{ s.x[p], s.y[p], s.z[p] };
    stage.predicted[p] = x0 + h * Vec3{ s.vx[p], s.vy[p], s.vz[p] } + gravityDrop;
    stage.velocityBase[p] = x0;
  }
  return stage;
}

void IncrementalPotential::begin(const ClothState& s, const ForceField& forces, const ModelParameters& model,
  double h, const ObstacleSet& obstacles, const std::vector<double>& contactForce)
{
  begin(s, forces, model, backwardEulerStage(s, model, h), obstacles, contactForce);
}

void IncrementalPotential::begin(const ClothState& s, const ForceField& forces, const ModelParameters& model,
  const ImplicitStage& stage, const ObstacleSet& obstacles, const std::vector<double>& contactForce)
{
  Model = model;
  Span = stage.span;
  InertiaScale = stage.inertiaScale;
  VelocityTime = stage.velocityTime;
  Obstacles = &obstacles;
  const ClothGrid& g = s.grid;
  Grid = PaddedGrid{ g.nx, g.ny };
  const std::size_t n = s.size();
  const std::size_t row = static_cast<std::size_t>(g.nx);
  Fixed.assign(n, 0);
  X0 = s.x;
  Y0 = s.y;
  Z0 = s.z;
  Predicted.resize(n);
  DampingDirection.assign(n, { Vec3{}, Vec3{} });
  DampingCoefficient.assign(n, { 0.0, 0.0 });
  AirCoefficient.assign(n, 0.0);
  SheetNormal = forces.sheetNormal.size() == n ? forces.sheetNormal : std::vector<Vec3>(n);
  Segments.resize(n);
  Terms.resize(n);
  Cells.resize(n);
  RowEnergy.assign(static_cast<std::size_t>(g.ny), 0.0);
  Clearance.assign(n, 0.0);
  CarriedStart.resize(n);
  ObstacleGradient.assign(n, Vec3{});
  ObstacleStiffness.assign(n, {});
  Support.assign(n, 0.0);
  FrictionForce.assign(n, 0.0);
  FrictionNormal.assign(n, Vec3{});
  FrictionVelocity.assign(n, Vec3{});
  const bool friction = contactForce.size() == n &&
    (model.contact.staticFriction > 0.0 || model.contact.kineticFriction > 0.0);
  // Beyond this a move is checked for crossing a surface (obstaclePass).
  const double clearanceReach = std::max(4.0 * g.spacing, 2.0 * model.contact.thickness);
  const double obstacleSpeed = fastestSurface(obstacles); // m/s

  VelocityBase.resize(n);
  parallelFor(0, static_cast<long long>(n), [&](long long q) {
    const std::size_t p = static_cast<std::size_t>(q);
    Fixed[p] = (s.pinned[p] || !s.isPresent(p)) ? 1 : 0;
    const Vec3 x0{ X0[p], Y0[p], Z0[p] };
    Predicted[p] = Fixed[p] ? x0 : stage.predicted[p];
    VelocityBase[p] = Fixed[p] ? x0 : stage.velocityBase[p];
    const SegmentTerms& t = forces.segments[p];
    const std::size_t ends[2] = { p + 1, p + row };
    for (int k = 0; k < 2; ++k)
    {
      if (t.inverseLength[k] > 0.0)
      {
        DampingDirection[p][static_cast<std::size_t>(k)] = t.unit[k];
        DampingCoefficient[p][static_cast<std::size_t>(k)] =
          stretchDampingForce(model.stretchDamping, s.mass[p], s.mass[ends[k]], 1.0);
      }
    }
    if (model.c3 > 0.0 && !Fixed[p])
    {
      AirCoefficient[p] = startDragCoefficient(model, s, forces, p);
    }
    CarriedStart[p] = x0;
    if (!obstacles.empty() && !Fixed[p])
    {
      holdObstacleStart(p, x0, obstacleSpeed, clearanceReach, friction ? contactForce[p] : 0.0);
    }
  }, ParticleGrain);
  DampingScale = model.stiffnessDamping > 0.0 ? model.stiffnessDamping / VelocityTime : 0.0;
  if (DampingScale > 0.0)
  {
    holdStiffnessDamping(s);
  }
}

void IncrementalPotential::holdStiffnessDamping(const ClothState& s)
{
  DampingScale = 0.0; // the terms at the start, without the damping itself
  evaluate(s, nullptr);
  const ClothGrid& g = s.grid;
  DampingBlocks.assign(s.size() * StencilSize, Block3::Zero());
  parallelFor(0, g.ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      if (Fixed[p])
      {
        continue;
      }
      HessianRow row(g, Fixed, i, j);
      addCentreTermBlocks(row, Terms, SheetNormal, false, true);
      addCellBlocks(row, Cells, false);
      for (int k = StencilCentre; k < StencilSize; ++k)
      {
        DampingBlocks[p * StencilSize + static_cast<std::size_t>(k)] = row.block[k];
      }
    }
  });
  // The blocks before the centre are the mirrors' transposes (Hessian symmetry).
  parallelFor(0, g.ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      for (int k = 0; k < StencilCentre; ++k)
      {
        const int qi = i + StencilOffsets[k][0], qj = j + StencilOffsets[k][1];
        if (qi >= 0 && qi < g.ny && qj >= 0 && qj < g.nx)
        {
          const std::size_t q = g.index(qi, qj);
          DampingBlocks[p * StencilSize + static_cast<std::size_t>(k)] =
            DampingBlocks[q * StencilSize + static_cast<std::size_t>(StencilSize - 1 - k)].transpose();
        }
      }
    }
  });
  DampingScale = Model.stiffnessDamping / VelocityTime;
}

double IncrementalPotential::stiffnessDampingPass(const ClothState& s)
{
  const ClothGrid& g = s.grid;
  const std::size_t n = s.size();
  DampingDisplacement.resize(n);
  DampedDisplacement.resize(n);
  parallelFor(0, static_cast<long long>(n), [&](long long q) {
    const std::size_t p = static_cast<std::size_t>(q);
    DampingDisplacement[p] = Fixed[p] ? Vec3{} : Vec3{ s.x[p], s.y[p], s.z[p] } - VelocityBase[p];
  }, ParticleGrain);
  std::vector<double> rowEnergy(static_cast<std::size_t>(g.ny), 0.0);
  parallelFor(0, g.ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    double energy = 0.0;
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int k = 0; k < StencilSize; ++k)
      {
        const int qi = i + StencilOffsets[k][0], qj = j + StencilOffsets[k][1];
        if (qi >= 0 && qi < g.ny && qj >= 0 && qj < g.nx)
        {
          sum += DampingBlocks[p * StencilSize + static_cast<std::size_t>(k)] *
            toEigen(DampingDisplacement[g.index(qi, qj)]);
        }
      }
      DampedDisplacement[p] = Vec3{ sum.x(), sum.y(), sum.z() };
      energy += dot(DampingDisplacement[p], DampedDisplacement[p]);
    }
    rowEnergy[static_cast<std::size_t>(i)] = energy;
  });
  double energy = 0.0;
  for (const double e : rowEnergy)
  {
    energy += e;
  }
  return 0.5 * DampingScale * energy;
}

void IncrementalPotential::holdObstacleStart(
  std::size_t p, const Vec3& x0, double obstacleSpeed, double clearanceReach, double laggedSupport)
{
  const ObstacleSet& obstacles = *Obstacles;
  const double thickness = Model.contact.thickness;
  if (obstacleSpeed > 0.0)
  {
    CarriedStart[p] = carriedWithSurface(obstacles, x0, Span, thickness + Span * obstacleSpeed);
  }
  Clearance[p] = obstacleClearance(obstacles, CarriedStart[p], clearanceReach);
  if (laggedSupport > 0.0)
  {
    // The surface the particle rests on: the nearest within twice the thickness.
    const SurfacePoint best = nearestSurface(obstacles, x0, 2.0 * thickness);
    if (std::isfinite(best.distance))
    {
      FrictionForce[p] = laggedSupport;
      FrictionNormal[p] = best.normal;
      FrictionVelocity[p] = best.velocity;
    }
  }
}

double IncrementalPotential::obstaclePass(const ClothState& s)
{
  const double thickness = Model.contact.thickness;
  auto range = [&](long long first, long long last) {
    double energy = 0.0;
    for (std::size_t p = static_cast<std::size_t>(first); p < static_cast<std::size_t>(last); ++p)
    {
      ObstacleGradient[p] = Vec3{};
      ObstacleStiffness[p] = {};
      Support[p] = 0.0;
      if (Fixed[p])
      {
        continue;
      }
      const Vec3 x{ s.x[p], s.y[p], s.z[p] };
      if (norm(x - CarriedStart[p]) > Clearance[p] &&
        !obstaclePathClear(*Obstacles, CarriedStart[p], x, 1e-3 * thickness))
      {
        energy = std::numeric_limits<double>::infinity();
        continue;
      }
      const double k = ContactStiffness * s.mass[p] / InertiaScale;
      const BarrierResponse barrier = obstacleBarrier(*Obstacles, x, thickness, k);
      energy += barrier.energy;
      ObstacleGradient[p] = barrier.gradient;
      Support[p] = barrier.support;
      ObstacleStiffness[p] = barrier.stiffness;
      if (FrictionForce[p] > 0.0)
      {
        // The slip: the stage's velocity relative to the surface, times its
        // velocity time (the motion along the surface over a backward Euler step).
        const Vec3 slip = (x - VelocityBase[p]) - VelocityTime * FrictionVelocity[p];
        const FrictionResponse f = contactFriction(slip, FrictionNormal[p], FrictionForce[p],
          Model.contact.staticFriction, Model.contact.kineticFriction, FrictionCreep * VelocityTime);
        energy += f.energy;
        ObstacleGradient[p] += f.gradient;
        for (int k = 0; k < 6; ++k)
        {
          ObstacleStiffness[p][static_cast<std::size_t>(k)] += f.stiffness[static_cast<std::size_t>(k)];
        }
      }
    }
    return energy;
  };
  return parallelReduce(0, static_cast<long long>(s.size()), ParticleGrain, 0.0, range,
    [](double a, double b) { return a + b; });
}

void IncrementalPotential::segmentPass(const ClothState& s)
{
  const ClothGrid& g = s.grid;
  const int nx = g.nx, ny = g.ny;
  const double sigma = g.spacing;
  const std::size_t row = static_cast<std::size_t>(nx);
  const double h = VelocityTime;
  const double inertia = 0.5 / InertiaScale;
  parallelFor(0, ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    double energy = 0.0;
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      const Vec3 x{ s.x[p], s.y[p], s.z[p] };
      const Vec3 moved = x - VelocityBase[p];
      if (!Fixed[p])
      {
        const Vec3 fromPredicted = x - Predicted[p];
        const Vec3 againstWind = moved - h * Model.wind;
        energy += inertia * s.mass[p] * dot(fromPredicted, fromPredicted) +
          (0.5 / h) * (AirCoefficient[p] * dot(againstWind, againstWind) +
                        Model.viscousDamping * s.mass[p] * dot(moved, moved));
      }
      const bool exists[2] = { j + 1 < nx && s.linked(p, p + 1), i + 1 < ny && s.linked(p, p + row) };
      const std::size_t ends[2] = { p + 1, p + row };
      for (int k = 0; k < 2; ++k)
      {
        Segment& segment = Segments[p][static_cast<std::size_t>(k)];
        segment = Segment{};
        if (!exists[k])
        {
          continue;
        }
        const std::size_t q = ends[k];
        const Vec3 d = Vec3{ s.x[q], s.y[q], s.z[q] } - x;
        const double r = norm(d);
        if (!(r > 0.0) || !std::isfinite(r))
        {
          energy = std::numeric_limits<double>::infinity(); // collapsed: outside the domain of R
          continue;
        }
        const SegmentResponse stretch = stretchResponse(r, sigma, Model.c0);
        const Vec3& u0 = DampingDirection[p][static_cast<std::size_t>(k)];
        const double c = DampingCoefficient[p][static_cast<std::size_t>(k)];
        const double closing = dot(u0, (Vec3{ s.x[q], s.y[q], s.z[q] } - VelocityBase[q]) - moved);
        segment.inverseLength = 1.0 / r;
        segment.unit = segment.inverseLength * d;
        segment.tension = stretch.force;
        segment.axial = stretch.stiffness;
        segment.damping = (c / h) * closing;
        energy += stretch.energy + (0.5 * c / h) * closing * closing;
      }
    }
    RowEnergy[static_cast<std::size_t>(i)] = energy;
  });
}

void IncrementalPotential::centrePass(const ClothState& s)
{
  const ClothGrid& g = s.grid;
  const int nx = g.nx, ny = g.ny;
  const double sigma = g.spacing;
  const std::size_t n = s.size();
  const ModelParameters& m = Model;
  const bool weftLoop = m.bendingHysteresisWeft > 0.0 && s.weftBranch.size() == n;
  const bool warpLoop = m.bendingHysteresisWarp > 0.0 && s.warpBranch.size() == n;
  const bool shearLoop = m.shearHysteresis > 0.0 && s.quadrantBranch.size() == 4 * n;
  const bool shearing = m.shearRigidity > 0.0 || shearLoop;
  const double quarterCell = 0.25 * sigma * sigma;
  const CentreInputs inputs{ m, s, SheetNormal, sigma, quarterCell, shearLoop };
  const HingeYarn weft{ m.bendingRigidityWeft, weftLoop, m.bendingHysteresisWeft, s.weftBranch, s.weftCurvatureSeen };
  const HingeYarn warp{ m.bendingRigidityWarp, warpLoop, m.bendingHysteresisWarp, s.warpBranch, s.warpCurvatureSeen };
  const double twistScaleNow = twistScale(m, sigma);
  parallelFor(0, ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    double energy = 0.0;
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      auto& terms = Terms[p];
      for (Term& t : terms)
      {
        t.active = false;
      }
      const CentreArms arms = centreArms(Segments, p, i, j, nx, ny);
      // The weft hinge (west, centre, east) and the warp hinge (south, centre,
      // north), with their shares of the patch (HingeShare.h).
      bendingHinge(terms[0], arms.west, arms.east, weftHingeShare(s, i, j), weft, inputs, p, energy);
      bendingHinge(terms[1], arms.south, arms.north, warpHingeShare(s, i, j), warp, inputs, p, energy);
      if (shearing)
      {
        shearQuadrants(terms, arms, inputs, p, energy);
      }
      cellTwistTerm(Cells[p], s, i, j, twistScaleNow, energy);
    }
    RowEnergy[static_cast<std::size_t>(i)] += energy;
  });
}

double IncrementalPotential::evaluate(const ClothState& s, Eigen::VectorXd* gradient)
{
  segmentPass(s);
  centrePass(s);
  double energy = 0.0;
  for (const double e : RowEnergy)
  {
    energy += e;
  }
  if (Obstacles && !Obstacles->empty())
  {
    energy += obstaclePass(s);
  }
  if (Model.contact.selfCollision)
  {
    const std::size_t n = s.size();
    SelfFx.assign(n, 0.0);
    SelfFy.assign(n, 0.0);
    SelfFz.assign(n, 0.0);
    energy += addSelfRepulsion(s, Model, 0.0, 0.0, Self, SelfFx, SelfFy, SelfFz).energy;
  }
  if (DampingScale > 0.0)
  {
    energy += stiffnessDampingPass(s);
  }
  if (gradient)
  {
    gatherGradient(s, *gradient);
  }
  return std::isfinite(energy) ? energy : std::numeric_limits<double>::infinity();
}

void IncrementalPotential::addSegmentGradient(int i, int j, int nx, Vec3& sum) const
{
  const std::size_t p = static_cast<std::size_t>(i) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(j);
  // Segments: S' u + damping u0 pulls the owner towards its neighbour.
  auto segment = [&](std::size_t owner, int k, double sign) {
    const Segment& t = Segments[owner][static_cast<std::size_t>(k)];
    if (t.inverseLength > 0.0)
    {
      sum += sign * (t.tension * t.unit + t.damping * DampingDirection[owner][static_cast<std::size_t>(k)]);
    }
  };
  segment(p, 0, -1.0);
  segment(p, 1, -1.0);
  if (j > 0)
  {
    segment(p - 1, 0, 1.0);
  }
  if (i > 0)
  {
    segment(p - static_cast<std::size_t>(nx), 1, 1.0);
  }
}

void IncrementalPotential::addCentreAndCellGradient(int i, int j, const ClothGrid& g, Vec3& sum) const
{
  const int nx = g.nx, ny = g.ny;
  // The hinges and quadrants p is a member of.
  for (const auto& c : Centres)
  {
    const int ci = i + c[0], cj = j + c[1];
    if (ci < 0 || ci >= ny || cj < 0 || cj >= nx)
    {
      continue;
    }
    const auto& terms = Terms[g.index(ci, cj)];
    for (int t = 0; t < TermsPerCentre; ++t)
    {
      const Term& term = terms[static_cast<std::size_t>(t)];
      const int role = term.active ? roleIn(t, c[0], c[1]) : -1;
      if (role == 0)
      {
        sum += term.onFirst;
      }
      else if (role == 2)
      {
        sum += term.onSecond;
      }
      else if (role == 1)
      {
        sum -= term.onFirst + term.onSecond;
      }
    }
  }
  // The cells p is a corner of: k V dV/dx.
  for (int role = 0; role < 4; ++role)
  {
    const int ci = i + CellsOf[role][0], cj = j + CellsOf[role][1];
    if (ci < 0 || cj < 0 || ci + 1 >= ny || cj + 1 >= nx)
    {
      continue;
    }
    const Cell& cell = Cells[g.index(ci, cj)];
    if (cell.active)
    {
      sum += (cell.scale * cell.twist.volume) * cell.twist.gradient[role];
    }
  }
}

void IncrementalPotential::gatherGradient(const ClothState& s, Eigen::VectorXd& gradient) const
{
  const ClothGrid& g = s.grid;
  const double h = VelocityTime;
  const bool self = Model.contact.selfCollision && SelfFx.size() == s.size();
  const bool stiffnessDamping = DampingScale > 0.0;
  if (gradient.size() != 3 * Grid.nodes())
  {
    gradient = paddedZero(Grid);
  }
  parallelFor(0, g.ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      auto out = gradient.segment<3>(3 * Grid.index(i, j));
      if (Fixed[p])
      {
        out.setZero();
        continue;
      }
      // Inertia and the per-particle dissipation, then the terms p is in.
      const Vec3 x{ s.x[p], s.y[p], s.z[p] };
      const Vec3 moved = x - VelocityBase[p];
      Vec3 sum = (s.mass[p] / InertiaScale) * (x - Predicted[p]) +
        (AirCoefficient[p] / h) * (moved - h * Model.wind) + (Model.viscousDamping * s.mass[p] / h) * moved;
      addSegmentGradient(i, j, g.nx, sum);
      addCentreAndCellGradient(i, j, g, sum);
      if (self)
      {
        sum -= Vec3{ SelfFx[p], SelfFy[p], SelfFz[p] };
      }
      sum += ObstacleGradient[p];
      out = toEigen(sum);
      if (stiffnessDamping)
      {
        out += DampingScale * toEigen(DampedDisplacement[p]);
      }
    }
  });
}

void IncrementalPotential::assembleHessian(
  const ClothState& s, BlockStencilMatrix& hessian, HessianForm form) const
{
  const ClothGrid& g = s.grid;
  const int nx = g.nx, ny = g.ny;
  const double h = VelocityTime;
  const bool exact = form == HessianForm::Exact;
  const bool self = Model.contact.selfCollision && Self.stiffness.size() == s.size();
  const bool stiffnessDamping = DampingScale > 0.0;
  hessian.shape(Grid, crossStencil());
  parallelFor(0, ny, [&](long long rowIndex) {
    const int i = static_cast<int>(rowIndex);
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      const long long node = Grid.index(i, j);
      HessianRow row(g, Fixed, i, j);
      if (Fixed[p])
      {
        row.centre() = Block3::Identity();
        row.store(hessian, node);
        continue;
      }
      row.centre() +=
        (s.mass[p] / InertiaScale + (AirCoefficient[p] + Model.viscousDamping * s.mass[p]) / h) * Block3::Identity();
      auto segment = [&](std::size_t owner, int k, int di, int dj) {
        const std::size_t side = static_cast<std::size_t>(k);
        addSegmentBlocks(row, Segments[owner][side], DampingDirection[owner][side], DampingCoefficient[owner][side],
          h, exact, di, dj);
      };
      if (j + 1 < nx)
      {
        segment(p, 0, 0, 1);
      }
      if (i + 1 < ny)
      {
        segment(p, 1, 1, 0);
      }
      if (j > 0)
      {
        segment(p - 1, 0, 0, -1);
      }
      if (i > 0)
      {
        segment(p - static_cast<std::size_t>(nx), 1, -1, 0);
      }
      addCentreTermBlocks(row, Terms, SheetNormal, exact);
      addCellBlocks(row, Cells, exact);
      // R'' n n^T of the touching pairs and of the obstacles on the particle's
      // own block.
      if (self)
      {
        addSymmetric(row.centre(), Self.stiffness[p]);
      }
      addSymmetric(row.centre(), ObstacleStiffness[p]);
      if (stiffnessDamping)
      {
        for (int k = StencilCentre; k < StencilSize; ++k)
        {
          row.block[k] += DampingScale * DampingBlocks[p * StencilSize + static_cast<std::size_t>(k)];
        }
      }
      row.store(hessian, node);
    }
  });
}

} // namespace cloth
