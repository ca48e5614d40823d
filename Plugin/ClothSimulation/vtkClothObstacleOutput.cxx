// The scene's obstacles drawn with VTK's own parametric sources.
#include "vtkClothObstacleOutput.h"

#include "vtkAppendPolyData.h"
#include "vtkCylinderSource.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTessellatedBoxSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <algorithm>

namespace cloth
{

namespace
{
// Enough facets that the silhouette looks round next to a fine cloth.
constexpr int RoundResolution = 96;
// Subdivisions of each box face: a few points across a rounded edge of 2 % of
// a tray's width.
constexpr int BoxLevel = 60;

vtkSmartPointer<vtkPolyData> sphereSurface(const ObstacleShape& shape)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(shape.centre.x, shape.centre.y, shape.centre.z);
  sphere->SetRadius(shape.radius);
  sphere->SetThetaResolution(RoundResolution);
  sphere->SetPhiResolution(RoundResolution / 2);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkPolyData> discSurface(const ObstacleShape& shape)
{
  // vtkCylinderSource stands on the y axis, centred on the origin: turned
  // onto z and moved so that its top face is at the disc's top centre.
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetRadius(shape.radius);
  cylinder->SetHeight(shape.height);
  cylinder->SetResolution(RoundResolution);
  cylinder->CappingOn();
  vtkNew<vtkTransform> place;
  place->Translate(shape.centre.x, shape.centre.y, shape.centre.z - 0.5 * shape.height);
  place->RotateX(90.0);
  vtkNew<vtkTransformPolyDataFilter> placed;
  placed->SetInputConnection(cylinder->GetOutputPort());
  placed->SetTransform(place);
  placed->Update();
  return placed->GetOutput();
}

vtkSmartPointer<vtkPolyData> boxSurface(const ObstacleShape& shape)
{
  // A finely tessellated box, each point then moved onto the rounded box: the
  // core box (shrunk by the edge radius) plus the radius along the direction
  // from the core's nearest point. Points on a flat face stay where they are;
  // those within a radius of an edge or a corner land on its rounding, so the
  // cloth drawn wrapping a rim does not look cut by a sharp corner.
  vtkNew<vtkTessellatedBoxSource> box;
  box->SetBounds(shape.box.low.x, shape.box.high.x, shape.box.low.y, shape.box.high.y, shape.box.low.z,
    shape.box.high.z);
  box->SetLevel(BoxLevel);
  box->QuadsOn();
  box->Update();
  vtkSmartPointer<vtkPolyData> surface = box->GetOutput();
  const double r = shape.radius;
  if (r <= 0.0)
  {
    return surface;
  }
  vtkPoints* points = surface->GetPoints();
  const Vec3 low = shape.box.low + Vec3{ r, r, r }, high = shape.box.high - Vec3{ r, r, r };
  for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k)
  {
    double p[3];
    points->GetPoint(k, p);
    const Vec3 q{ p[0], p[1], p[2] };
    const Vec3 core{ std::clamp(q.x, low.x, high.x), std::clamp(q.y, low.y, high.y), std::clamp(q.z, low.z, high.z) };
    const Vec3 out = q - core;
    const double length = norm(out);
    if (length > 0.0)
    {
      const Vec3 onRounding = core + (r / length) * out;
      points->SetPoint(k, onRounding.x, onRounding.y, onRounding.z);
    }
  }
  return surface;
}

vtkSmartPointer<vtkPolyData> surface(const ObstacleShape& shape)
{
  switch (shape.kind)
  {
    case ObstacleShape::Kind::Sphere:
      return sphereSurface(shape);
    case ObstacleShape::Kind::Disc:
      return discSurface(shape);
    case ObstacleShape::Kind::Box:
      return boxSurface(shape);
    case ObstacleShape::Kind::Plane:
    case ObstacleShape::Kind::Mesh:
      break;
  }
  return nullptr;
}
} // namespace

void fillObstacleOutput(const ObstacleSet& obstacles, vtkPolyData* output)
{
  vtkNew<vtkAppendPolyData> all;
  for (std::size_t k = 0; k < obstacles.size(); ++k)
  {
    vtkSmartPointer<vtkPolyData> piece = surface(obstacles[k]->shape());
    if (!piece)
    {
      continue;
    }
    vtkNew<vtkIntArray> index;
    index->SetName("ObstacleIndex");
    index->SetNumberOfTuples(piece->GetNumberOfPoints());
    index->FillValue(static_cast<int>(k));
    piece->GetPointData()->AddArray(index);
    all->AddInputData(piece);
  }
  output->Initialize();
  if (all->GetNumberOfInputConnections(0) == 0)
  {
    return;
  }
  // One kind of cell (triangles) whatever the sources made.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(all->GetOutputPort());
  triangles->Update();
  output->ShallowCopy(triangles->GetOutput());
}

} // namespace cloth
