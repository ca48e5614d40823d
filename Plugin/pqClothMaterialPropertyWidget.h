// The properties panel's Material menu (ParaView GUI only). Picking a shipped
// preset writes its fabric into the fields it replaces (Areal Density, C0, k and d
// of bending and shear, in the panel's units), so the panel shows the fabric in
// use; switching back to Custom keeps those values as a starting point. A new
// source's fields show its default preset's fabric the same way. Loading a
// state or a script setting Material does not touch the fields: only a choice
// made in the menu does; but the menu shows whatever Material is, however set.
// The link to the property goes by the entry's text, as ParaView links every
// enumeration (pqSMAdaptor reads and writes an enumeration by its entry text):
// an int Qt property would be handed "Wool" and keep showing Custom.
#pragma once

#include "pqPropertyWidget.h"

#include <QString>

class QComboBox;

class pqClothMaterialPropertyWidget : public pqPropertyWidget
{
  Q_OBJECT
  Q_PROPERTY(QString material READ material WRITE setMaterial NOTIFY materialChanged)
  typedef pqPropertyWidget Superclass;

public:
  pqClothMaterialPropertyWidget(vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent = nullptr);
  ~pqClothMaterialPropertyWidget() override;

  /// The Material entry shown, by its text ("Wool"; ClothSimulation.xml).
  QString material() const;
  void setMaterial(const QString& text);

Q_SIGNALS:
  void materialChanged();

private:
  /// Writes preset `value`'s fabric into the proxy's fabric properties.
  void fillFabric(int value);

  QComboBox* Menu;
};
