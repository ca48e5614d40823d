// Obstacle input conversion: vtkPolyData surfaces to triangle lists.
#include "vtkClothObstacleInput.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <limits>
#include <stdexcept>

namespace cloth
{

namespace
{
std::string describe(int connection)
{
  return "Obstacles input " + std::to_string(connection);
}

/// The triangles of one polydata, or throws.
ObstacleMesh meshOf(vtkPolyData* poly, int connection)
{
  const vtkIdType polygons = poly->GetNumberOfPolys(), strips = poly->GetNumberOfStrips();
  if (polygons + strips == 0)
  {
    throw std::invalid_argument(describe(connection) + " has no surface: " +
      std::to_string(poly->GetNumberOfLines()) + " lines and " + std::to_string(poly->GetNumberOfVerts()) +
      " vertices but no polygons (an obstacle must be a surface, e.g. a Sphere, a Box or an STL mesh)");
  }
  if (poly->GetNumberOfPoints() > std::numeric_limits<int>::max())
  {
    throw std::invalid_argument(describe(connection) + " has too many points");
  }
  ObstacleMesh mesh;
  mesh.vertices.resize(static_cast<std::size_t>(poly->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p)
  {
    double x[3];
    poly->GetPoint(p, x);
    mesh.vertices[static_cast<std::size_t>(p)] = Vec3{ x[0], x[1], x[2] };
  }
  // VTK's triangulation: ear cutting for polygons (right for concave ones too,
  // where a fan from the first point covers area outside the polygon), strips
  // split with their winding kept. Its output keeps the input's points, so a
  // moving mesh's points still pair up by index.
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(poly);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkNew<vtkIdList> ids;
  auto cells = vtk::TakeSmartPointer(triangulate->GetOutput()->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(ids);
    if (ids->GetNumberOfIds() == 3)
    {
      mesh.triangles.push_back(
        { static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)), static_cast<int>(ids->GetId(2)) });
    }
  }
  return mesh;
}

void addLeaf(vtkDataObject* leaf, int connection, std::vector<ObstacleMesh>& meshes, int& empty)
{
  vtkDataSet* data = vtkDataSet::SafeDownCast(leaf);
  if (data && data->GetNumberOfPoints() == 0)
  {
    ++empty;
    return;
  }
  vtkPolyData* poly = vtkPolyData::SafeDownCast(leaf);
  if (!poly)
  {
    throw std::invalid_argument(describe(connection) + " is a " +
      std::string(leaf ? leaf->GetClassName() : "null data object") +
      ", not a polygonal surface (vtkPolyData): apply Extract Surface to it first");
  }
  meshes.push_back(meshOf(poly, connection));
}
} // namespace

std::vector<ObstacleMesh> obstacleMeshes(vtkDataObject* input, int connection, int& empty)
{
  std::vector<ObstacleMesh> meshes;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    auto it = vtk::TakeSmartPointer(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      addLeaf(it->GetCurrentDataObject(), connection, meshes, empty);
    }
    return meshes;
  }
  if (!input)
  {
    ++empty;
    return meshes;
  }
  addLeaf(input, connection, meshes, empty);
  return meshes;
}

} // namespace cloth
