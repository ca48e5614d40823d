// Forming and solving the linear system of eq. 24, and the update.
#include "SemiImplicitEuler.h"

#include "Parallel.h"

#include <algorithm>

namespace cloth
{

SolveReport solveVelocityChange(const ClothState& s, const ForceField& forces, double h,
  const StepControl& control, SemiImplicitWorkspace& ws)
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

  // The filter: a pinned particle's row and column become the identity's.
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

  // Start from the last accepted step's velocity change scaled to this step
  // (the acceleration changes little from one step to the next), else from 0.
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

} // namespace cloth
