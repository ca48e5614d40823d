// What an accepted material must be (Material.h), for the fuzz targets of the
// readers that give materials: the material file and the fabric table.
#pragma once

#include "FuzzDriver.h"
#include "Material.h"

namespace cloth
{
namespace fuzz
{

/// Throws FuzzFailure unless the material is what the reader promises: a name
/// and a source, every quantity finite and >= 0 in SI, W > 0, and a model it
/// is applied to passes the simulation's validation (a material the reader
/// accepts must not be refused later).
void requireValidMaterial(const Material& m);

} // namespace fuzz
} // namespace cloth
