// RK4 stages: k1 from the given forces, k2 and k3 at the half step, k4 at the
// full step, combined with weights 1, 2, 2, 1 over 6.
#include "RungeKutta4.h"

#include "Parallel.h"

namespace cloth
{

void rungeKutta4Step(ClothState& s, const ForceField& f0, const ModelParameters& model, double h,
  RungeKutta4Workspace& ws, HaloExchange* halo)
{
  const std::size_t n = s.size();
  ClothState& stage = ws.stage;
  if (stage.size() != n || stage.mass.size() != n)
  {
    stage = s;
  }
  else
  {
    // The branches, held over this step (the stage forces only read them).
    stage.weftBranch = s.weftBranch;
    stage.warpBranch = s.warpBranch;
    stage.quadrantBranch = s.quadrantBranch;
  }
  for (auto* sum : { &ws.dx, &ws.dy, &ws.dz, &ws.dvx, &ws.dvy, &ws.dvz })
  {
    sum->assign(n, 0.0);
  }

  // Adds weight times the stage derivative (velocity of the stage state,
  // acceleration from its forces) to the sums, and puts the next stage state
  // at x0 + next (stage v), v0 + next (stage a) when next > 0.
  auto accumulate = [&](const ClothState& at, const ForceField& forces, double weight, double next) {
    const long long count = static_cast<long long>(n);
    parallelFor(0, count, [&](long long q) {
      const std::size_t p = static_cast<std::size_t>(q);
      const double free = s.pinned[p] ? 0.0 : 1.0;
      const double inverseMass = free / s.mass[p];
      const double vx = free * at.vx[p], vy = free * at.vy[p], vz = free * at.vz[p];
      const double ax = inverseMass * forces.fx[p], ay = inverseMass * forces.fy[p], az = inverseMass * forces.fz[p];
      ws.dx[p] += weight * vx;
      ws.dy[p] += weight * vy;
      ws.dz[p] += weight * vz;
      ws.dvx[p] += weight * ax;
      ws.dvy[p] += weight * ay;
      ws.dvz[p] += weight * az;
      if (next > 0.0)
      {
        stage.x[p] = s.x[p] + next * vx;
        stage.y[p] = s.y[p] + next * vy;
        stage.z[p] = s.z[p] + next * vz;
        stage.vx[p] = s.vx[p] + next * ax;
        stage.vy[p] = s.vy[p] + next * ay;
        stage.vz[p] = s.vz[p] + next * az;
      }
    }, ParticleGrain);
  };

  // The stage's forces; its halo rows first (the stage states are computed
  // per particle, wrong in the halo).
  auto stageForces = [&]() {
    if (halo)
    {
      halo->exchangeMotion(stage);
    }
    computeForces(stage, model, h, ws.forces);
  };
  accumulate(s, f0, 1.0, 0.5 * h);
  stageForces();
  accumulate(stage, ws.forces, 2.0, 0.5 * h);
  stageForces();
  accumulate(stage, ws.forces, 2.0, h);
  stageForces();
  accumulate(stage, ws.forces, 1.0, 0.0);

  const double sixth = h / 6.0;
  const long long count = static_cast<long long>(n);
  parallelFor(0, count, [&](long long q) {
    const std::size_t p = static_cast<std::size_t>(q);
    s.x[p] += sixth * ws.dx[p];
    s.y[p] += sixth * ws.dy[p];
    s.z[p] += sixth * ws.dz[p];
    const double free = s.pinned[p] ? 0.0 : 1.0;
    s.vx[p] = free * (s.vx[p] + sixth * ws.dvx[p]);
    s.vy[p] = free * (s.vy[p] + sixth * ws.dvy[p]);
    s.vz[p] = free * (s.vz[p] + sixth * ws.dvz[p]);
  }, ParticleGrain);
}

} // namespace cloth
