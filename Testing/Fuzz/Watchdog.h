// A time bound on one piece of work at a time, for the fuzz targets and the
// randomized parameter test: work that runs past it is a hang, and work that
// never returns would never let its caller look at a clock, so a thread of
// its own ends the process.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace cloth
{
namespace fuzz
{

class Watchdog
{
public:
  /// When work started with begin() is still running `seconds` later, calls
  /// `report` (on the watchdog's thread, the work still running, so what it
  /// names is still there) and ends the process with exit status 2.
  Watchdog(double seconds, std::function<void()> report);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  void begin();
  void end();

private:
  void watch();

  using Clock = std::chrono::steady_clock;
  Clock::duration Bound;
  std::function<void()> Report;
  std::mutex Lock;
  std::condition_variable Wake;
  Clock::time_point Start;
  bool Running = false;
  bool Done = false;
  std::thread Thread; // last: it starts once the rest is ready
};

} // namespace fuzz
} // namespace cloth
