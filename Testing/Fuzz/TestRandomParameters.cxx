// Randomized property test of the whole parameter table (issue 16, "Nothing
// lost, nothing crashes"): random combinations of every property
// (RandomProperties.h), turned into Core's parameters as the front ends do
// (FrontEndInputs.h), a Simulation built from them - or the KES instrument for
// the KES scenes - and advanced to its first output time (at most 0.05 s),
// stopped by the progress callback past a time bound. Each case must either
// be refused with std::invalid_argument or cloth::SimulationError whose
// message names a property of the table, or end in a finite state; no other
// exception, no crash, no hang (a case running past the hang bound ends the
// process, naming it).
//
// The progress callback is only called between steps, and one step (its
// Newton iterations or linear solves, and its retries with shorter steps) can
// take seconds on a tiny grid with extreme iteration counts: such cases
// overrun the time bound. They are counted and listed, not failed, until a
// step looks at the callback itself (issue 16: see the test's output for the
// cases).
//
// Environment: CLOTH_RANDOM_PARAMETER_CASES (default 10000),
// CLOTH_RANDOM_PARAMETER_SEED (default 1), CLOTH_RANDOM_CASE_SECONDS (the
// time bound of a case, default 0.05), CLOTH_RANDOM_HANG_SECONDS (the hang
// bound, default 120: seed 1's slowest case, NewtonMaxIterations INT_MAX,
// takes 16 s alone and 31 s beside a build), CLOTH_RANDOM_PARAMETER_CASE (run
// that case alone and print it).
#include "FrontEndInputs.h"
#include "ItemGenerator.h"
#include "KesInstrument.h"
#include "OutputTimes.h"
#include "RandomProperties.h"
#include "Simulation.h"
#include "Watchdog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <typeinfo>

using namespace cloth;

namespace
{

using Clock = std::chrono::steady_clock;

double environmentNumber(const char* name, double fallback)
{
  const char* text = std::getenv(name);
  return text && *text ? std::strtod(text, nullptr) : fallback;
}

/// The earliest property of the table a message names as a whole word; ""
/// when it names none.
std::string namedParameter(const std::string& message)
{
  std::size_t earliest = std::string::npos;
  std::string named;
  for (std::size_t k = 0; k < ParameterCount; ++k)
  {
    const std::string name = parameterTable()[k].name;
    for (std::size_t at = message.find(name); at != std::string::npos; at = message.find(name, at + 1))
    {
      auto wordCharacter = [&](std::size_t i) { return std::isalnum(static_cast<unsigned char>(message[i])) != 0; };
      const bool whole = (at == 0 || !wordCharacter(at - 1)) &&
        (at + name.size() == message.size() || !wordCharacter(at + name.size()));
      if (whole && (at < earliest || (at == earliest && name.size() > named.size())))
      {
        earliest = at;
        named = name;
      }
    }
  }
  return named;
}

bool finite(const std::vector<double>& values)
{
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

bool finiteState(const ClothState& s)
{
  return finite(s.x) && finite(s.y) && finite(s.z) && finite(s.vx) && finite(s.vy) && finite(s.vz);
}

struct Tally
{
  long long cases = 0, simulations = 0, kesTests = 0, advanced = 0, stopped = 0, divergedInAdvance = 0;
  long long failures = 0;
  std::map<std::string, long long> refusals; // "<property> (<stage>)" -> cases
  std::multimap<double, long long, std::greater<double>> overruns; // seconds -> case
};

/// One case: its properties, the refusals and failures it records.
class Case
{
public:
  Case(long long index, std::uint64_t seed, double bound, Tally& tally)
    : Index(index), Seed(seed), Bound(bound), Counts(tally)
  {
    std::mt19937_64 rng = fuzz::itemGenerator(seed, index);
    Values = fuzz::randomProperties(rng, CLOTH_DATA_DIR);
  }

  const fuzz::PropertyValues& values() const { return Values; }

  void run()
  {
    ++Counts.cases;
    fuzz::FrontEndInputs inputs;
    if (!refusedAt("properties", [&] { inputs = fuzz::frontEndInputs(Values); }))
    {
      isKesTest(inputs.scene.kind) ? runKesTest(inputs) : runSimulation(inputs);
    }
  }

  /// Records a failure, naming the case so that it can be run alone.
  void fail(const std::string& what)
  {
    ++Counts.failures;
    ADD_FAILURE() << "case " << Index << " (CLOTH_RANDOM_PARAMETER_SEED=" << Seed
                  << " CLOTH_RANDOM_PARAMETER_CASE=" << Index << "): " << what << "\n  " << fuzz::describe(Values);
  }

private:
  /// Runs `stage`; true when it threw one of Core's documented exceptions
  /// (recorded under the property its message names), false when it returned.
  /// Any other exception, or a message that names no property, fails the case.
  template <class Stage>
  bool refusedAt(const char* where, Stage stage)
  {
    try
    {
      stage();
      return false;
    }
    catch (const std::invalid_argument& e)
    {
      refusal(where, "invalid_argument", e.what());
    }
    catch (const SimulationError& e)
    {
      refusal(where, "SimulationError", e.what());
    }
    catch (const std::exception& e)
    {
      fail(std::string(where) + ": unexpected " + typeid(e).name() + ": " + e.what());
    }
    return true;
  }

  void refusal(const char* where, const char* type, const std::string& message)
  {
    const std::string named = namedParameter(message);
    if (named.empty())
    {
      fail(std::string(where) + ": " + type + " naming no property: '" + message + "'");
      return;
    }
    ++Counts.refusals[named + " (" + type + " at " + where + ")"];
  }

  /// The simulation built and advanced to its first output time, capped at
  /// 0.05 s: a few steps.
  void runSimulation(const fuzz::FrontEndInputs& inputs)
  {
    std::unique_ptr<Simulation> sim;
    auto construct = [&] { sim = std::make_unique<Simulation>(inputs.scene, inputs.model, inputs.control); };
    if (refusedAt("construction", construct))
    {
      return;
    }
    ++Counts.simulations;
    expectFinite(sim->state(), "after construction");
    const double target = std::min(nextOutputTime(0.0, inputs.outputInterval), 0.05);
    const Clock::time_point start = Clock::now();
    const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(Bound));
    bool reached = false;
    const bool refused =
      refusedAt("advance", [&] { reached = sim->advanceTo(target, [&](double) { return Clock::now() < deadline; }); });
    recordOverrun(start);
    expectFinite(sim->state(), refused ? "after a refused advance (rolled back)" : "after the advance");
    if (refused)
    {
      ++Counts.divergedInAdvance;
      return;
    }
    ++(reached ? Counts.advanced : Counts.stopped);
    if (reached && sim->state().time != target)
    {
      fail("advanceTo reported reaching " + std::to_string(target) + " s but stopped at " +
        std::to_string(sim->state().time) + " s");
    }
  }

  /// The KES scenes are the instrument's (as in the plugin): built and
  /// taken to the first output time's fraction of the cycle.
  void runKesTest(const fuzz::FrontEndInputs& inputs)
  {
    std::unique_ptr<KesInstrument> test;
    if (refusedAt("construction", [&] {
          validate(inputs.scene);
          test = std::make_unique<KesInstrument>(kesTestKind(inputs.scene.kind), inputs.scene.nx, inputs.scene.ny,
            inputs.model);
        }))
    {
      return;
    }
    ++Counts.kesTests;
    const Clock::time_point start = Clock::now();
    const double fraction = std::min(1.0, inputs.outputInterval / inputs.duration);
    if (!refusedAt("advance", [&] { test->advanceTo(fraction); }))
    {
      ++Counts.advanced;
    }
    recordOverrun(start);
    expectFinite(test->state(), "in the KES test");
    for (const KesLoopPoint& p : test->loop())
    {
      if (!std::isfinite(p.deformation) || !std::isfinite(p.response))
      {
        fail("the KES loop has a point that is not finite");
        return;
      }
    }
  }

  void expectFinite(const ClothState& s, const char* when)
  {
    if (!finiteState(s))
    {
      fail(std::string("a position or velocity is not finite ") + when);
    }
  }

  /// The progress callback stops a run at its first call past the bound
  /// (Simulation::ProgressInterval after a step); a run much later than that
  /// had a step that did not end in time.
  void recordOverrun(Clock::time_point start)
  {
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (seconds > 2.0 * Bound + Simulation::ProgressInterval + 0.1)
    {
      Counts.overruns.emplace(seconds, Index);
    }
  }

  long long Index;
  std::uint64_t Seed;
  double Bound;
  Tally& Counts;
  fuzz::PropertyValues Values;
};

void print(const Tally& t)
{
  std::cout << t.cases << " cases: " << t.simulations << " simulations and " << t.kesTests
            << " KES tests built; " << t.advanced << " advanced to their first output, " << t.stopped
            << " stopped by the time bound, " << t.divergedInAdvance << " refused during the advance; "
            << t.failures << " failures\nrefused, by the property the message names first:\n";
  for (const auto& [kind, count] : t.refusals)
  {
    std::cout << "  " << count << "  " << kind << "\n";
  }
  std::cout << t.overruns.size() << " cases overran their time bound (a step that did not end in time)";
  int listed = 0;
  for (auto it = t.overruns.begin(); it != t.overruns.end() && listed < 10; ++it, ++listed)
  {
    std::cout << (listed == 0 ? "; the longest: " : ", ") << "case " << it->second << " " << it->first << " s";
  }
  std::cout << "\n";
}

} // namespace

TEST(RandomParameters, EveryCombinationIsRefusedByNameOrRunsFinite)
{
  const auto cases = static_cast<long long>(environmentNumber("CLOTH_RANDOM_PARAMETER_CASES", 10000));
  const auto seed = static_cast<std::uint64_t>(environmentNumber("CLOTH_RANDOM_PARAMETER_SEED", 1));
  const double bound = environmentNumber("CLOTH_RANDOM_CASE_SECONDS", 0.05);
  const double hang = environmentNumber("CLOTH_RANDOM_HANG_SECONDS", 120.0);
  const auto only = static_cast<long long>(environmentNumber("CLOTH_RANDOM_PARAMETER_CASE", -1));
  Tally tally;
  const Case* current = nullptr;
  long long currentIndex = 0;
  // A case that does not return is reported with its properties before the
  // process ends.
  fuzz::Watchdog watchdog(hang, [&] {
    std::cerr << "case " << currentIndex << " (CLOTH_RANDOM_PARAMETER_SEED=" << seed
              << ") hangs: it ran past " << hang << " s\n  " << fuzz::describe(current->values()) << "\n";
  });
  for (long long index = only >= 0 ? only : 0; index < (only >= 0 ? only + 1 : cases); ++index)
  {
    Case c(index, seed, bound, tally);
    if (only >= 0)
    {
      std::cout << fuzz::describe(c.values()) << "\n";
    }
    current = &c;
    currentIndex = index;
    watchdog.begin();
    c.run();
    watchdog.end();
  }
  print(tally);
  // The generator must reach every stage, or the test tests little.
  if (only < 0 && cases >= 1000)
  {
    EXPECT_GT(tally.advanced, cases / 10);
    EXPECT_GT(tally.kesTests, 0);
    EXPECT_GT(tally.refusals.size(), 20u);
  }
}
