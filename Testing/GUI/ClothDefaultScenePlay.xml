<?xml version="1.0" ?>
<!-- The default scene of ClothFirstView.xml, played to its last time (2 s,
     frame 50). The view, compared with its baseline when this script ends, must
     show the sheet draped over the grey ball (the Obstacles port, shown on
     Apply), coloured by a Strain map that grew with the data during Play (at
     t = 0 the Strain is zero everywhere). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Cloth" command="activate" arguments="ClothSimulation" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Resolution/LineEdit0" command="set_string" arguments="17" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Resolution/LineEdit1" command="set_string" arguments="17" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Spacing/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="0.0625" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRPlay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="text" arguments="50" />
</pqevents>
