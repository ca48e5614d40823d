// The watchdog's thread: it looks every 50 ms, which is far below any bound
// worth setting and costs nothing measurable.
#include "Watchdog.h"

#include <cstdlib>
#include <utility>

namespace cloth
{
namespace fuzz
{

Watchdog::Watchdog(double seconds, std::function<void()> report)
  : Bound(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)))
  , Report(std::move(report))
  , Thread([this] { watch(); })
{
}

Watchdog::~Watchdog()
{
  {
    std::lock_guard<std::mutex> guard(Lock);
    Done = true;
  }
  Wake.notify_one();
  Thread.join();
}

void Watchdog::begin()
{
  std::lock_guard<std::mutex> guard(Lock);
  Start = Clock::now();
  Running = true;
}

void Watchdog::end()
{
  // Waits while a report is written: the work it names must outlive it.
  std::lock_guard<std::mutex> guard(Lock);
  Running = false;
}

void Watchdog::watch()
{
  std::unique_lock<std::mutex> wait(Lock);
  while (!Wake.wait_for(wait, std::chrono::milliseconds(50), [this] { return Done; }))
  {
    if (Running && Clock::now() - Start > Bound)
    {
      Report();
      std::_Exit(2);
    }
  }
}

} // namespace fuzz
} // namespace cloth
