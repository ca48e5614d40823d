// The seeded fuzz loop shared by the Fuzz* targets (README, "Sanitizers,
// fuzzing and random parameters"): inputs made one after the other from a seed
// until a time budget is spent, each fed to one reader, which must either give
// a valid result or refuse the input with its documented exception and a
// message; anything else (another exception, a crash, an input running past
// its time bound) stops the run and names the input so that `--replay` gives
// it back.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

namespace cloth
{
namespace fuzz
{

/// What a reader did with an input it handled as documented.
enum class Outcome
{
  Accepted, // a result, and the target's checks found it valid
  Rejected  // the documented exception, with a message
};

/// Thrown by a target when the reader broke its contract on an input.
class FuzzFailure : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct FuzzTarget
{
  const char* name;
  // Input number `index` of a run; the same rng state gives the same input.
  std::function<std::string(std::mt19937_64& rng)> generate;
  // Feeds one input; throws FuzzFailure when the reader broke its contract.
  std::function<Outcome(const std::string& input)> feed;
};

/// Runs `read` and sorts its outcome: Accepted when it returns, Rejected when
/// it throws std::invalid_argument with a non-empty message; FuzzFailure for
/// an empty message (any other exception passes through to the driver).
Outcome acceptedOrRejected(const std::function<void()>& read);

/// Throws FuzzFailure with `what` unless `holds`.
void require(bool holds, const std::string& what);

/// The command line of every target:
///   --seconds S       time budget (default 10)
///   --seed N          first state of the generator (default 1)
///   --input-seconds T time bound of one input (default 2)
///   --replay K        only input K of that seed, printed first
/// Prints the inputs tried, accepted and rejected; returns 0, or 1 on the
/// first input that broke the contract (written to <name>-seed<N>-input<K>.txt).
int runFuzzer(int argc, char** argv, const FuzzTarget& target);

} // namespace fuzz
} // namespace cloth
