// The cantilever strip scene (ASTM D1388 / Peirce): a horizontal strip along x
// (the weft), z up, its first two columns pinned, which clamps position and
// slope at the clamp edge (column 1, x = 0); the overhang is (nx - 2) sigma.
// Also Peirce's reading of the droop: the angle theta between the horizontal and
// the chord from the clamp edge to the tip, and the bending length
//   c = l (cos(theta/2) / (8 tan theta))^(1/3),
// which for an elastic strip at rest is (B / W)^(1/3), W = w g.
#pragma once

#include "ClothState.h"
#include "SimulationParameters.h"

namespace cloth
{

/// Builds the strip at rest, flat; validates both parameter sets first.
ClothState makeCantileverStrip(const SceneParameters& scene, const ModelParameters& model);

/// Peirce's angle theta (rad) of a strip made by makeCantileverStrip, averaged
/// over its rows.
double cantileverTipAngle(const ClothState& strip);

/// Peirce's bending length c (m) from the overhang l (m) and the tip angle (rad).
double peirceBendingLength(double overhang, double tipAngle);

/// The bending length an elastic strip should show, (B / (w g))^(1/3), m, with
/// the weft rigidity and |g|.
double expectedBendingLength(const ModelParameters& model);

} // namespace cloth
