// vtkClothSimulation's Obstacles input through the VTK pipeline: a sheet
// dropped on a sphere mesh drapes over it at the thickness; a rising plate
// upstream (a time-aware source) is followed and lifts the cloth; every bad
// obstacle (empty, not a surface, lines only, degenerate, swallowing the cloth)
// gives a clear message and keeps the last good state; a concave polygon is
// triangulated inside its outline.
#include "vtkClothObstacleInput.h"
#include "vtkClothSimulation.h"

#include "Vec3.h" // cloth::Pi

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTrivialProducer.h"

#include "PipelineTestSupport.h"

#include <cmath>
#include <vector>

using namespace pipeline_test;

namespace
{

/// A closed latitude-longitude sphere mesh (quads and pole triangles).
vtkSmartPointer<vtkPolyData> sphereMesh(double cx, double cy, double cz, double radius, int n)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  points->InsertNextPoint(cx, cy, cz + radius); // north pole, 0
  for (int i = 1; i < n; ++i)
  {
    const double theta = cloth::Pi * i / n;
    for (int j = 0; j < 2 * n; ++j)
    {
      const double phi = cloth::Pi * j / n;
      points->InsertNextPoint(cx + radius * std::sin(theta) * std::cos(phi),
        cy + radius * std::sin(theta) * std::sin(phi), cz + radius * std::cos(theta));
    }
  }
  const vtkIdType south = points->InsertNextPoint(cx, cy, cz - radius);
  auto ring = [n](int i, int j) { return static_cast<vtkIdType>(1 + (i - 1) * 2 * n + (j % (2 * n))); };
  for (int j = 0; j < 2 * n; ++j)
  {
    const vtkIdType top[3] = { 0, ring(1, j), ring(1, j + 1) };
    cells->InsertNextCell(3, top);
    const vtkIdType bottom[3] = { south, ring(n - 1, j + 1), ring(n - 1, j) };
    cells->InsertNextCell(3, bottom);
    for (int i = 1; i + 1 < n; ++i)
    {
      const vtkIdType quad[4] = { ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1) };
      cells->InsertNextCell(4, quad);
    }
  }
  mesh->SetPoints(points);
  mesh->SetPolys(cells);
  return mesh;
}

/// A square plate (two triangles, 1 m across) at height z0 + speed t, a
/// time-aware source that records the times it is asked for.
class RisingPlate : public vtkPolyDataAlgorithm
{
public:
  static RisingPlate* New();
  vtkTypeMacro(RisingPlate, vtkPolyDataAlgorithm);
  double Start = -0.02; // m
  double Speed = 0.2;   // m/s
  std::vector<double> Requested;

protected:
  RisingPlate() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    const double range[2] = { 0.0, 10.0 };
    out->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double t = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      : 0.0;
    this->Requested.push_back(t);
    const double z = this->Start + this->Speed * t;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(-0.5, -0.5, z);
    points->InsertNextPoint(0.5, -0.5, z);
    points->InsertNextPoint(0.5, 0.5, z);
    points->InsertNextPoint(-0.5, 0.5, z);
    vtkNew<vtkCellArray> cells;
    const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
    cells->InsertNextCell(3, a);
    cells->InsertNextCell(3, b);
    vtkPolyData* output = vtkPolyData::GetData(info);
    output->SetPoints(points);
    output->SetPolys(cells);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    return 1;
  }
};
vtkStandardNewMacro(RisingPlate);

vtkSmartPointer<vtkClothSimulation> sheet()
{
  auto source = vtkSmartPointer<vtkClothSimulation>::New();
  source->SetScene(vtkClothSimulation::SCENE_SHEET);
  source->SetMaterial(vtkClothSimulation::MATERIAL_CUSTOM); // the fabric these checks are written for
  source->SetResolution(17, 17);
  source->SetSpacing(1.0 / 32); // a 0.5 m sheet
  source->SetViscousDamping(3.0);
  source->SetC3(0.6); // air: without it the free corners whip (see README, Contact)
  source->SetDuration(2.0);
  source->SetOutputInterval(0.1);
  return source;
}

double pointZ(vtkClothSimulation* source, int i, int j)
{
  const int nx = source->GetResolution()[0];
  return source->GetOutput()->GetPoint(static_cast<vtkIdType>(i * nx + j))[2];
}

void testDrapeOverSphereMesh()
{
  auto source = sheet();
  vtkNew<vtkTrivialProducer> ball;
  const double radius = 0.12, centre = -0.13;
  ball->SetOutput(sphereMesh(0.0, 0.0, centre, radius, 24));
  source->AddInputConnection(0, ball->GetOutputPort());
  ErrorLog errors(source);
  const double h = source->GetThickness();
  for (double t : { 0.5, 1.0, 1.5, 2.0 })
  {
    source->UpdateTimeStep(t);
    CHECK(field(source, "MinObstacleDistance") >= 0.9 * h, "no particle deeper than 10 % of the thickness at t = " << t);
  }
  CHECK(errors.size() == 0, "no errors:" << errors.all());
  vtkDataArray* contact = source->GetOutput()->GetPointData()->GetArray("Contact");
  CHECK(contact && contact->GetRange()[1] == 1.0, "Contact marks the particles on the sphere");
  CHECK(source->GetOutput()->GetPointData()->GetArray("ObstacleDistance"), "ObstacleDistance is output");
  CHECK(field(source, "ContactCount") > 20, "the sheet lies on the sphere");
  // The top of the sphere mesh (its pole) carries the centre of the sheet.
  CHECK(std::abs(pointZ(source, 8, 8) - (centre + radius + h)) < 2e-3, "the centre rests a thickness above the pole");
  CHECK(pointZ(source, 0, 0) < centre, "the corners hang below the equator");
}

void testMovingObstacleIsFollowed()
{
  auto source = sheet();
  source->SetGravity(0.0, 0.0, -9.81);
  vtkNew<RisingPlate> plate;
  source->AddInputConnection(0, plate->GetOutputPort());
  ErrorLog errors(source);
  // Jump straight to t = 1: the plate must still be visited at every output time.
  source->UpdateTimeStep(1.0);
  CHECK(errors.size() == 0, "no errors:" << errors.all());
  CHECK(field(source, "SimulationTime") == 1.0, "reached t = 1");
  int visited = 0;
  for (double t : plate->Requested)
  {
    visited += (t > 0.0 && t < 1.0) ? 1 : 0;
  }
  CHECK(visited >= 9, "the obstacle was updated at the output times on the way (" << visited << ")");
  const double plateTop = plate->Start + plate->Speed * 1.0;
  const double h = source->GetThickness();
  for (int i : { 0, 8, 16 })
  {
    CHECK(std::abs(pointZ(source, i, 8) - (plateTop + h)) < 1e-3, "the rising plate carries the sheet, row " << i << ": z " << pointZ(source, i, 8) << " m, plate top " << plateTop << " m");
  }
  CHECK(field(source, "MinObstacleDistance") >= 0.9 * h, "and the sheet is not inside it");
  // An edit upstream restarts the run from t = 0.
  const vtkIdType steps = source->GetStepsComputed();
  plate->Speed = 0.1;
  plate->Modified();
  source->UpdateTimeStep(1.0);
  CHECK(source->GetStepsComputed() > steps, "an edited obstacle re-simulates");
  CHECK(std::abs(pointZ(source, 8, 8) - (plate->Start + 0.1 + h)) < 1e-3, "following the edited motion");
}

void testBadObstacles()
{
  auto source = sheet();
  source->SetDuration(0.2);
  vtkNew<vtkTrivialProducer> input;
  input->SetOutput(sphereMesh(0.0, 0.0, -0.2, 0.1, 12));
  source->AddInputConnection(0, input->GetOutputPort());
  ErrorLog errors(source);
  ErrorLog warnings(source, vtkCommand::WarningEvent);
  source->UpdateTimeStep(0.1);
  CHECK(errors.size() == 0, "the good obstacle runs:" << errors.all());
  const double goodTime = source->GetCachedTime();

  auto expectError = [&](vtkDataObject* data, const char* text, const char* what) {
    input->SetOutput(data);
    source->UpdateTimeStep(0.2);
    CHECK(errors.contains(text), what << ": the error says '" << text << "'");
    CHECK(source->GetCachedTime() == goodTime, what << ": the last good state is kept");
  };
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 3);
  expectError(image, "vtkImageData", "a non-surface dataset");
  vtkNew<vtkPolyData> lines;
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, -0.1);
    points->InsertNextPoint(1, 0, -0.1);
    vtkNew<vtkCellArray> cells;
    const vtkIdType line[2] = { 0, 1 };
    cells->InsertNextCell(2, line);
    lines->SetPoints(points);
    lines->SetLines(cells);
  }
  expectError(lines, "no surface", "lines only");
  vtkNew<vtkPolyData> degenerate;
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, -0.1);
    points->InsertNextPoint(1, 0, -0.1);
    points->InsertNextPoint(2, 0, -0.1);
    vtkNew<vtkCellArray> cells;
    const vtkIdType tri[3] = { 0, 1, 2 };
    cells->InsertNextCell(3, tri);
    degenerate->SetPoints(points);
    degenerate->SetPolys(cells);
  }
  expectError(degenerate, "zero area", "a degenerate triangle mesh");
  expectError(sphereMesh(0.0, 0.0, 0.0, 0.2, 16), "start inside an obstacle", "a cloth starting inside");

  // An empty obstacle is ignored with a warning: the sheet just falls.
  vtkNew<vtkPolyData> empty;
  input->SetOutput(empty);
  source->UpdateTimeStep(0.1);
  CHECK(warnings.contains("empty"), "an empty obstacle is reported");
  CHECK(source->GetCachedTime() == 0.1, "and the simulation runs without it");
  CHECK(pointZ(source, 8, 8) < -0.04, "falling freely");
  // Back to the good obstacle: it runs again.
  input->SetOutput(sphereMesh(0.0, 0.0, -0.2, 0.1, 12));
  source->UpdateTimeStep(0.2);
  CHECK(source->GetCachedTime() == 0.2, "a good obstacle runs again");
}
void testConcavePolygonIsTriangulatedInside()
{
  // An L-shaped hexagon of area 3 listed from (2, 1), a point that does not see
  // the whole outline: a fan from it would cover the notch x > 1, y > 1.
  vtkNew<vtkPolyData> l;
  vtkNew<vtkPoints> points;
  const double outline[6][2] = { { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 }, { 0, 0 }, { 2, 0 } };
  for (const auto& p : outline)
  {
    points->InsertNextPoint(p[0], p[1], 0.0);
  }
  vtkNew<vtkCellArray> cells;
  const vtkIdType polygon[6] = { 0, 1, 2, 3, 4, 5 };
  cells->InsertNextCell(6, polygon);
  l->SetPoints(points);
  l->SetPolys(cells);
  int empty = 0;
  const std::vector<cloth::ObstacleMesh> meshes = cloth::obstacleMeshes(l, 0, empty);
  CHECK(meshes.size() == 1 && meshes[0].triangles.size() == 4, "one mesh of four triangles");
  double area = 0.0;
  for (const auto& t : meshes.empty() ? std::vector<std::array<int, 3>>{} : meshes[0].triangles)
  {
    const cloth::Vec3 a = meshes[0].vertices[t[0]], b = meshes[0].vertices[t[1]], c = meshes[0].vertices[t[2]];
    const double signedArea = 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    CHECK(signedArea > 0.0, "every triangle keeps the polygon's (counter-clockwise) winding");
    area += signedArea;
    const double cx = (a.x + b.x + c.x) / 3.0, cy = (a.y + b.y + c.y) / 3.0;
    CHECK(!(cx > 1.0 && cy > 1.0), "no triangle in the notch (centroid " << cx << ", " << cy << ")");
  }
  CHECK(std::abs(area - 3.0) < 1e-12, "the triangles cover the polygon's area 3, got " << area);
}
} // namespace

int TestClothObstaclePipeline(int, char*[])
{
  testConcavePolygonIsTriangulatedInside();
  testDrapeOverSphereMesh();
  testMovingObstacleIsFollowed();
  testBadObstacles();
  std::cout << (failures == 0 ? "all checks passed" : "checks failed: ") << (failures ? std::to_string(failures) : "")
            << "\n";
  return failures == 0 ? 0 : 1;
}

int main(int argc, char* argv[])
{
  return TestClothObstaclePipeline(argc, argv);
}
