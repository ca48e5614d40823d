// Regression image of the default hanging cloth (65 x 65, 1 m x 1 m, default C0,
// the default Implicit Euler (Newton) step)
// after 1 s, coloured by Strain, seen along +y. Compared with
// Testing/Data/Baseline/TestClothSimulationImage.png by vtkRegressionTestImage.
#include "vtkClothSimulation.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

int TestClothSimulationImage(int argc, char* argv[])
{
  vtkNew<vtkClothSimulation> cloth;
  cloth->SetScene(vtkClothSimulation::SCENE_HANGING); // the baseline's scene and fabric
  cloth->SetMaterial(vtkClothSimulation::MATERIAL_CUSTOM);
  cloth->SetDuration(1.0);
  cloth->SetOutputInterval(0.25);
  if (!cloth->UpdateTimeStep(1.0))
  {
    return EXIT_FAILURE;
  }

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cloth->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Strain");
  mapper->SetScalarRange(0.0, 0.08);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.2, 0.2, 0.2);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.45);
  camera->SetPosition(0.0, -3.0, 0.45);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCameraClippingRange();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}

int main(int argc, char* argv[])
{
  return TestClothSimulationImage(argc, argv);
}
