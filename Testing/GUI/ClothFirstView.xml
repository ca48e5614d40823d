<?xml version="1.0" ?>
<!-- The first view of the default scene: Sources > Cloth > Cloth Simulation on a
     coarse grid (17 x 17 over the same 1 m sheet), Apply. The view, compared with
     its baseline when this script ends, must show the sheet above its ball in a
     three-quarter view (pqClothViewBehavior), not ParaView's edge-on look down -z
     at an empty background. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Cloth" command="activate" arguments="ClothSimulation" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Resolution/LineEdit0" command="set_string" arguments="17" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Resolution/LineEdit1" command="set_string" arguments="17" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Spacing/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="0.0625" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="text" arguments="0" />
</pqevents>
