// Material menu that fills the fabric fields from the chosen preset.
#include "pqClothMaterialPropertyWidget.h"

#include "Material.h"
#include "MaterialPresets.h"
#include "Parameterization.h"
#include "SimulationParameters.h"

#include "pqApplicationCore.h"
#include "pqProxy.h"
#include "pqServerManagerModel.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QTimer>

#include <stdexcept>

pqClothMaterialPropertyWidget::pqClothMaterialPropertyWidget(
  vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent)
  : Superclass(proxy, parent)
  , Menu(new QComboBox(this))
{
  this->Menu->setObjectName("ComboBox");
  if (auto* domain = property->FindDomain<vtkSMEnumerationDomain>())
  {
    for (unsigned int k = 0; k < domain->GetNumberOfEntries(); ++k)
    {
      this->Menu->addItem(domain->GetEntryText(k), domain->GetEntryValue(k));
    }
  }
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(this->Menu);

  QObject::connect(this->Menu, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &pqClothMaterialPropertyWidget::materialChanged);
  // activated: only a choice made in the menu, not the property link's updates.
  QObject::connect(this->Menu, QOverload<int>::of(&QComboBox::activated), this,
    [this](int index) { this->fillFabric(this->Menu->itemData(index).toInt()); });
  this->addPropertyLink(this, "material", SIGNAL(materialChanged()), property);
  // A menu has no editing state: a change is finished when made.
  this->setChangeAvailableAsChangeFinished(true);

  // A new source starts on a preset (Cotton): its fields show that preset's
  // fabric, as if picked, rather than the Custom defaults the preset replaces.
  // ParaView marks a new source so only after its panel is built.
  QTimer::singleShot(0, this, [this, proxy, property]() {
    pqProxy* source = pqApplicationCore::instance()->getServerManagerModel()->findItem<pqProxy*>(proxy);
    if (source && source->modifiedState() == pqProxy::UNINITIALIZED)
    {
      this->fillFabric(vtkSMPropertyHelper(property).GetAsInt());
    }
  });
}

pqClothMaterialPropertyWidget::~pqClothMaterialPropertyWidget() = default;

QString pqClothMaterialPropertyWidget::material() const
{
  return this->Menu->currentText();
}

void pqClothMaterialPropertyWidget::setMaterial(const QString& text)
{
  const int index = this->Menu->findText(text);
  if (index >= 0 && index != this->Menu->currentIndex())
  {
    this->Menu->setCurrentIndex(index);
  }
}

void pqClothMaterialPropertyWidget::fillFabric(int value)
{
  if (value == static_cast<int>(cloth::MaterialPreset::Custom))
  {
    return; // the fields are the fabric
  }
  vtkSMProxy* proxy = this->proxy();
  cloth::ModelParameters model;
  // A preset that does not state C0 keeps the field's.
  model.c0 = vtkSMPropertyHelper(proxy, "C0").GetAsDouble();
  try
  {
    cloth::applyMaterial(cloth::materialPreset(static_cast<cloth::MaterialPreset>(value)), model);
  }
  catch (const std::exception&)
  {
    return; // not a preset: the pipeline reports the bad Material value
  }
  // The preset's own k and d, before M and F (which the panel keeps separately).
  const cloth::Parameterization fabric = cloth::parameterizationOf(model);
  vtkSMPropertyHelper(proxy, "ArealDensity").Set(model.arealDensity);
  vtkSMPropertyHelper(proxy, "C0").Set(model.c0);
  vtkSMPropertyHelper(proxy, "kBending").Set(fabric.bendingK, 2);
  vtkSMPropertyHelper(proxy, "dBending").Set(fabric.bendingD, 2);
  vtkSMPropertyHelper(proxy, "kShear").Set(fabric.shearK);
  vtkSMPropertyHelper(proxy, "dShear").Set(fabric.shearD);
}
