// Forming and solving the linear system of eq. 24, and the update.
#include "SemiImplicitEuler.h"

#include "AdaptiveTimeStep.h"
#include "LayerCrossing.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace cloth
{

namespace
{
/// The largest |strain now - strain at the forces' evaluation| over all
/// segments: how far one step moved the stiff stretch wells.
double largestStrainChange(const ClothState& s, const ForceField& before)
{
  const ClothGrid& g = s.grid;
  const long long n = static_cast<long long>(s.size());
  const std::size_t row = static_cast<std::size_t>(g.nx);
  auto segmentsOf = [&](long long first, long long last) {
    double largest = 0.0;
    for (std::size_t p = static_cast<std::size_t>(first); p < static_cast<std::size_t>(last); ++p)
    {
      const bool ends[2] = { (p % row) + 1 < row && s.linked(p, p + 1), p + row < s.size() && s.linked(p, p + row) };
      const std::size_t to[2] = { p + 1, p + row };
      for (int k = 0; k < 2; ++k)
      {
        if (ends[k])
        {
          const double dx = s.x[to[k]] - s.x[p], dy = s.y[to[k]] - s.y[p], dz = s.z[to[k]] - s.z[p];
          const double strain = (std::sqrt(dx * dx + dy * dy + dz * dz) - g.spacing) / g.spacing;
          largest = std::max(largest, std::abs(strain - before.segments[p].strain[k]));
        }
      }
    }
    return largest;
  };
  return parallelReduce(0, n, ParticleGrain, 0.0, segmentsOf, [](double a, double b) { return std::max(a, b); });
}

/// The matrix M - h dF/dv - h^2 dF/dx into ws.system and the right-hand side
/// h (F0 + h dF/dx v0) into ws.rhs.
void formSystem(const ClothState& s, const ForceField& forces, double h, SemiImplicitWorkspace& ws)
{
  const ForceJacobian& j = ws.jacobian;
  const std::size_t n = s.size();
  const int size = static_cast<int>(3 * n);
  if (ws.system.rows() != size || ws.system.nonZeros() != j.stiffness.nonZeros())
  {
    ws.system = j.stiffness;
  }
  const double* k = j.stiffness.valuePtr();
  const double* d = j.damping.valuePtr();
  double* a = ws.system.valuePtr();
  const long long entries = j.stiffness.nonZeros();
  const double h2 = h * h;
  parallelFor(0, entries, [&](long long e) {
    a[e] = -h * d[e] - h2 * k[e];
  }, ParticleGrain);

  // h dF/dx v0, then the right-hand side h (F0 + h dF/dx v0).
  Eigen::VectorXd v0(size);
  for (std::size_t p = 0; p < n; ++p)
  {
    v0[3 * p] = s.vx[p];
    v0[3 * p + 1] = s.vy[p];
    v0[3 * p + 2] = s.vz[p];
  }
  ws.rhs = (h * h) * (j.stiffness * v0);
  for (std::size_t p = 0; p < n; ++p)
  {
    ws.rhs[3 * p] += h * forces.fx[p];
    ws.rhs[3 * p + 1] += h * forces.fy[p];
    ws.rhs[3 * p + 2] += h * forces.fz[p];
    for (int c = 0; c < 3; ++c)
    {
      a[j.entry(p, StencilCentre, c, c)] += s.mass[p];
    }
  }
}

/// Baraff and Witkin's filter: a pinned particle's row and column become the
/// identity's, its right-hand side 0.
void filterPinned(const ClothState& s, SemiImplicitWorkspace& ws)
{
  const ForceJacobian& j = ws.jacobian;
  double* a = ws.system.valuePtr();
  const std::size_t n = s.size();
  for (std::size_t p = 0; p < n; ++p)
  {
    if (!s.pinned[p])
    {
      continue;
    }
    const int i = static_cast<int>(p / static_cast<std::size_t>(s.grid.nx));
    const int jj = static_cast<int>(p % static_cast<std::size_t>(s.grid.nx));
    for (int st = 0; st < StencilSize; ++st)
    {
      if (j.slot[StencilSize * p + static_cast<std::size_t>(st)] < 0)
      {
        continue;
      }
      // The neighbour q at this offset, and p seen from q (the mirrored offset).
      const std::size_t q = s.grid.index(i + StencilOffsets[st][0], jj + StencilOffsets[st][1]);
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          a[j.entry(p, st, r, c)] = 0.0;
          a[j.entry(q, StencilSize - 1 - st, c, r)] = 0.0;
        }
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      a[j.entry(p, StencilCentre, c, c)] = 1.0;
      ws.rhs[static_cast<Eigen::Index>(3 * p) + c] = 0.0;
    }
  }
}

/// The solve's first guess into ws.dv: the last accepted step's velocity
/// change scaled to this step (the acceleration changes little from one step
/// to the next), else 0.
void firstGuess(const ClothState& s, double h, SemiImplicitWorkspace& ws)
{
  const std::size_t n = s.size();
  const Eigen::Index size = static_cast<Eigen::Index>(3 * n);
  if (ws.lastDv.size() == size && ws.lastStep > 0.0)
  {
    ws.dv = (h / ws.lastStep) * ws.lastDv;
    for (std::size_t p = 0; p < n; ++p)
    {
      if (s.pinned[p])
      {
        ws.dv.segment<3>(static_cast<Eigen::Index>(3 * p)).setZero();
      }
    }
  }
  else
  {
    ws.dv = Eigen::VectorXd::Zero(size);
  }
}
/// The strain change of the step as the contacts that follow it will leave
/// it: the obstacle projection puts a particle that went in back at the
/// surface while its neighbour past the rim keeps falling, which the step's
/// own positions do not show. A 40 ms step from rest moves the cloth h^2 g =
/// 16 mm, and the projection alone stretched a table's rim segments to strain
/// 0.63 (Custom fabric, 65 x 65): checked on a preview of the contacts, such
/// a step is retried shorter instead.
double strainChangeAfterContacts(const StepContext& c, double h, SemiImplicitWorkspace& ws)
{
  const double own = largestStrainChange(c.state, c.forces);
  if (c.obstacles.empty())
  {
    return own;
  }
  ws.contactPreview = c.state;
  resolveObstacleContacts(ws.contactPreview, c.obstacles, c.model.contact, h, ws.previewContacts);
  return std::max(own, largestStrainChange(ws.contactPreview, c.forces));
}
} // namespace

SolveReport solveVelocityChange(const ClothState& s, const ForceField& forces, double h,
  const StepControl& control, SemiImplicitWorkspace& ws)
{
  formSystem(s, forces, h, ws);
  filterPinned(s, ws);
  firstGuess(s, h, ws);
  return solveLinearSystem(
    control.solver, ws.system, ws.rhs, ws.dv, control.solverTolerance, control.solverMaxIterations);
}

void applyVelocityChange(ClothState& s, const Eigen::VectorXd& dv, double h)
{
  const long long n = static_cast<long long>(s.size());
  parallelFor(0, n, [&](long long p) {
    if (s.pinned[static_cast<std::size_t>(p)])
    {
      return;
    }
    const std::size_t q = static_cast<std::size_t>(p);
    s.vx[q] += dv[3 * p];
    s.vy[q] += dv[3 * p + 1];
    s.vz[q] += dv[3 * p + 2];
    s.x[q] += h * s.vx[q];
    s.y[q] += h * s.vy[q];
    s.z[q] += h * s.vz[q];
  }, ParticleGrain);
}

StepResult SemiImplicitStepper::advance(StepContext& c, double target)
{
  ClothState& s = c.state;
  const double remaining = target - s.time;
  double proposal = firstTry(c.control);
  assembleForceJacobian(s, c.model, c.forces, JacobianForm::Definite, Implicit.jacobian);
  const std::vector<double> x0 = s.x, y0 = s.y, z0 = s.z;
  const std::vector<double> vx0 = s.vx, vy0 = s.vy, vz0 = s.vz;

  for (;;)
  {
    const double h = landingTimeStep(proposal, remaining, c.control);
    const SolveReport solve = solveVelocityChange(s, c.forces, h, c.control, Implicit);
    double strainChange = 0.0;
    double layerFraction = 1.0;
    if (solve.converged)
    {
      applyVelocityChange(s, Implicit.dv, h);
      strainChange = strainChangeAfterContacts(c, h, Implicit);
      layerFraction = c.model.contact.selfCollision
        ? checkLayerCrossing(s, x0.data(), y0.data(), z0.data(), c.model.contact.thickness, c.forces.self.search)
            .safeFraction
        : 1.0;
      if (strainChange <= c.control.maxStrainChange && layerFraction >= 1.0)
      {
        c.statistics.last = solve;
        Implicit.lastDv = Implicit.dv;
        Implicit.lastStep = h;
        c.statistics.iterations += solve.iterations;
        s.time = (h >= remaining) ? target : s.time + h;
        // Grow when the step was easy: the solve well inside its cap and the
        // strain well inside its bound.
        const bool easy = 2 * solve.iterations <= c.control.solverMaxIterations &&
          2.0 * strainChange <= c.control.maxStrainChange;
        ProposedStep = std::min(c.control.maxStep, easy ? c.control.maxGrowth * h : h);
        return { h, ProposedStep, false };
      }
      s.x = x0;
      s.y = y0;
      s.z = z0;
      s.vx = vx0;
      s.vy = vy0;
      s.vz = vz0;
    }
    ++c.statistics.rejectedSteps;
    // Shorter: a quarter on a failed solve, in proportion to the strain bound
    // or to the layers' safe fraction (with a margin) otherwise.
    const double strainShorter =
      strainChange > c.control.maxStrainChange ? 0.8 * c.control.maxStrainChange / strainChange : 1.0;
    const double layerShorter = layerFraction < 1.0 ? 0.8 * layerFraction : 1.0;
    const double shorter = solve.converged ? std::max(0.1, std::min(strainShorter, layerShorter)) : 0.25;
    proposal = shorter * h;
    if (proposal < c.control.minStep || h <= c.control.minStep)
    {
      std::ostringstream msg;
      msg << "the semi-implicit step fell below MinTimeStep " << c.control.minStep << " s at t = " << s.time
          << " s: ";
      if (!solve.converged)
      {
        msg << "the " << linearSolverName(c.control.solver) << " solve did not converge (relative residual "
            << solve.residual << " after " << solve.iterations << " iterations, SolverTolerance "
            << c.control.solverTolerance << "). Raise SolverMaxIterations or SolverTolerance";
      }
      else if (layerFraction < 1.0)
      {
        msg << "a step of " << h << " s would close a gap between two layers of the cloth by more than half ("
            << LayerCrossingAdvice << ")";
      }
      else
      {
        msg << "a step of " << h << " s changes a segment's strain by " << strainChange
            << " (MaxStrainChange " << c.control.maxStrainChange << "). Raise MaxStrainChange or lower C0";
      }
      throw SimulationError(msg.str());
    }
  }
}

void SemiImplicitStepper::save(BinaryArchive& archive) const
{
  ImplicitStepper::save(archive);
  archive.put("semiImplicit.lastDv",
    std::vector<double>(Implicit.lastDv.data(), Implicit.lastDv.data() + Implicit.lastDv.size()));
  archive.putValue("semiImplicit.lastStep", Implicit.lastStep);
}

void SemiImplicitStepper::restore(const BinaryArchive& archive)
{
  ImplicitStepper::restore(archive);
  std::vector<double> lastDv;
  archive.get("semiImplicit.lastDv", lastDv);
  Implicit.lastDv = Eigen::Map<const Eigen::VectorXd>(lastDv.data(), static_cast<Eigen::Index>(lastDv.size()));
  archive.getValue("semiImplicit.lastStep", Implicit.lastStep);
}

} // namespace cloth
