# The ParaView plugin: one VTK module (ClothSimulation/) wrapping ClothCore, its
# Server Manager XML and, in a ParaView built with Qt, the properties panel's
# Material menu (pqClothMaterialPropertyWidget), which fills the fabric fields
# from the chosen preset, and the first view of the source
# (pqClothViewBehavior).
set(interfaces)
set(sources)
if (PARAVIEW_USE_QT)
  find_package(Qt5 REQUIRED COMPONENTS Widgets)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_property_widget(
    KIND WIDGET
    TYPE "cloth_material"
    CLASS_NAME pqClothMaterialPropertyWidget
    INTERFACES material_interfaces
    SOURCES material_sources)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqClothViewBehavior
    STARTUP startup
    SHUTDOWN shutdown
    INTERFACES view_interfaces
    SOURCES view_sources)
  list(APPEND interfaces ${material_interfaces} ${view_interfaces})
  list(APPEND sources ${material_sources} ${view_sources}
    pqClothMaterialPropertyWidget.cxx
    pqClothMaterialPropertyWidget.h
    pqClothViewBehavior.cxx
    pqClothViewBehavior.h)
endif ()

paraview_add_plugin(ClothSimulation
  VERSION "${PROJECT_VERSION}"
  MODULES ClothSimulation::vtkClothSimulation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ClothSimulation/vtk.module"
  UI_INTERFACES ${interfaces}
  SOURCES ${sources}
  SERVER_MANAGER_XML ClothSimulation/ClothSimulation.xml)
if (PARAVIEW_USE_QT)
  # The widget reads the presets from ClothCore (the packages its Qt
  # components need are found at the top level).
  target_link_libraries(ClothSimulation PRIVATE ParaView::pqComponents ClothCore)
endif ()
