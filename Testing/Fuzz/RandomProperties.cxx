// Drawing the properties of one case from the parameter table.
#include "RandomProperties.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace cloth
{
namespace fuzz
{

namespace
{

constexpr int IntMax = std::numeric_limits<int>::max();
constexpr int IntMin = std::numeric_limits<int>::min();

double uniform(std::mt19937_64& rng, double low, double high)
{
  return std::uniform_real_distribution<double>(low, high)(rng);
}

bool chance(std::mt19937_64& rng, double p)
{
  return uniform(rng, 0.0, 1.0) < p;
}

template <class T, std::size_t N>
T pickOf(std::mt19937_64& rng, const T (&values)[N])
{
  return values[std::uniform_int_distribution<std::size_t>(0, N - 1)(rng)];
}

/// Inside the panel's range: log-uniform over a range of decades, uniform
/// otherwise; [-30, 30] where the panel has no range (gravity, wind).
double typicalReal(std::mt19937_64& rng, const Parameter& p)
{
  const double low = std::isfinite(p.panelMinimum) ? p.panelMinimum : -30.0;
  const double high = std::isfinite(p.panelMaximum) ? p.panelMaximum : 30.0;
  if (low > 0.0 && high / low >= 100.0)
  {
    return std::exp(uniform(rng, std::log(low), std::log(high)));
  }
  return uniform(rng, low, high);
}

double extremeReal(std::mt19937_64& rng, const Parameter& p)
{
  const double values[] = { 0.0, -0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 1e308, -1e308,
    4.9e-324, 2.2250738585072014e-308, 1e-300, 1e12, 1000.0 * p.panelMaximum, -p.panelMaximum };
  return pickOf(rng, values);
}

double extremeInteger(std::mt19937_64& rng)
{
  const int values[] = { 0, 1, -1, IntMin, IntMax, 100000 };
  return pickOf(rng, values);
}

/// A menu's value: one of its choices, or (extreme) one that is not.
double choice(std::mt19937_64& rng, const Parameter& p, bool extreme)
{
  if (extreme)
  {
    const int values[] = { -1, static_cast<int>(p.choiceCount), 1000, IntMin, IntMax };
    return pickOf(rng, values);
  }
  return p.choices[std::uniform_int_distribution<std::size_t>(0, p.choiceCount - 1)(rng)].value;
}

/// Resolution: tiny mostly, now and then up to 33; an extreme side (0, 1,
/// negative, 100000, INT_MAX) is drawn per case, and a huge one makes the
/// other huge too (see randomProperties).
void resolution(std::mt19937_64& rng, double extremeRate, std::array<double, 3>& sides)
{
  for (int k = 0; k < 2; ++k)
  {
    sides[k] = chance(rng, extremeRate) ? extremeInteger(rng)
                                        : std::uniform_int_distribution<int>(2, chance(rng, 0.05) ? 33 : 9)(rng);
  }
  const bool huge = sides[0] > 1000 || sides[1] > 1000;
  if (huge)
  {
    const int values[] = { 100000, 65536, IntMax };
    for (int k = 0; k < 2; ++k)
    {
      sides[k] = sides[k] > 1000 ? sides[k] : pickOf(rng, values);
    }
  }
}

/// MaterialFile: none mostly; a shipped material or loop, a table that is not
/// a loop, a folder, a file that does not exist.
std::string materialFile(std::mt19937_64& rng, const std::string& dataDir, double extremeRate)
{
  if (!chance(rng, 0.1 + extremeRate))
  {
    return "";
  }
  const std::string files[] = { dataDir + "/materials/wool.kes", dataDir + "/materials/cotton.kes",
    dataDir + "/materials/cotton-bending-loop.csv", dataDir + "/validation/petrak-2021.csv", dataDir,
    dataDir + "/materials/no-such-fabric.kes" };
  return pickOf(rng, files);
}

/// The pairs validation orders (kinetic friction <= static, support disc <
/// specimen, OutputInterval <= Duration, MinTimeStep <= MaxTimeStep), put in
/// order most of the time: drawn independently, half of the cases would be
/// refused for the order of two typical values.
void orderPairs(std::mt19937_64& rng, PropertyValues& p)
{
  auto value = [&](ParameterId id, int c) -> double& {
    return p.values[static_cast<std::size_t>(id)][static_cast<std::size_t>(c)];
  };
  struct Pair
  {
    ParameterId smallId;
    int smallComponent;
    ParameterId largeId;
    int largeComponent;
  };
  const Pair pairs[] = { { ParameterId::Friction, 1, ParameterId::Friction, 0 },
    { ParameterId::CusickSupportDiameter, 0, ParameterId::CusickSpecimenDiameter, 0 },
    { ParameterId::OutputInterval, 0, ParameterId::Duration, 0 },
    { ParameterId::MinTimeStep, 0, ParameterId::MaxTimeStep, 0 } };
  for (const Pair& pair : pairs)
  {
    double& small = value(pair.smallId, pair.smallComponent);
    double& large = value(pair.largeId, pair.largeComponent);
    if (small > large && chance(rng, 0.9))
    {
      std::swap(small, large);
    }
  }
}

} // namespace

PropertyValues randomProperties(std::mt19937_64& rng, const std::string& dataDir)
{
  PropertyValues p;
  // From all typical values (most cases reach the simulation) to many
  // extreme ones (most are refused, each for the first bad value met).
  const double rates[] = { 0.0, 0.0, 0.02, 0.05, 0.1, 0.3 };
  p.extremeRate = pickOf(rng, rates);
  for (std::size_t k = 0; k < ParameterCount; ++k)
  {
    const Parameter& entry = parameterTable()[k];
    std::array<double, 3>& value = p.values[k];
    if (static_cast<ParameterId>(k) == ParameterId::Resolution)
    {
      resolution(rng, p.extremeRate, value);
      continue;
    }
    for (int c = 0; c < entry.components; ++c)
    {
      const bool extreme = chance(rng, p.extremeRate);
      const bool asDefault = !extreme && chance(rng, 0.15);
      switch (entry.type)
      {
        case ParameterType::Real:
          value[c] = asDefault ? entry.defaults[c] : extreme ? extremeReal(rng, entry) : typicalReal(rng, entry);
          break;
        case ParameterType::Integer:
          value[c] = asDefault ? entry.defaults[c]
                               : extreme ? extremeInteger(rng) : std::round(typicalReal(rng, entry));
          break;
        case ParameterType::Choice:
          value[c] = asDefault ? entry.defaults[c] : choice(rng, entry, extreme);
          break;
        case ParameterType::Boolean:
          value[c] = chance(rng, 0.5) ? 1.0 : 0.0;
          break;
        case ParameterType::File:
          if (static_cast<ParameterId>(k) == ParameterId::MaterialFile)
          {
            p.materialFile = materialFile(rng, dataDir, p.extremeRate);
          }
          break;
      }
    }
  }
  orderPairs(rng, p);
  return p;
}

std::string describe(const PropertyValues& p)
{
  std::string text;
  for (std::size_t k = 0; k < ParameterCount; ++k)
  {
    const Parameter& entry = parameterTable()[k];
    text += std::string(k == 0 ? "" : " ") + entry.name + "=";
    if (entry.type == ParameterType::File)
    {
      text += static_cast<ParameterId>(k) == ParameterId::MaterialFile ? "'" + p.materialFile + "'" : "''";
      continue;
    }
    for (int c = 0; c < entry.components; ++c)
    {
      char number[32];
      std::snprintf(number, sizeof number, "%.17g", p.values[k][c]);
      text += std::string(c == 0 ? "" : ",") + number;
    }
  }
  return text;
}

} // namespace fuzz
} // namespace cloth
