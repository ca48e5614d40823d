// The properties panel's Material menu (ParaView GUI only). Picking a shipped
// preset writes its fabric into the fields it replaces (Areal Density, C0, k and d
// of bending and shear, in the panel's units), so the panel shows the fabric in
// use; switching back to Custom keeps those values as a starting point. Loading a
// state or a script setting Material does not touch the fields: only a choice
// made in the menu does.
#pragma once

#include "pqPropertyWidget.h"

class QComboBox;

class pqClothMaterialPropertyWidget : public pqPropertyWidget
{
  Q_OBJECT
  Q_PROPERTY(int material READ material WRITE setMaterial NOTIFY materialChanged)
  typedef pqPropertyWidget Superclass;

public:
  pqClothMaterialPropertyWidget(vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent = nullptr);
  ~pqClothMaterialPropertyWidget() override;

  /// The Material value shown (vtkClothSimulation::MaterialType).
  int material() const;
  void setMaterial(int value);

Q_SIGNALS:
  void materialChanged();

private:
  /// Writes preset `value`'s fabric into the proxy's fabric properties.
  void fillFabric(int value);

  QComboBox* Menu;
};
