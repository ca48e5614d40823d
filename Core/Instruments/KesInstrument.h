// The virtual KES bending (KES-FB2) and shear (KES-FB1) tests (sections 3.3 and
// 4.2, Figure 6): a specimen is deformed through the instrument's cycle
// 0 -> +max -> -max -> 0 (2.5 /cm of curvature, 8 degrees of shear), uniformly:
// pure bending puts every weft (or warp) yarn on a circle of curvature K, pure
// shear leans the warp yarns by phi; yarn lengths are kept, so the stretch
// wells carry no load. Along the path the hinges' and quadrants' hysteresis
// branches are advanced as in a simulation, and the specimen's response - the
// moment per unit width for bending, the shear force per unit length for shear
// - is read from the assembled forces by virtual work,
//   response = -sum_p F_p . dx_p/dq / A,
// q the curvature or the shear angle and A the area that carries it. The loop
// is what the instrument plots; readKesLoop takes the standard's figures (B and
// 2HB; G, 2HG and 2HG5) from it.
//
// The test is quasi-static: the deformation is imposed (the instrument's
// clamps), inertia and gravity play no part, so the result does not depend on
// the rate and the cycle is spread over whatever span the front end animates.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"
#include "KesLoopFit.h"
#include "SimulationParameters.h"

#include <vector>

namespace cloth
{

enum class KesTestKind
{
  BendingWeft = 0, // the weft yarns (along x) bent; B_weft, 2HB_weft
  BendingWarp = 1, // the warp yarns (along z) bent; B_warp, 2HB_warp
  Shear = 2        // the weave sheared in its plane; G, 2HG, 2HG5
};

/// The test a KES scene runs (isKesTest(scene) must hold).
inline KesTestKind kesTestKind(SceneKind scene)
{
  return static_cast<KesTestKind>(static_cast<int>(scene) - static_cast<int>(SceneKind::KesBendingWeft));
}

/// The standard's figures from a full cycle, SI (NaN where the loop does not
/// reach the reading points yet). Bending: rigidity B (N m) is the mean slope of
/// the four branch halves between 0.5 and 1.5 /cm (and -0.5 and -1.5), width
/// 2HB (N) the mean loop width at +-1 /cm. Shear: G (N/m per rad) the mean slope
/// between 0.5 and 5 degrees, 2HG the width at +-0.5 degrees, 2HG5 at +-5.
struct KesReading
{
  double rigidity;
  double width;
  double width5; // shear only: 2HG5; NaN for bending
};

class KesInstrument
{
public:
  /// The instrument's largest deformation: 2.5 /cm (KES-FB2) and 8 degrees (FB1).
  static double maxDeformation(KesTestKind kind);
  /// The specimen's length in the deformed direction: 1 cm between the FB2
  /// clamps, 5 cm between the FB1 clamps.
  static double gaugeLength(KesTestKind kind);

  /// An nx x ny specimen (particles along the weft and the warp) spanning the
  /// gauge length in the deformed direction, square cells; the model's fabric
  /// (bending, shear, their loops) is what is measured, its gravity, air and
  /// viscous damping are not part of the test. Throws std::invalid_argument for
  /// a bad model or a specimen with fewer than 3 particles along the bent yarns
  /// (2 for shear).
  KesInstrument(KesTestKind kind, int nx, int ny, const ModelParameters& model);

  /// Moves the specimen on to `fraction` (0..1) of the cycle, recording the loop
  /// at the samples in between (every max / SamplesPerQuarter) and at `fraction`
  /// itself. Earlier fractions are an error: the front end rebuilds instead.
  /// Throws SimulationError (Stepper.h) when the forces at a sample are not
  /// finite (a fabric value too large for their arithmetic).
  void advanceTo(double fraction);

  double fraction() const { return Fraction; }
  /// The deformation q at a fraction of the cycle (1/m or rad).
  double deformationAt(double fraction) const;

  KesTestKind kind() const { return Kind; }
  const ClothState& state() const { return State; }
  const ForceField& forces() const { return Forces; }
  const ForceSummary& summary() const { return Summary; }
  const ModelParameters& model() const { return Model; }
  const std::vector<KesLoopPoint>& loop() const { return Loop; }

  /// Samples of the loop per quarter cycle (0 -> max): 0.025 /cm or 0.08 degree.
  static constexpr int SamplesPerQuarter = 100;

private:
  /// Positions of the specimen at deformation q (1/m or rad) into x, y, z.
  void place(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z, double q) const;
  void sample(double fraction);

  KesTestKind Kind;
  ModelParameters Model;
  ClothState State;
  ForceField Forces;
  ForceSummary Summary;
  double Area = 0.0; // m^2 that carries the moment or the shear force
  double Fraction = 0.0;
  std::vector<KesLoopPoint> Loop;
};

/// The KES reading of a loop (bending or shear as `kind` says); samples need
/// not be regular. A loop given as CSV reads the same way.
KesReading readKesLoop(const std::vector<KesLoopPoint>& loop, KesTestKind kind);

} // namespace cloth
