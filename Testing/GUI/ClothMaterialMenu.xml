<?xml version="1.0" ?>
<!-- The Material menu of the properties panel: a new source's fields show its
     default preset's fabric (Cotton, Data/materials/cotton.kes); picking Wool
     writes wool's fabric (wool.kes) into the fields it replaces, in the panel's
     units; back on Custom the fields keep those values and Apply runs with them. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Cloth" command="activate" arguments="ClothSimulation" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/kShear/DoubleRangeWidget/DoubleLineEdit" property="text" arguments="1.5" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Material/ComboBox" command="activated" arguments="Wool" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/kShear/DoubleRangeWidget/DoubleLineEdit" property="text" arguments="0.6" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dShear/DoubleRangeWidget/DoubleLineEdit" property="text" arguments="-0.25" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/kBending/DoubleLineEdit0" property="text" arguments="0.08" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/kBending/DoubleLineEdit1" property="text" arguments="0.1" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/ArealDensity/DoubleRangeWidget/DoubleLineEdit" property="text" arguments="0.22" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Material/ComboBox" command="activated" arguments="Custom" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/kShear/DoubleRangeWidget/DoubleLineEdit" property="text" arguments="0.6" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>
