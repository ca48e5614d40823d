// Property -> Core parameter conversion for vtkClothSimulation.
#include "vtkClothSimulationParameters.h"

#include "Material.h"
#include "MaterialPresets.h"
#include "vtkClothSimulation.h"

#include <stdexcept>
#include <string>

namespace cloth
{

SceneParameters sceneParameters(vtkClothSimulation* source)
{
  SceneParameters scene;
  scene.kind = static_cast<SceneKind>(source->GetScene());
  scene.nx = source->GetResolution()[0];
  scene.ny = source->GetResolution()[1];
  scene.spacing = source->GetSpacing();
  scene.pinning = static_cast<Pinning>(source->GetPinning());
  return scene;
}

ModelParameters modelParameters(vtkClothSimulation* source)
{
  ModelParameters model;
  model.arealDensity = source->GetArealDensity();
  model.c0 = source->GetC0();
  model.stretchDamping = source->GetStretchDamping();
  const double* g = source->GetGravity();
  model.gravity = Vec3{ g[0], g[1], g[2] };
  model.bendingRigidityWeft = source->GetBendingRigidity()[0];
  model.bendingRigidityWarp = source->GetBendingRigidity()[1];
  model.bendingHysteresisWeft = source->GetBendingHysteresis()[0];
  model.bendingHysteresisWarp = source->GetBendingHysteresis()[1];
  model.shearRigidity = source->GetShearRigidity();
  model.shearHysteresis = source->GetShearHysteresis();
  model.viscousDamping = source->GetViscousDamping();
  model.c3 = source->GetC3();
  const double* w = source->GetWind();
  model.wind = Vec3{ w[0], w[1], w[2] };
  const char* file = source->GetMaterialFile();
  if (file && *file)
  {
    try
    {
      applyMaterial(readMaterialFile(file), model);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument(std::string("MaterialFile: ") + e.what());
    }
  }
  else if (source->GetMaterial() != vtkClothSimulation::MATERIAL_CUSTOM)
  {
    // Throws, naming the property, for a value outside the menu.
    applyMaterial(materialPreset(static_cast<MaterialPreset>(source->GetMaterial())), model);
  }
  return model;
}

StepControl stepControl(vtkClothSimulation* source)
{
  StepControl control;
  control.cfl = source->GetCFL();
  control.minStep = source->GetMinTimeStep();
  control.maxStep = source->GetMaxTimeStep();
  return control;
}

} // namespace cloth
