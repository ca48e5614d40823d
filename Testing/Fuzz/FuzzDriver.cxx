// The fuzz loop: inputs from (seed, index), the time bound of each kept by a
// watchdog thread, and the input that crashed or hung written to a file.
#include "FuzzDriver.h"

#include "ItemGenerator.h"
#include "Watchdog.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <typeinfo>

#include <fcntl.h>
#include <unistd.h>

#ifdef __SANITIZE_ADDRESS__
#include <sanitizer/common_interface_defs.h>
#endif

namespace cloth
{
namespace fuzz
{

namespace
{

using Clock = std::chrono::steady_clock;

struct Options
{
  double seconds = 10.0;
  std::uint64_t seed = 1;
  double inputSeconds = 2.0;
  long long replay = -1; // the one input to run; -1 for the loop
};

Options parseOptions(int argc, char** argv)
{
  Options o;
  for (int k = 1; k < argc; ++k)
  {
    const std::string flag = argv[k];
    if (k + 1 >= argc)
    {
      throw std::invalid_argument(flag + " needs a value");
    }
    const std::string value = argv[++k];
    if (flag == "--seconds")
    {
      o.seconds = std::stod(value);
    }
    else if (flag == "--seed")
    {
      o.seed = std::stoull(value);
    }
    else if (flag == "--input-seconds")
    {
      o.inputSeconds = std::stod(value);
    }
    else if (flag == "--replay")
    {
      o.replay = std::stoll(value);
    }
    else
    {
      throw std::invalid_argument("unknown option " + flag + " (--seconds, --seed, --input-seconds, --replay)");
    }
  }
  return o;
}

std::string makeInput(const FuzzTarget& target, std::uint64_t seed, long long index)
{
  std::mt19937_64 rng = itemGenerator(seed, index);
  return target.generate(rng);
}

// The input being fed, for the crash and hang reports. The report is built
// beforehand (dying code may not allocate safely); only write() runs then.
struct Current
{
  const std::string* input = nullptr;
  char report[512] = "";
  char path[256] = "";
};
Current current;

void writeCurrentInput()
{
  if (current.input == nullptr)
  {
    return;
  }
  const int file = ::open(current.path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (file >= 0)
  {
    ssize_t written = ::write(file, current.input->data(), current.input->size());
    (void)written;
    ::close(file);
  }
  ssize_t written = ::write(STDERR_FILENO, current.report, std::strlen(current.report));
  (void)written;
}

extern "C" void onDeath()
{
  writeCurrentInput();
}

extern "C" void onSignal(int signal)
{
  writeCurrentInput();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

/// Reports the current input when the process dies: through the sanitizers'
/// death callback in a sanitized build (they catch the signals first), through
/// the signals otherwise.
void reportDeaths()
{
#ifdef __SANITIZE_ADDRESS__
  __sanitizer_set_death_callback(onDeath);
#endif
  for (int signal : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT })
  {
    std::signal(signal, onSignal);
  }
}

void setCurrent(const FuzzTarget& target, const Options& o, long long index, const std::string* input)
{
  current.input = input;
  std::snprintf(current.path, sizeof current.path, "%s-seed%llu-input%lld.txt", target.name,
    static_cast<unsigned long long>(o.seed), index);
  std::snprintf(current.report, sizeof current.report,
    "\n%s: input %lld of seed %llu crashed or ran past %g s; it is in %s, replay: %s --seed %llu --replay %lld\n",
    target.name, index, static_cast<unsigned long long>(o.seed), o.inputSeconds, current.path, target.name,
    static_cast<unsigned long long>(o.seed), index);
}

struct Counts
{
  long long tried = 0, accepted = 0, rejected = 0;
};

/// Feeds one input; false (after reporting it and writing it to its file)
/// when the reader broke its contract.
bool feedOne(const FuzzTarget& target, const Options& o, long long index, const std::string& input, Counts& counts,
  Watchdog& watchdog)
{
  setCurrent(target, o, index, &input);
  watchdog.begin();
  std::string failure;
  try
  {
    (target.feed(input) == Outcome::Accepted ? counts.accepted : counts.rejected) += 1;
  }
  catch (const FuzzFailure& e)
  {
    failure = e.what();
  }
  catch (const std::exception& e)
  {
    failure = std::string("unexpected exception ") + typeid(e).name() + ": " + e.what();
  }
  catch (...)
  {
    failure = "an exception that is not a std::exception";
  }
  watchdog.end();
  ++counts.tried;
  if (!failure.empty())
  {
    std::ofstream(current.path, std::ios::binary) << input;
    std::cerr << target.name << ": input " << index << " of seed " << o.seed << ": " << failure << "\n  it is in "
              << current.path << "; replay: " << target.name << " --seed " << o.seed << " --replay " << index
              << "\n";
  }
  setCurrent(target, o, index, nullptr);
  return failure.empty();
}

} // namespace

Outcome acceptedOrRejected(const std::function<void()>& read)
{
  try
  {
    read();
  }
  catch (const std::invalid_argument& e)
  {
    require(std::strlen(e.what()) > 0, "std::invalid_argument with an empty message");
    return Outcome::Rejected;
  }
  return Outcome::Accepted;
}

void require(bool holds, const std::string& what)
{
  if (!holds)
  {
    throw FuzzFailure(what);
  }
}

int runFuzzer(int argc, char** argv, const FuzzTarget& target)
{
  Options o;
  try
  {
    o = parseOptions(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << target.name << ": " << e.what() << "\n";
    return 2;
  }
  reportDeaths();
  Watchdog watchdog(o.inputSeconds, writeCurrentInput);
  Counts counts;
  bool ok = true;
  if (o.replay >= 0)
  {
    const std::string input = makeInput(target, o.seed, o.replay);
    std::cout << input << "\n---\n";
    ok = feedOne(target, o, o.replay, input, counts, watchdog);
  }
  else
  {
    const Clock::time_point end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds));
    for (long long index = 0; ok && Clock::now() < end; ++index)
    {
      ok = feedOne(target, o, index, makeInput(target, o.seed, index), counts, watchdog);
    }
  }
  std::cout << target.name << ": seed " << o.seed << ", " << counts.tried << " inputs tried, " << counts.accepted
            << " accepted, " << counts.rejected << " rejected" << (ok ? "" : ", FAILED") << "\n";
  return ok ? 0 : 1;
}

} // namespace fuzz
} // namespace cloth
