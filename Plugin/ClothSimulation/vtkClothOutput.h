// The outputs of vtkClothSimulation built from ClothCore's results: the cloth as
// a quad mesh with its point arrays and field data, the contact, integrator and
// loop fit reports, the KES test's loop table, and the piece of the cloth one
// rank of a parallel pipeline outputs. Not wrapped: it speaks in Core types.
#ifndef vtkClothOutput_h
#define vtkClothOutput_h

class vtkFieldData;
class vtkPolyData;
class vtkTable;

namespace cloth
{
struct ClothState;
struct ForceField;
struct ForceSummary;
struct ModelParameters;
struct SceneParameters;
struct KesLoopFit;
class KesInstrument;
class Simulation;

/// The cloth as a quad mesh with its per-particle and global results, and the
/// readings of `scene` (a vtkClothSimulation::SceneType) that it has, in
/// place of whatever `output` held.
void fillClothOutput(const ClothState& s, const ForceField& f, const ForceSummary& summary,
  const ModelParameters& model, int scene, vtkPolyData* output);

/// Contacts with the obstacles and with the cloth itself, and the drape test's
/// readings.
void addContactReport(const Simulation& sim, const SceneParameters& scene, vtkPolyData* output);

/// The integrator in use and the implicit steps' solves (zeros for the
/// explicit methods) as field data.
void addIntegratorReport(const Simulation& sim, vtkFieldData* fd);

/// The KES test's loop as a table in KES units (the columns of a loop CSV, so a
/// table saved from ParaView can be read back as a MaterialFile), and its
/// reading and imposed deformation as field data of the specimen.
void fillKesOutput(const KesInstrument& test, vtkPolyData* output, vtkTable* table);

/// The residuals of a .csv MaterialFile's fit as field data.
void addLoopFitReport(const KesLoopFit& fit, vtkFieldData* fd);

/// A piece request of the pipeline: UPDATE_PIECE_NUMBER of
/// UPDATE_NUMBER_OF_PIECES, with UPDATE_NUMBER_OF_GHOST_LEVELS.
struct OutputPiece
{
  int piece = 0;
  int pieces = 1;
  int ghostLevels = 0;
};

/// The rows of grid cells [first, last) that piece `piece` of `pieces` owns
/// on a grid of `ny` rows of particles: the ny - 1 rows of cells in
/// contiguous bands as even as integers allow, in piece order; empty bands
/// (first == last) when there are more pieces than rows of cells.
void cellRowBand(int piece, int pieces, int ny, int& first, int& last);

/// Cuts `output`, the whole cloth on a grid of nx x ny particles as
/// fillClothOutput makes it (one point per particle in grid order, quads
/// only), down to `piece` when the request has more than one: the cells of
/// its band of rows (cellRowBand), ghostLevels rows of cells more on either
/// side marked vtkDataSetAttributes::DUPLICATECELL, and every particle of the
/// rows of points those cells touch (with the unconnected ones of a cut
/// specimen). Each point belongs to the piece whose band holds the row of
/// cells it starts (the last band also holds the top row): elsewhere it is
/// marked DUPLICATEPOINT, so the points no piece marks are every particle
/// exactly once. The field data stays whole. A single piece is left as it is.
void keepGridPiece(vtkPolyData* output, int nx, int ny, const OutputPiece& piece);

} // namespace cloth

#endif
