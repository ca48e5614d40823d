// The checks of an accepted material.
#include "MaterialChecks.h"

#include <cmath>
#include <stdexcept>

namespace cloth
{
namespace fuzz
{

void requireValidMaterial(const Material& m)
{
  require(!m.name.empty() && !m.source.empty(), "accepted a material without a name or a source");
  const double quantities[] = { m.arealDensity, m.bendingRigidityWarp, m.bendingRigidityWeft,
    m.bendingHysteresisWarp, m.bendingHysteresisWeft, m.shearRigidityWarp, m.shearRigidityWeft, m.shearHysteresis,
    m.shearHysteresis5, m.c0 };
  for (double q : quantities)
  {
    require(std::isfinite(q) && q >= 0.0, "accepted a material with a quantity that is not finite and >= 0");
  }
  require(m.arealDensity > 0.0, "accepted a material with W = 0");
  ModelParameters model;
  applyMaterial(m, model);
  try
  {
    validate(model);
  }
  catch (const std::invalid_argument& e)
  {
    throw FuzzFailure(std::string("accepted a material the model's validation refuses: ") + e.what());
  }
}

} // namespace fuzz
} // namespace cloth
