// The first view of a Cloth Simulation in the ParaView GUI.
#include "pqClothViewBehavior.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "vtkClothSimulation.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMProxy.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"

#include <QPointer>
#include <QTimer>

#include <cstring>

namespace
{
enum Port
{
  ClothPort = 0,
  KesLoopPort = 1,
  ObstaclesPort = 2
};

// From the focal point towards the camera: front right, a little above.
constexpr double ViewDirection[3] = { 0.55, -0.75, 0.45 };
constexpr double ObstacleGrey[3] = { 0.65, 0.65, 0.68 };

bool isCloth(pqDataRepresentation* representation)
{
  pqPipelineSource* source = representation ? representation->getInput() : nullptr;
  return source && source->getProxy() && std::strcmp(source->getProxy()->GetXMLName(), "ClothSimulation") == 0;
}

/// True when nothing but this source is visible in the view: then the camera
/// is the cloth's to set, as ParaView resets it for a first source.
bool onlySourceShown(pqView* view, pqPipelineSource* source)
{
  for (pqRepresentation* other : view->getRepresentations())
  {
    auto data = qobject_cast<pqDataRepresentation*>(other);
    if (data && data->isVisible() && data->getInput() != source)
    {
      return false;
    }
  }
  return true;
}

void lookAtThreeQuarter(pqRenderView* view)
{
  vtkSMProxy* proxy = view->getProxy();
  double focal[3];
  vtkSMPropertyHelper(proxy, "CameraFocalPoint").Get(focal, 3);
  const double position[3] = { focal[0] + ViewDirection[0], focal[1] + ViewDirection[1], focal[2] + ViewDirection[2] };
  const double up[3] = { 0.0, 0.0, 1.0 };
  vtkSMPropertyHelper(proxy, "CameraPosition").Set(position, 3);
  vtkSMPropertyHelper(proxy, "CameraViewUp").Set(up, 3);
  proxy->UpdateVTKObjects();
  view->resetCamera();
}

void growColourMapEveryStep(pqDataRepresentation* representation)
{
  if (vtkSMProxy* lut = representation->getLookupTableProxy())
  {
    vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode")
      .Set(vtkSMTransferFunctionManager::GROW_ON_APPLY_AND_TIMESTEP);
    lut->UpdateVTKObjects();
  }
}

void solidGrey(pqDataRepresentation* representation)
{
  vtkSMProxy* proxy = representation->getProxy();
  vtkSMPropertyHelper(proxy, "ColorArrayName").SetInputArrayToProcess(vtkDataObject::POINT, "");
  vtkSMPropertyHelper(proxy, "DiffuseColor").Set(ObstacleGrey, 3);
  vtkSMPropertyHelper(proxy, "AmbientColor").Set(ObstacleGrey, 3);
  proxy->UpdateVTKObjects();
}

/// A KES scene's loop (port 1), not shown yet: in a Line Chart beside the
/// render view (the chart's own representation is then set up in turn).
void openLoopChart(pqPipelineSource* source, pqRenderView* renderView)
{
  const int scene = vtkSMPropertyHelper(source->getProxy(), "Scene").GetAsInt();
  const bool kes = scene >= vtkClothSimulation::SCENE_KES_BENDING_WEFT && scene <= vtkClothSimulation::SCENE_KES_SHEAR;
  if (!kes || !source->getOutputPort(KesLoopPort)->getViews().isEmpty())
  {
    return;
  }
  pqView* chart = pqApplicationCore::instance()->getObjectBuilder()->createView("XYChartView", source->getServer());
  if (!chart)
  {
    return;
  }
  vtkSMViewProxy* render = renderView->getViewProxy();
  if (vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(render))
  {
    // The render view moves into the split's first half; the chart takes the second.
    const int first = layout->SplitHorizontal(layout->GetViewLocation(render), 0.5);
    layout->AssignView(first + 1, chart->getViewProxy());
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  controller->Show(source->getSourceProxy(), KesLoopPort, chart->getViewProxy());
}

/// The loop's first column, its deformation (curvature or angle), on X.
void plotAgainstDeformation(pqDataRepresentation* representation)
{
  vtkSMProxy* proxy = representation->getProxy();
  vtkPVDataInformation* info = representation->getInputDataInformation();
  vtkPVDataSetAttributesInformation* rows = info ? info->GetAttributeInformation(vtkDataObject::ROW) : nullptr;
  if (!proxy->GetProperty("UseIndexForXAxis") || !rows || rows->GetNumberOfArrays() == 0)
  {
    return;
  }
  vtkSMPropertyHelper(proxy, "UseIndexForXAxis").Set(0);
  vtkSMPropertyHelper(proxy, "XArrayName").Set(rows->GetArrayInformation(0)->GetName());
  proxy->UpdateVTKObjects();
}
} // namespace

pqClothViewBehavior::pqClothViewBehavior(QObject* parent)
  : Superclass(parent)
{
}

pqClothViewBehavior::~pqClothViewBehavior() = default;

void pqClothViewBehavior::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::itemAdded, this, &pqClothViewBehavior::itemAdded);
}

void pqClothViewBehavior::shutdown()
{
  QObject::disconnect(pqApplicationCore::instance()->getServerManagerModel(), nullptr, this, nullptr);
}

void pqClothViewBehavior::itemAdded(pqServerManagerModelItem* item)
{
  // A representation is announced before its input is set and while
  // ParaView is still showing it (its colour map and its camera reset come
  // after): look at it once that is done. A state file being loaded sets
  // these itself, and is left alone.
  auto representation = qobject_cast<pqDataRepresentation*>(item);
  if (!representation || pqApplicationCore::instance()->isLoadingState())
  {
    return;
  }
  QPointer<pqDataRepresentation> guarded(representation);
  QTimer::singleShot(0, this, [this, guarded]() {
    if (guarded && isCloth(guarded))
    {
      this->setUp(guarded);
    }
  });
}

void pqClothViewBehavior::setUp(pqDataRepresentation* representation)
{
  pqView* view = representation->getView();
  pqOutputPort* port = representation->getOutputPortFromInput();
  if (!view || !port)
  {
    return;
  }
  auto renderView = qobject_cast<pqRenderView*>(view);
  switch (port->getPortNumber())
  {
    case ClothPort:
      if (renderView)
      {
        growColourMapEveryStep(representation);
        if (onlySourceShown(renderView, representation->getInput()))
        {
          lookAtThreeQuarter(renderView);
        }
        openLoopChart(representation->getInput(), renderView);
      }
      break;
    case ObstaclesPort:
      if (renderView)
      {
        solidGrey(representation);
      }
      break;
    case KesLoopPort:
      plotAgainstDeformation(representation);
      break;
  }
  view->render();
}
