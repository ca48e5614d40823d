# The ParaView plugin: one VTK module (ClothSimulation/) wrapping ClothCore, and
# its Server Manager XML.
paraview_add_plugin(ClothSimulation
  VERSION "${PROJECT_VERSION}"
  MODULES ClothSimulation::vtkClothSimulation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ClothSimulation/vtk.module"
  SERVER_MANAGER_XML ClothSimulation/ClothSimulation.xml)
