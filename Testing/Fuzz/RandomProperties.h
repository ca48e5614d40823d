// Random values of every property of the parameter table (ParameterTable.h),
// for the randomized parameter test: each drawn from what its entry declares
// (type, components, panel range, menu) - mostly inside the panel's range, now
// and then its default, and at a per-case rate the extremes that break
// simulators: 0, -0, negative, NaN, +-inf, 1e308, denormals, menus out of
// range, resolutions of 100000 and INT_MAX, missing or wrong material files.
#pragma once

#include "ParameterTable.h"

#include <array>
#include <random>
#include <string>

namespace cloth
{
namespace fuzz
{

struct PropertyValues
{
  // Per ParameterId, its components; integers and menus hold exact ints.
  std::array<std::array<double, 3>, ParameterCount> values{};
  std::string materialFile; // MaterialFile; "" for none
  double extremeRate = 0.0; // the fraction of values drawn from the extremes

  double get(ParameterId id, int component = 0) const
  {
    return values[static_cast<std::size_t>(id)][static_cast<std::size_t>(component)];
  }
};

/// One case. `dataDir` is where the material files it may name are
/// (Data/). Grids are tiny (2 to 9 particles a side) most of the time, so that
/// thousands of cases run in minutes; a huge side comes with a huge other
/// side, so that a grid is either small or beyond any machine's memory (a
/// 100000 x 3 strip fits and would be simulated, for seconds).
PropertyValues randomProperties(std::mt19937_64& rng, const std::string& dataDir);

/// "Scene=6 Resolution=3 3 Spacing=nan ... MaterialFile=''": what a failure
/// prints, with every number exact (%.17g).
std::string describe(const PropertyValues& p);

} // namespace fuzz
} // namespace cloth
