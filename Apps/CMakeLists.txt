# clothsim: headless runner over the same vtkClothSimulation source the GUI uses,
# writing a .pvd time series frame by frame (ClothsimSeries.h).
add_executable(clothsim clothsim.cxx ClothsimOptions.cxx ClothsimReport.cxx ClothsimRun.cxx ClothsimSeries.cxx)
target_link_libraries(clothsim PRIVATE
  ClothSimulation::vtkClothSimulation
  ParaView::VTKExtensionsIOCore
  VTK::nlohmannjson
  VTK::cli11
  ClothCore)
target_compile_options(clothsim PRIVATE -Wall -Wextra)
# Find the plugin's module library next to the plugin when run from the build tree.
set_target_properties(clothsim PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}"
  BUILD_RPATH "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/ClothSimulation;${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
install(TARGETS clothsim RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
