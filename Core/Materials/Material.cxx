// Material files: parsing with line-accurate errors, KES -> SI conversion.
#include "Material.h"

#include "KesUnits.h"
#include "TextParsing.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace cloth
{

namespace
{

/// A numeric key: its accepted units, each with the factor to SI.
struct Quantity
{
  double* target;
  std::map<std::string, double> units;
  bool required;
};

/// The numeric keys of a material file, each writing into m.
std::map<std::string, Quantity> numericKeys(Material& m)
{
  // FAST reports B in uN*m and G in N/m, per radian of shear.
  const std::map<std::string, double> bending = { { "gf*cm^2/cm", kes::bendingRigidity(1.0) }, { "N*m", 1.0 },
    { "uN*m", 1e-6 } };
  const std::map<std::string, double> moment = { { "gf*cm/cm", kes::bendingMoment(1.0) }, { "N", 1.0 } };
  const std::map<std::string, double> shear = { { "gf/cm/deg", kes::shearRigidity(1.0) }, { "N/m/rad", 1.0 },
    { "N/m", 1.0 } };
  const std::map<std::string, double> force = { { "gf/cm", kes::forcePerLength(1.0) }, { "N/m", 1.0 } };
  return {
    { "W", { &m.arealDensity, { { "mg/cm^2", kes::arealWeight(1.0) }, { "g/m^2", 1e-3 }, { "kg/m^2", 1.0 } }, true } },
    { "B_warp", { &m.bendingRigidityWarp, bending, true } },
    { "B_weft", { &m.bendingRigidityWeft, bending, true } },
    { "2HB_warp", { &m.bendingHysteresisWarp, moment, false } },
    { "2HB_weft", { &m.bendingHysteresisWeft, moment, false } },
    { "G_warp", { &m.shearRigidityWarp, shear, true } },
    { "G_weft", { &m.shearRigidityWeft, shear, true } },
    { "2HG", { &m.shearHysteresis, force, false } },
    { "2HG5", { &m.shearHysteresis5, force, false } },
    { "C0", { &m.c0, { { "J", 1.0 } }, false } },
  };
}

/// "amount unit" of key in SI, or throws naming the line (where).
double quantityInSI(const std::string& where, const std::string& key, const std::string& value, const Quantity& q)
{
  std::istringstream parts(value);
  double amount = 0.0;
  std::string unit, extra;
  if (!(parts >> amount) || !(parts >> unit) || (parts >> extra))
  {
    throw std::invalid_argument(where + key + " needs one number and one unit, got '" + value + "'");
  }
  const auto factor = q.units.find(unit);
  if (factor == q.units.end())
  {
    std::string accepted;
    for (const auto& u : q.units)
    {
      accepted += (accepted.empty() ? "" : ", ") + u.first;
    }
    throw std::invalid_argument(where + "unit '" + unit + "' is not a unit of " + key + " (use " + accepted + ")");
  }
  const double si = amount * factor->second;
  // Finite in SI too: 1e308 gf/cm/deg is finite as written and infinite in N/m/rad.
  if (!std::isfinite(amount) || amount < 0.0 || !std::isfinite(si))
  {
    throw std::invalid_argument(where + key + " must be a finite number >= 0, got '" + value + "'");
  }
  // Nor subnormal (1e-321 mg/cm^2): the model refuses what halving or squaring makes 0.
  if (si > 0.0 && si < std::numeric_limits<double>::min())
  {
    throw std::invalid_argument(where + key + " = '" + value + "' is below the smallest normal double in SI units");
  }
  return si;
}

/// Throws for an empty file, a missing required key or a zero weight.
void requireComplete(const std::string& path, std::map<std::string, int>& seen,
  const std::map<std::string, Quantity>& quantities, const Material& m)
{
  if (seen.empty())
  {
    throw std::invalid_argument(path + ": the material file is empty");
  }
  for (const char* key : { "name", "source" })
  {
    if (!seen.count(key))
    {
      throw std::invalid_argument(path + ": missing key '" + key + "'");
    }
  }
  for (const auto& [key, q] : quantities)
  {
    if (q.required && !seen.count(key))
    {
      throw std::invalid_argument(path + ": missing key '" + key + "'");
    }
  }
  if (!(m.arealDensity > 0.0))
  {
    throw std::invalid_argument(path + ":" + std::to_string(seen["W"]) + ": W must be > 0");
  }
}

} // namespace

Material readMaterialFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::invalid_argument(path + ": cannot open the material file");
  }
  return parseMaterial(in, path);
}

Material parseMaterial(std::istream& in, const std::string& path)
{
  Material m;
  std::map<std::string, Quantity> quantities = numericKeys(m);
  std::map<std::string, int> seen; // key -> line it was given on

  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::string content = trim(line.substr(0, line.find('#')));
    if (content.empty())
    {
      continue;
    }
    const std::size_t equals = content.find('=');
    if (equals == std::string::npos)
    {
      throw std::invalid_argument(where + "expected 'key = value unit', got '" + content + "'");
    }
    const std::string key = trim(content.substr(0, equals));
    const std::string value = trim(content.substr(equals + 1));
    if (seen.count(key))
    {
      throw std::invalid_argument(where + key + " is already given on line " + std::to_string(seen[key]));
    }
    seen[key] = number;
    if (key == "name" || key == "source")
    {
      if (value.empty())
      {
        throw std::invalid_argument(where + key + " is empty");
      }
      (key == "name" ? m.name : m.source) = value;
      continue;
    }
    const auto q = quantities.find(key);
    if (q == quantities.end())
    {
      throw std::invalid_argument(where + "unknown key '" + key + "'");
    }
    *q->second.target = quantityInSI(where, key, value, q->second);
  }
  requireComplete(path, seen, quantities, m);
  return m;
}

void applyMaterial(const Material& material, ModelParameters& model)
{
  model.arealDensity = material.arealDensity;
  model.bendingRigidityWarp = material.bendingRigidityWarp;
  model.bendingRigidityWeft = material.bendingRigidityWeft;
  model.bendingHysteresisWarp = material.bendingHysteresisWarp;
  model.bendingHysteresisWeft = material.bendingHysteresisWeft;
  // Halves first: the sum of two values near the largest double overflows.
  model.shearRigidity = 0.5 * material.shearRigidityWarp + 0.5 * material.shearRigidityWeft;
  model.shearHysteresis = material.shearHysteresis;
  if (material.c0 > 0.0)
  {
    model.c0 = material.c0;
  }
}

} // namespace cloth
