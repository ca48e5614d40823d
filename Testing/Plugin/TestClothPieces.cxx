// vtkClothSimulation's pieces, the requests of a parallel pipeline's ranks made
// here one after another in one process: the pieces together are the cloth
// once (every cell and every particle owned by exactly one piece, ghost cells
// and points marked as ParaView expects), each piece's points and arrays are
// the whole cloth's bit for bit, the field data is whole on every piece, the
// loop and the scene's obstacles come on piece 0 only, an obstacle upstream is
// asked for whole, and a piece at the time already reached takes no step.
// The same through MPI ranks: Testing/Python/TestClothPiecesMPI.py.
#include "vtkClothSimulation.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "PipelineTestSupport.h"

using namespace pipeline_test;

namespace
{

using CellKey = std::vector<vtkIdType>; // a cell's corner ids, sorted

/// Equal bit for bit (so NaN equals the same NaN, and -0 differs from 0).
bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Tuple `i` of `a` against tuple `j` of `b`: equal bit for bit, or as text
/// for the arrays that are not numeric (the Integrator name).
bool sameTuple(vtkAbstractArray* a, vtkIdType i, vtkAbstractArray* b, vtkIdType j)
{
  if (!b || a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  vtkDataArray* da = vtkDataArray::SafeDownCast(a);
  vtkDataArray* db = vtkDataArray::SafeDownCast(b);
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    const vtkIdType ka = i * a->GetNumberOfComponents() + c;
    const vtkIdType kb = j * b->GetNumberOfComponents() + c;
    if (da && db ? !sameBits(da->GetComponent(i, c), db->GetComponent(j, c))
                 : a->GetVariantValue(ka).ToString() != b->GetVariantValue(kb).ToString())
    {
      return false;
    }
  }
  return true;
}

/// The name of the first field array that differs between `piece` and `whole`
/// (or is missing from either); empty when they are the same.
std::string fieldDifference(vtkFieldData* whole, vtkFieldData* piece)
{
  if (whole->GetNumberOfArrays() != piece->GetNumberOfArrays())
  {
    return std::to_string(piece->GetNumberOfArrays()) + " field arrays, the whole cloth has " +
      std::to_string(whole->GetNumberOfArrays());
  }
  for (int k = 0; k < whole->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* a = whole->GetAbstractArray(k);
    vtkAbstractArray* b = piece->GetAbstractArray(a->GetName());
    if (!b || b->GetNumberOfTuples() != a->GetNumberOfTuples())
    {
      return a->GetName();
    }
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    {
      if (!sameTuple(a, t, b, t))
      {
        return a->GetName();
      }
    }
  }
  return {};
}

/// The whole cloth's point `w` against the piece's point `p`: the position and
/// every point array of the whole cloth, bit for bit.
bool samePoint(vtkPolyData* whole, vtkIdType w, vtkPolyData* piece, vtkIdType p)
{
  const double* a = whole->GetPoint(w);
  const double x[3] = { a[0], a[1], a[2] };
  const double* b = piece->GetPoint(p);
  if (!sameBits(x[0], b[0]) || !sameBits(x[1], b[1]) || !sameBits(x[2], b[2]))
  {
    return false;
  }
  vtkPointData* pd = whole->GetPointData();
  for (int k = 0; k < pd->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(k);
    if (!sameTuple(array, w, piece->GetPointData()->GetAbstractArray(array->GetName()), p))
    {
      return false;
    }
  }
  return true;
}

/// The index of the whole cloth's point at the position of the piece's point
/// `p` (the particles of these scenes are at distinct positions), or -1.
vtkIdType findPoint(vtkPolyData* whole, vtkPolyData* piece, vtkIdType p)
{
  const double* b = piece->GetPoint(p);
  const double x[3] = { b[0], b[1], b[2] };
  for (vtkIdType w = 0; w < whole->GetNumberOfPoints(); ++w)
  {
    const double* a = whole->GetPoint(w);
    if (sameBits(a[0], x[0]) && sameBits(a[1], x[1]) && sameBits(a[2], x[2]))
    {
      return w;
    }
  }
  return -1;
}

/// Each cell of `cloth` as its sorted corner ids plus `offset`, with its row of
/// the grid (that of its lowest corner) and its ghost flags.
struct Cell
{
  CellKey corners;
  int row;
  unsigned char ghost;
};
std::vector<Cell> cellsOf(vtkPolyData* cloth, vtkIdType offset, int nx)
{
  std::vector<Cell> cells;
  vtkUnsignedCharArray* ghosts = cloth->GetCellGhostArray();
  auto it = vtk::TakeSmartPointer(cloth->GetPolys()->NewIterator());
  vtkIdType id = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++id)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(count, ids);
    Cell cell{ CellKey(ids, ids + count), 0, ghosts ? ghosts->GetValue(id) : static_cast<unsigned char>(0) };
    for (vtkIdType& c : cell.corners)
    {
      c += offset;
    }
    std::sort(cell.corners.begin(), cell.corners.end());
    cell.row = static_cast<int>(cell.corners.front() / nx);
    cells.push_back(cell);
  }
  return cells;
}

vtkSmartPointer<vtkPolyData> copyOf(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(data);
  return copy;
}

/// Asks `source` at time `t` for the whole cloth, then for each of `pieces`
/// pieces with `ghosts` ghost levels, and checks what the pieces are together.
void checkPieces(vtkClothSimulation* source, double t, int pieces, int ghosts, const std::string& what)
{
  const std::string label = what + ", " + std::to_string(pieces) + " pieces, " + std::to_string(ghosts) + " ghost levels";
  ErrorLog errors(source);
  source->UpdateTimeStep(t, 0, 1, 0);
  const vtkSmartPointer<vtkPolyData> whole = copyOf(source->GetOutput());
  const int nx = source->GetResolution()[0];
  CHECK(whole->GetNumberOfPoints() > 0, label << ": the whole cloth is output");
  CHECK(!whole->GetPointGhostArray() && !whole->GetCellGhostArray(), label << ": the whole cloth has no ghosts");
  const vtkIdType steps = source->GetStepsComputed();

  std::map<CellKey, int> owned; // each cell of the whole cloth: the pieces owning it
  std::map<int, int> wholeCellsPerRow;
  for (const Cell& cell : cellsOf(whole, 0, nx))
  {
    owned[cell.corners] = 0;
    ++wholeCellsPerRow[cell.row];
  }
  std::vector<int> ownedPoints(static_cast<std::size_t>(whole->GetNumberOfPoints()), 0);
  for (int piece = 0; piece < pieces; ++piece)
  {
    const std::string at = label + ", piece " + std::to_string(piece);
    source->UpdateTimeStep(t, piece, pieces, ghosts);
    vtkPolyData* out = source->GetOutput();
    const std::string differs = fieldDifference(whole->GetFieldData(), out->GetFieldData());
    CHECK(differs.empty(), at << ": the field data is the whole cloth's (" << differs << " differs)");
    const vtkIdType n = out->GetNumberOfPoints();
    if (pieces == 1)
    {
      CHECK(n == whole->GetNumberOfPoints() && out->GetNumberOfCells() == whole->GetNumberOfCells() &&
          !out->GetPointGhostArray() && !out->GetCellGhostArray(),
        at << ": one piece is the whole cloth, without ghost arrays");
    }
    else
    {
      // Every piece has them, an empty one too, or appending the pieces drops them.
      CHECK(out->GetPointGhostArray() && out->GetCellGhostArray(), at << ": ghost arrays on every piece");
    }
    if (n == 0)
    {
      CHECK(out->GetNumberOfCells() == 0, at << ": an empty piece has no cells");
      continue;
    }
    // A piece's points are a run of whole rows of the whole cloth's, in order.
    const vtkIdType offset = findPoint(whole, out, 0);
    CHECK(offset >= 0 && offset % nx == 0 && n % nx == 0 && offset + n <= whole->GetNumberOfPoints(),
      at << ": the points are whole rows of the grid (first at " << offset << ", " << n << " points)");
    if (offset < 0 || offset + n > whole->GetNumberOfPoints())
    {
      continue;
    }
    vtkUnsignedCharArray* pointGhosts = out->GetPointGhostArray();
    for (vtkIdType p = 0; p < n; ++p)
    {
      CHECK(samePoint(whole, offset + p, out, p), at << ": point " << p << " is the whole cloth's point " << offset + p);
      if (!pointGhosts || !(pointGhosts->GetValue(p) & vtkDataSetAttributes::DUPLICATEPOINT))
      {
        ++ownedPoints[static_cast<std::size_t>(offset + p)];
      }
    }
    // Its cells: the band of rows it owns and `ghosts` rows more on either side.
    const std::vector<Cell> cells = cellsOf(out, offset, nx);
    int first = 1 << 30, last = -1;
    for (const Cell& cell : cells)
    {
      CHECK(owned.count(cell.corners) == 1, at << ": a cell of the whole cloth");
      if (!(cell.ghost & vtkDataSetAttributes::DUPLICATECELL))
      {
        ++owned[cell.corners];
        first = std::min(first, cell.row);
        last = std::max(last, cell.row);
      }
    }
    CHECK(last >= first, at << ": a piece with points owns cells");
    const int lowest = std::max(first - ghosts, 0);
    const int highest = std::min(last + ghosts, wholeCellsPerRow.rbegin()->first);
    std::size_t expected = 0;
    for (int row = lowest; row <= highest; ++row)
    {
      expected += static_cast<std::size_t>(wholeCellsPerRow[row]);
    }
    CHECK(cells.size() == expected, at << ": the cells of rows " << lowest << " to " << highest << " (" << expected
                                       << "), got " << cells.size());
    for (const Cell& cell : cells)
    {
      const bool inBand = cell.row >= first && cell.row <= last;
      CHECK(inBand == !(cell.ghost & vtkDataSetAttributes::DUPLICATECELL),
        at << ": the cells of row " << cell.row << " are ghosts exactly outside the band " << first << "-" << last);
    }
  }
  for (const auto& cell : owned)
  {
    CHECK(cell.second == 1, label << ": each cell owned by one piece, the cell at " << cell.first.front()
                                  << " by " << cell.second);
  }
  for (std::size_t p = 0; p < ownedPoints.size(); ++p)
  {
    CHECK(ownedPoints[p] == 1, label << ": each particle owned by one piece, particle " << p << " by "
                                     << ownedPoints[p]);
  }
  CHECK(source->GetStepsComputed() == steps, label << ": another piece at the same time takes no step");
  CHECK(errors.size() == 0, label << ": no errors:" << errors.all());
}

/// Asks every output port for piece `piece` of `pieces` at time `t`, as each
/// rank of a parallel pipeline does (each port answers its own request).
void updateAllPorts(vtkClothSimulation* source, double t, int piece, int pieces, int ghosts)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkNew<vtkInformationVector> requests;
  requests->SetNumberOfInformationObjects(source->GetNumberOfOutputPorts());
  for (int port = 0; port < source->GetNumberOfOutputPorts(); ++port)
  {
    vtkInformation* request = requests->GetInformationObject(port);
    request->Set(SDDP::UPDATE_TIME_STEP(), t);
    request->Set(SDDP::UPDATE_PIECE_NUMBER(), piece);
    request->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), pieces);
    request->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts);
  }
  source->Update(0, requests);
}

/// Output port `port`, the scene's obstacles or the loop (one for the whole
/// cloth), is whole on piece 0 and empty on the others.
void checkOnPieceZeroOnly(vtkClothSimulation* source, int port, double t, int pieces, const std::string& what)
{
  const int elements = port == 1 ? vtkDataObject::ROW : vtkDataObject::POINT;
  updateAllPorts(source, t, 0, 1, 0);
  const vtkIdType whole = source->GetOutputDataObject(port)->GetNumberOfElements(elements);
  CHECK(whole > 0, what << ": in the whole output");
  for (int piece = 0; piece < pieces; ++piece)
  {
    updateAllPorts(source, t, piece, pieces, 1);
    const vtkIdType got = source->GetOutputDataObject(port)->GetNumberOfElements(elements);
    CHECK(got == (piece == 0 ? whole : 0), what << " on piece 0 only, piece " << piece << ": " << got);
  }
}

/// A source of `scene` on nx x ny particles, run over `duration` (s).
vtkSmartPointer<vtkClothSimulation> makeSource(int scene, int nx, int ny, double duration, double interval)
{
  auto source = vtkSmartPointer<vtkClothSimulation>::New();
  source->SetScene(scene);
  source->SetResolution(nx, ny);
  source->SetDuration(duration);
  source->SetOutputInterval(interval);
  return source;
}

void testHangingCloth()
{
  auto source = makeSource(vtkClothSimulation::SCENE_HANGING, 7, 9, 0.2, 0.1); // 8 rows of cells
  source->SetMaterial(vtkClothSimulation::MATERIAL_CUSTOM);
  source->SetSpacing(1.0 / 8);
  // 8 rows of cells: bands of 4, of 2 or 3, of 1, and 11 pieces of which some
  // are empty.
  for (int pieces : { 1, 2, 3, 8, 11 })
  {
    for (int ghosts : { 0, 1, 2 })
    {
      checkPieces(source, 0.1, pieces, ghosts, "hanging cloth");
    }
  }
  // Going on in time with a piece request advances the simulation as usual.
  source->UpdateTimeStep(0.2, 1, 2, 1);
  CHECK(field(source, "SimulationTime") == 0.2, "a piece at a later time advances the simulation");
}

void testCusickSpecimen()
{
  // A cut specimen: the particles outside the disc are in the points but in no
  // cell; the support disc (port 2) is one obstacle for the whole cloth.
  auto source = makeSource(vtkClothSimulation::SCENE_CUSICK, 15, 15, 0.04, 0.04);
  checkPieces(source, 0.04, 3, 1, "Cusick specimen");
  checkOnPieceZeroOnly(source, 2, 0.04, 3, "the support disc (port 2)");
}

void testKesLoop()
{
  auto source = makeSource(vtkClothSimulation::SCENE_KES_BENDING_WEFT, 9, 5, 1.0, 0.125);
  checkPieces(source, 0.25, 2, 1, "KES specimen");
  checkOnPieceZeroOnly(source, 1, 0.25, 2, "the loop (port 1)");
}

/// A sheet above a vtkSphereSource on its Obstacles input.
vtkSmartPointer<vtkClothSimulation> sheetOnSphere(vtkSphereSource* sphere)
{
  auto source = makeSource(vtkClothSimulation::SCENE_SHEET, 11, 11, 0.2, 0.1);
  source->SetSpacing(0.04);
  sphere->SetCenter(0.0, 0.0, -0.16);
  sphere->SetRadius(0.15);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(24);
  source->AddInputConnection(0, sphere->GetOutputPort());
  return source;
}

/// Equal point counts and every point array equal, bit for bit.
bool samePoints(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return false;
  }
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    if (!samePoint(a, p, b, p))
    {
      return false;
    }
  }
  return true;
}

void testObstacleInputIsAskedWhole()
{
  // vtkSphereSource makes the piece it is asked for: passed on, the piece
  // request would give each rank part of the sphere to drape over.
  vtkNew<vtkSphereSource> sphere;
  auto source = sheetOnSphere(sphere);
  checkPieces(source, 0.2, 2, 1, "sheet on a sphere source");
  CHECK(field(source, "ContactCount") > 0, "the sheet lies on the sphere");
  vtkInformation* asked = sphere->GetOutputInformation(0);
  CHECK(asked->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) == 1 &&
      asked->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) == 0,
    "the sphere is asked for piece 0 of 1, got "
      << asked->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) << " of "
      << asked->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));

  // Asked for a piece from the start, as each rank is, the source walks to
  // the time in one pass per output time (the obstacle is updated at each):
  // every pass cuts its piece afresh.
  vtkNew<vtkSphereSource> sphere2;
  auto fresh = sheetOnSphere(sphere2);
  fresh->UpdateTimeStep(0.2, 1, 2, 1);
  const vtkSmartPointer<vtkPolyData> first = copyOf(fresh->GetOutput());
  CHECK(first->GetPointGhostArray() && first->GetPointGhostArray()->GetNumberOfTuples() == first->GetNumberOfPoints(),
    "a piece asked for first has one ghost flag per point");
  source->UpdateTimeStep(0.2, 1, 2, 1);
  CHECK(samePoints(first, source->GetOutput()), "and is the piece asked for after the whole cloth");
}

} // namespace

int TestClothPieces(int, char*[])
{
  testHangingCloth();
  testCusickSpecimen();
  testKesLoop();
  testObstacleInputIsAskedWhole();
  std::cout << (failures == 0 ? "all checks passed" : "checks failed: ") << (failures ? std::to_string(failures) : "")
            << "\n";
  return failures == 0 ? 0 : 1;
}

int main(int argc, char* argv[])
{
  return TestClothPieces(argc, argv);
}
