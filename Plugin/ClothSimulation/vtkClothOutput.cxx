// vtkClothSimulation's outputs from ClothCore's structure-of-arrays results,
// built one group of arrays at a time, in the order the output has always
// listed them (the order of the arrays in a written .vtp), and the piece of
// the cloth a rank of a parallel pipeline outputs.
#include "vtkClothOutput.h"

#include "CantileverInstrument.h"
#include "CusickInstrument.h"
#include "DrapeScene.h"
#include "FlatnessInstrument.h"
#include "HaloExchange.h"
#include "KesInstrument.h"
#include "KesLoopFit.h"
#include "Parameterization.h"
#include "RowPartition.h"
#include "Simulation.h"
#include "vtkClothFieldNames.h"
#include "vtkClothSimulation.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace cloth
{

namespace
{

void addScalar(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}

/// A two-component array of weft and warp values.
void makeWeftWarp(vtkDoubleArray* a, const char* name)
{
  a->SetName(name);
  a->SetNumberOfComponents(2);
  a->SetComponentName(0, "Weft");
  a->SetComponentName(1, "Warp");
}

/// A weft/warp pair as one two-component field array.
void addPair(vtkFieldData* fd, const char* name, const double value[2])
{
  vtkNew<vtkDoubleArray> a;
  makeWeftWarp(a, name);
  a->SetNumberOfTuples(1);
  a->SetTypedTuple(0, value);
  fd->AddArray(a);
}

/// Interleaves the Core's per-component arrays into the tuples of `a`, which
/// has as many components as there are arrays and as many tuples as each holds.
/// The outputs stay vtkDoubleArray (array of structures): a
/// vtkSOADataArrayTemplate wrapping the components writes the same .vtp bytes,
/// but numpy access (vtk_to_numpy, dataset_adapter) and other GetVoidPointer
/// callers then warn and copy, and vtkDoubleArray::SafeDownCast fails.
void interleave(std::initializer_list<const std::vector<double>*> components, vtkDoubleArray* a)
{
  const std::size_t stride = components.size();
  double* tuples = a->GetPointer(0);
  std::size_t offset = 0;
  for (const std::vector<double>* component : components)
  {
    for (std::size_t p = 0; p < component->size(); ++p)
    {
      tuples[p * stride + offset] = (*component)[p];
    }
    ++offset;
  }
}

vtkSmartPointer<vtkDoubleArray> vectorArray(
  const char* name, const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(x.size()));
  interleave({ &x, &y, &z }, a);
  return a;
}

/// One value a particle, copied from the Core's array.
template <class Array, class Value>
vtkSmartPointer<Array> particleArray(const char* name, const std::vector<Value>& values)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

/// The particles as points and the grid cells whose four corners are present
/// as quads.
void addQuadMesh(const ClothState& s, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(s.size()));
  interleave({ &s.x, &s.y, &s.z }, vtkDoubleArray::FastDownCast(points->GetData()));

  const int nx = s.grid.nx;
  const int ny = s.grid.ny;
  vtkNew<vtkCellArray> quads;
  quads->AllocateExact((nx - 1) * (ny - 1), 4 * (nx - 1) * (ny - 1));
  // A cut specimen has only the cells with all four corners in it.
  forEachCell(s, [&](const std::size_t* corners) {
    const vtkIdType quad[4] = { static_cast<vtkIdType>(corners[0]), static_cast<vtkIdType>(corners[1]),
      static_cast<vtkIdType>(corners[2]), static_cast<vtkIdType>(corners[3]) };
    quads->InsertNextCell(4, quad);
  });
  output->SetPoints(points);
  output->SetPolys(quads);
}

/// Velocity, Force, Strain (the active scalars), Curvature, ShearAngle and
/// Pinned.
void addParticleArrays(const ClothState& s, const ForceField& f, vtkPointData* pd)
{
  pd->AddArray(vectorArray(fields::Velocity, s.vx, s.vy, s.vz));
  pd->AddArray(vectorArray(fields::Force, f.fx, f.fy, f.fz));
  pd->AddArray(particleArray<vtkDoubleArray>(fields::Strain, f.strain));
  pd->SetActiveScalars(fields::Strain);
  vtkNew<vtkDoubleArray> curvature;
  makeWeftWarp(curvature, fields::Curvature);
  curvature->SetNumberOfTuples(static_cast<vtkIdType>(s.size()));
  interleave({ &f.weftCurvature, &f.warpCurvature }, curvature);
  pd->AddArray(curvature);
  pd->AddArray(particleArray<vtkDoubleArray>(fields::ShearAngle, f.shearAngle));
  pd->AddArray(particleArray<vtkUnsignedCharArray>(fields::Pinned, s.pinned));
}

/// The clock and the energies (J) of the state.
void addStepReport(const ClothState& s, const ForceSummary& summary, vtkFieldData* fd)
{
  addScalar(fd, fields::SimulationTime, s.time);
  vtkNew<vtkIdTypeArray> steps;
  steps->SetName(fields::StepCount);
  steps->SetNumberOfTuples(1);
  steps->SetValue(0, static_cast<vtkIdType>(s.stepCount));
  fd->AddArray(steps);
  addScalar(fd, fields::TimeStep, s.lastTimeStep);
  addScalar(fd, fields::KineticEnergy, summary.kineticEnergy);
  addScalar(fd, fields::PotentialEnergy, summary.potentialEnergy());
  addScalar(fd, fields::StretchEnergy, summary.stretchEnergy);
  addScalar(fd, fields::BendingEnergy, summary.bendingEnergy);
  addScalar(fd, fields::ShearEnergy, summary.shearEnergy);
  addScalar(fd, fields::GravityEnergy, summary.gravityEnergy);
  addScalar(fd, fields::MaxStrain, summary.strainMax);
}

/// The fabric in use, in the panel's terms: a preset or a file does not change
/// the fields of the panel, so this is where its values are shown.
void addFabricReport(const ModelParameters& model, vtkFieldData* fd)
{
  const Parameterization fabric = parameterizationOf(model);
  addPair(fd, parameter(ParameterId::kBending).name, fabric.bendingK);
  addPair(fd, parameter(ParameterId::dBending).name, fabric.bendingD);
  addScalar(fd, parameter(ParameterId::kShear).name, fabric.shearK);
  addScalar(fd, parameter(ParameterId::dShear).name, fabric.shearD);
  addScalar(fd, fields::ArealDensityUsed, model.arealDensity);
  addScalar(fd, fields::C0Used, model.c0);
}

/// The wave's flatness and the cantilever's droop.
void addSceneReadings(const ClothState& s, const ModelParameters& model, int scene, vtkFieldData* fd)
{
  if (scene == vtkClothSimulation::SCENE_WAVE)
  {
    addScalar(fd, fields::FlatnessDeviation, flatnessDeviation(s));
  }
  if (scene == vtkClothSimulation::SCENE_CANTILEVER)
  {
    // Peirce's reading of the droop; meaningful once the strip is at rest.
    const double angle = cantileverTipAngle(s);
    addScalar(fd, fields::TipAngle, angle * 180.0 / Pi);
    addScalar(fd, fields::BendingLength, peirceBendingLength((s.grid.nx - 2) * s.grid.spacing, angle));
    addScalar(fd, fields::ExpectedBendingLength, expectedBendingLength(model));
  }
}

/// The smallest of `distance` over the free particles of the cloth (infinity
/// when there are none), m.
double smallestFreeDistance(const ClothState& s, const std::vector<double>& distance)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    if (s.isPresent(p) && !s.pinned[p])
    {
      smallest = std::min(smallest, distance[p]);
    }
  }
  return smallest;
}

} // namespace

void fillClothOutput(const ClothState& s, const ForceField& f, const ForceSummary& summary,
  const ModelParameters& model, int scene, vtkPolyData* output)
{
  // From empty: with obstacles the source fills the same output object in
  // several passes (CONTINUE_EXECUTING), and what one pass added that the next
  // does not replace (a piece's ghost arrays) must not stay behind.
  output->Initialize();
  addQuadMesh(s, output);
  addParticleArrays(s, f, output->GetPointData());
  vtkFieldData* fd = output->GetFieldData();
  addStepReport(s, summary, fd);
  addFabricReport(model, fd);
  addSceneReadings(s, model, scene, fd);
}

void addContactReport(const Simulation& sim, const SceneParameters& scene, vtkPolyData* output, HaloExchange* halo)
{
  const ClothState& s = sim.state();
  const ContactField& contacts = sim.contacts();
  // The contact field is empty until a contact pass has run (none runs without
  // obstacles or self-collision): no particle has touched anything.
  output->GetPointData()->AddArray(contacts.contact.size() == s.size()
      ? particleArray<vtkUnsignedCharArray>(fields::Contact, contacts.contact)
      : particleArray<vtkUnsignedCharArray>(fields::Contact, std::vector<std::uint8_t>(s.size(), 0)));
  vtkFieldData* fd = output->GetFieldData();
  addScalar(fd, fields::ContactCount, contacts.contacts);
  if (!sim.obstacles().empty())
  {
    const std::vector<double> distance = obstacleDistances(s, sim.obstacles());
    output->GetPointData()->AddArray(particleArray<vtkDoubleArray>(fields::ObstacleDistance, distance));
    // A rank's rows with their halo: the halo's particles are others', so
    // the smallest over the ranks is the whole cloth's.
    const double smallest = smallestFreeDistance(s, distance);
    addScalar(fd, fields::MinObstacleDistance, halo ? -halo->maximum(-smallest) : smallest);
  }
  if (sim.model().contact.selfCollision)
  {
    addScalar(fd, fields::SelfContactPairs, sim.forces().self.pairs);
  }
  if (scene.kind == SceneKind::Cusick)
  {
    const DrapeReading drape = measureDrape(s, cusickSupportRadius(scene), cusickSpecimenRadius(scene));
    addScalar(fd, fields::DrapeCoefficient, drape.coefficient);
    addScalar(fd, fields::DrapeNodes, drape.nodes);
    addScalar(fd, fields::ProjectedArea, drape.projectedArea);
    addScalar(fd, fields::DrapeRmsSpeed, overhangRmsSpeed(sim.summary().kineticEnergy, overhangMass(s)));
  }
}

void addDistributionReport(HaloExchange* halo, vtkFieldData* fd)
{
  addScalar(fd, fields::ComputingRanks, halo ? halo->ranks() : 1);
  addScalar(fd, fields::HaloBytesSent, halo ? halo->maximum(static_cast<double>(halo->traffic().bytesSent)) : 0.0);
}

void addIntegratorReport(const Simulation& sim, vtkFieldData* fd)
{
  vtkNew<vtkStringArray> integrator;
  integrator->SetName(fields::Integrator);
  integrator->InsertNextValue(integratorName(sim.stepControl().integrator));
  fd->AddArray(integrator);
  const Simulation::SolverStatistics& solver = sim.solverStatistics();
  addScalar(fd, fields::SolverIterations, solver.last.iterations);
  addScalar(fd, fields::SolverResidual, solver.last.residual);
  addScalar(fd, fields::SolverIterationsTotal, static_cast<double>(solver.iterations));
  addScalar(fd, fields::RejectedSteps, static_cast<double>(solver.rejectedSteps));
  addScalar(fd, fields::NewtonIterations, solver.lastNewtonIterations);
  addScalar(fd, fields::NewtonIterationsTotal, static_cast<double>(solver.newtonIterations));
}

void fillKesOutput(const KesInstrument& test, vtkPolyData* output, vtkTable* table)
{
  const bool bending = test.kind() != KesTestKind::Shear;
  const KesLoopColumns columns = kesLoopColumns(bending);
  const auto& loop = test.loop();
  const vtkIdType n = static_cast<vtkIdType>(loop.size());
  vtkNew<vtkDoubleArray> x, y;
  x->SetName(columns.deformation);
  y->SetName(columns.response);
  vtkNew<vtkStringArray> branch;
  branch->SetName("branch");
  x->SetNumberOfTuples(n);
  y->SetNumberOfTuples(n);
  branch->SetNumberOfValues(n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    x->SetValue(k, loop[k].deformation / columns.deformationUnit);
    y->SetValue(k, loop[k].response / columns.responseUnit);
    branch->SetValue(k, loop[k].loading ? "loading" : "unloading");
  }
  table->AddColumn(x);
  table->AddColumn(y);
  table->AddColumn(branch);

  const KesReading r = readKesLoop(loop, test.kind());
  vtkFieldData* fd = output->GetFieldData();
  addScalar(fd, fields::Deformation, test.deformationAt(test.fraction()) / columns.deformationUnit);
  if (bending)
  {
    addScalar(fd, fields::B, r.rigidity / columns.rigidityUnit);
    addScalar(fd, fields::BendingHysteresisWidth, r.width / columns.responseUnit);
  }
  else
  {
    addScalar(fd, fields::G, r.rigidity / columns.rigidityUnit);
    addScalar(fd, fields::ShearHysteresisWidth, r.width / columns.responseUnit);
    addScalar(fd, fields::ShearHysteresisWidth5, r.width5 / columns.responseUnit);
  }
}

void addMaterialReport(const std::string& source, vtkFieldData* fd)
{
  vtkNew<vtkStringArray> a;
  a->SetName(fields::MaterialUsed);
  a->InsertNextValue(source);
  fd->AddArray(a);
}

void addLoopFitReport(const KesLoopFit& fit, vtkFieldData* fd)
{
  addScalar(fd, fields::LoopFitRmsError, fit.rmsError);
  addScalar(fd, fields::LoopFitMaxError, fit.maxError);
}

namespace
{
/// The rows of points [rowLo, rowHi) of `output` (numbered from firstRow),
/// with every point array, into `piece`; the index of its first point.
vtkIdType copyPointRows(vtkPolyData* output, vtkPolyData* piece, int nx, int rowLo, int rowHi, int firstRow)
{
  // The output's own numbering starts at firstRow.
  const vtkIdType firstPoint = static_cast<vtkIdType>(rowLo - firstRow) * nx;
  const vtkIdType pointCount = static_cast<vtkIdType>(rowHi - rowLo) * nx;
  vtkNew<vtkPoints> points;
  points->SetDataType(output->GetPoints()->GetDataType());
  points->InsertPoints(0, pointCount, firstPoint, output->GetPoints());
  piece->SetPoints(points);
  // Every array, even on an empty piece (with no tuples), so that appending
  // the pieces (vtkAppendPolyData keeps the arrays all inputs have) keeps them.
  vtkPointData* pd = piece->GetPointData();
  pd->CopyAllocate(output->GetPointData(), pointCount);
  if (pointCount > 0)
  {
    pd->CopyData(output->GetPointData(), 0, pointCount, firstPoint);
  }
  return firstPoint;
}

/// The cells of `output` on the rows [cellLo, cellHi), renumbered from
/// firstPoint, with every cell array, into `piece`; those outside the band
/// [first, last) marked as ghosts.
void copyCellRows(vtkPolyData* output, vtkPolyData* piece, int nx, int firstRow, vtkIdType firstPoint, int cellLo,
  int cellHi, int first, int last)
{
  vtkNew<vtkCellArray> polys;
  vtkCellData* cd = piece->GetCellData();
  cd->CopyAllocate(output->GetCellData());
  std::vector<unsigned char> cellGhosts;
  auto cells = vtk::TakeSmartPointer(output->GetPolys()->NewIterator());
  std::vector<vtkIdType> local;
  vtkIdType cellId = 0; // the cloth has polygons only: their index is the cell id
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell(), ++cellId)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCurrentCell(count, ids);
    // A grid cell starts at its lowest-numbered corner, on its lower row.
    const int row = firstRow + static_cast<int>(*std::min_element(ids, ids + count) / nx);
    if (row < cellLo || row >= cellHi)
    {
      continue;
    }
    local.assign(ids, ids + count);
    for (vtkIdType& id : local)
    {
      id -= firstPoint;
    }
    cd->CopyData(output->GetCellData(), cellId, polys->InsertNextCell(count, local.data()));
    cellGhosts.push_back(row < first || row >= last ? vtkDataSetAttributes::DUPLICATECELL : 0);
  }
  piece->SetPolys(polys);
  vtkUnsignedCharArray* cellGhost = piece->AllocateCellGhostArray();
  std::copy(cellGhosts.begin(), cellGhosts.end(), cellGhost->GetPointer(0));
}

/// The points of rows outside [ownLo, ownHi) of the piece's rows [rowLo,
/// rowHi) marked as ghosts: another piece owns them.
void markPointGhosts(vtkPolyData* piece, int nx, int rowLo, int rowHi, int ownLo, int ownHi)
{
  vtkUnsignedCharArray* pointGhost = piece->AllocatePointGhostArray();
  for (int row = rowLo; row < rowHi; ++row)
  {
    const unsigned char flag = row < ownLo || row >= ownHi ? vtkDataSetAttributes::DUPLICATEPOINT : 0;
    for (int j = 0; j < nx; ++j)
    {
      pointGhost->SetValue(static_cast<vtkIdType>(row - rowLo) * nx + j, flag);
    }
  }
}
} // namespace

bool keepGridPiece(vtkPolyData* output, int nx, int ny, const OutputPiece& request, int firstRow)
{
  if (request.pieces <= 1 || !output->GetPoints())
  {
    return true;
  }
  const RowRange band = cellRowBand(request.piece, request.pieces, ny);
  const bool empty = band.empty();
  const int ghosts = std::max(request.ghostLevels, 0);
  // The rows of cells output (the band and its ghosts), and the rows of
  // points they touch; an empty band outputs no ghosts either.
  const int cellLo = empty ? 0 : std::max(band.first - ghosts, 0);
  const int cellHi = empty ? 0 : std::min(band.last + ghosts, ny - 1);
  const int rowLo = empty ? firstRow : cellLo;
  const int rowHi = empty ? firstRow : cellHi + 1;
  const vtkIdType rowsHeld = output->GetNumberOfPoints() / std::max(nx, 1);
  if (rowLo < firstRow || rowHi > firstRow + rowsHeld)
  {
    return false;
  }
  const RowRange own = ownedPointRows(request.piece, request.pieces, ny);

  vtkNew<vtkPolyData> piece;
  piece->GetFieldData()->ShallowCopy(output->GetFieldData());
  const vtkIdType firstPoint = copyPointRows(output, piece, nx, rowLo, rowHi, firstRow);
  copyCellRows(output, piece, nx, firstRow, firstPoint, cellLo, cellHi, band.first, band.last);
  markPointGhosts(piece, nx, rowLo, rowHi, own.first, own.last);
  output->ShallowCopy(piece);
  return true;
}

} // namespace cloth
