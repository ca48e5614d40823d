// Simulation::save and restore (Simulation.h): what one step hands the next,
// array by array. The forces at the current state are saved rather than
// evaluated again on restore: leapfrog's were evaluated at the predicted
// velocities, not at the state's, and the hysteresis branches have already
// moved to the current curvatures, so an evaluation after the restore would
// not be the one the saved run made.
#include "Simulation.h"

#include <cmath>
#include <string>

namespace cloth
{

namespace
{
/// Puts each field it is shown into the archive...
struct Saving
{
  BinaryArchive& archive;
  template <class T>
  void array(const char* name, const std::vector<T>& values) { archive.put(name, values); }
  template <class T>
  void value(const char* name, const T& v) { archive.putValue(name, v); }
};

/// ... or gets it back from it: the field lists below name each field once
/// for both.
struct Restoring
{
  const BinaryArchive& archive;
  template <class T>
  void array(const char* name, std::vector<T>& values) { archive.get(name, values); }
  template <class T>
  void value(const char* name, T& v) { archive.getValue(name, v); }
};

template <class Visit, class State>
void stateFields(Visit&& visit, State& s)
{
  visit.value("state.grid", s.grid);
  visit.array("state.x", s.x);
  visit.array("state.y", s.y);
  visit.array("state.z", s.z);
  visit.array("state.vx", s.vx);
  visit.array("state.vy", s.vy);
  visit.array("state.vz", s.vz);
  visit.array("state.mass", s.mass);
  visit.array("state.pinned", s.pinned);
  visit.array("state.present", s.present);
  visit.array("state.weftBranch", s.weftBranch);
  visit.array("state.warpBranch", s.warpBranch);
  visit.array("state.weftCurvatureSeen", s.weftCurvatureSeen);
  visit.array("state.warpCurvatureSeen", s.warpCurvatureSeen);
  visit.array("state.quadrantBranch", s.quadrantBranch);
  visit.array("state.quadrantAngleSeen", s.quadrantAngleSeen);
  visit.value("state.time", s.time);
  visit.value("state.stepCount", s.stepCount);
  visit.value("state.lastTimeStep", s.lastTimeStep);
}

/// The forces at the current state and what the next step reads of the
/// assembly's workspace (the segments' and centres' terms: the semi-implicit
/// Jacobian; the self-collision pairs: the friction and the Jacobian). The
/// search's boxes and hash are rebuilt by every evaluation and are not kept.
template <class Visit, class Forces>
void forceFields(Visit&& visit, Forces& f)
{
  visit.array("forces.fx", f.fx);
  visit.array("forces.fy", f.fy);
  visit.array("forces.fz", f.fz);
  visit.array("forces.strain", f.strain);
  visit.array("forces.shearAngle", f.shearAngle);
  visit.array("forces.weftCurvature", f.weftCurvature);
  visit.array("forces.warpCurvature", f.warpCurvature);
  visit.array("forces.sheetNormal", f.sheetNormal);
  visit.array("forces.segments", f.segments);
  visit.array("forces.inverseMass", f.inverseMass);
  visit.array("forces.rootInverseMass", f.rootInverseMass);
  visit.array("forces.centreTerms", f.centreTerms);
  visit.array("self.touching", f.self.touching);
  visit.array("self.stiffness", f.self.stiffness);
  visit.array("self.count", f.self.count);
  visit.value("self.pairs", f.self.pairs);
  visit.value("self.closest", f.self.closest);
}

template <class Visit, class Contacts>
void contactFields(Visit&& visit, Contacts& c)
{
  visit.array("contacts.contact", c.contact);
  visit.value("contacts.contacts", c.contacts);
}

/// The restored arrays fit the grid this simulation was built for, and the
/// state is finite: a checkpoint edited or damaged in a way its checksum
/// missed still cannot start a run from garbage.
void checkRestored(const ClothState& restored, const ClothGrid& built, const ForceField& forces)
{
  const ClothGrid& g = restored.grid;
  if (g.nx != built.nx || g.ny != built.ny || g.spacing != built.spacing)
  {
    throw ArchiveError("the checkpoint is of a " + std::to_string(g.nx) + " x " + std::to_string(g.ny) +
      " grid of spacing " + std::to_string(g.spacing) + " m; this run's is " + std::to_string(built.nx) + " x " +
      std::to_string(built.ny) + " of " + std::to_string(built.spacing) + " m");
  }
  const std::size_t n = g.size();
  const std::vector<const std::vector<double>*> perParticle = { &restored.x, &restored.y, &restored.z,
    &restored.vx, &restored.vy, &restored.vz, &restored.mass, &forces.fx, &forces.fy, &forces.fz };
  for (const std::vector<double>* values : perParticle)
  {
    if (values->size() != n)
    {
      throw ArchiveError("the checkpoint's arrays do not have one value per particle of its grid (corrupt file)");
    }
    for (double v : *values)
    {
      if (!std::isfinite(v))
      {
        throw ArchiveError("the checkpoint holds a NaN or infinite position, velocity, mass or force");
      }
    }
  }
  if (restored.pinned.size() != n || (!restored.present.empty() && restored.present.size() != n) ||
    !std::isfinite(restored.time) || restored.time < 0.0)
  {
    throw ArchiveError("the checkpoint's state does not fit its grid (corrupt file)");
  }
  for (const TouchingPair& t : forces.self.touching)
  {
    for (std::uint32_t v : t.at.vertex)
    {
      if (v >= n || forces.self.count.size() != n)
      {
        throw ArchiveError("the checkpoint's self-collision pairs name particles its grid lacks (corrupt file)");
      }
    }
  }
}
} // namespace

namespace
{
/// A distributed run's state is spread over its ranks: none of them could
/// write (or take back) the whole.
void requireOneProcess(const HaloExchange* halo)
{
  if (halo)
  {
    throw std::invalid_argument("a run whose rows are split across ranks cannot be checkpointed or resumed: "
                                "CheckpointFile and ResumeFrom need a single-process (replicated) run");
  }
}
} // namespace

void Simulation::save(BinaryArchive& archive) const
{
  requireOneProcess(Halo.get());
  archive.putValue("integrator", static_cast<int>(Control.integrator));
  Saving saving{ archive };
  stateFields(saving, State);
  forceFields(saving, Forces);
  saving.value("summary", Summary);
  saving.value("solver", Solver);
  contactFields(saving, Contacts);
  Method->save(archive);
}

void Simulation::restore(const BinaryArchive& archive)
{
  requireOneProcess(Halo.get());
  int integrator = -1;
  archive.getValue("integrator", integrator);
  if (integrator != static_cast<int>(Control.integrator))
  {
    throw ArchiveError(std::string("the checkpoint was written by the ") +
      integratorName(static_cast<Integrator>(integrator)) + " integrator; this run uses " +
      integratorName(Control.integrator));
  }
  // Read into copies, swapped in once all of it has been read and checked.
  ClothState state;
  ForceField forces;
  ForceSummary summary;
  SolverStatistics solver;
  ContactField contacts;
  Restoring restoring{ archive };
  stateFields(restoring, state);
  forceFields(restoring, forces);
  restoring.value("summary", summary);
  restoring.value("solver", solver);
  contactFields(restoring, contacts);
  checkRestored(state, State.grid, forces);
  std::unique_ptr<Stepper> method = makeStepper(Control.integrator);
  method->restore(archive);
  State = std::move(state);
  Forces = std::move(forces);
  Summary = summary;
  Solver = solver;
  Contacts = std::move(contacts);
  Method = std::move(method);
  for (const auto& obstacle : Obstacles)
  {
    obstacle->moveTo(State.time);
  }
}

} // namespace cloth
