# Cloth simulation plugin for ParaView 5.11: Core (plain C++17 simulator), Plugin
# (VTK/ParaView layer), the clothsim headless runner, tests and benchmarks.
cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's FindHDF5 needs the C language.
project(ClothSimulation VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Shared libraries: a static build turns the plugin into an archive ParaView cannot load.
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
include(CTest)

# CLOTH_CORE_ONLY: Core and its tests (Testing/Core, Testing/Fuzz) alone, with
# no ParaView, MPI, Python or VTK: a small build for the sanitizers.
option(CLOTH_CORE_ONLY "Build only Core and its tests, without ParaView" OFF)
# CLOTH_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer
# on everything built; undefined behaviour aborts like a memory error instead of
# printing and going on. float-cast-overflow too, which GCC leaves out of
# "undefined": a double out of an int's range (a NaN count, 1e308 nodes) cast
# to int is undefined behaviour the readers must not reach. Core only: Debian's
# paraview and pvpython are not instrumented, so a sanitized plugin would not
# load in them without preloading libasan.
option(CLOTH_SANITIZE "Build with -fsanitize=address,undefined (needs CLOTH_CORE_ONLY)" OFF)
if (CLOTH_SANITIZE)
  if (NOT CLOTH_CORE_ONLY)
    message(FATAL_ERROR "CLOTH_SANITIZE needs CLOTH_CORE_ONLY=ON: ParaView's own binaries are not "
      "instrumented and cannot load a sanitized plugin")
  endif ()
  set(cloth_sanitizer_flags -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined,float-cast-overflow)
  add_compile_options(${cloth_sanitizer_flags})
  add_link_options(${cloth_sanitizer_flags})
endif ()

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_subdirectory(Core)

if (CLOTH_CORE_ONLY)
  if (BUILD_TESTING)
    add_subdirectory(Testing)
  endif ()
  return()
endif ()

# Debian's ParaView/VTK targets link MPI::MPI_C and Python3::Module without
# finding them for the components used here; find them first, with Debian's own
# Python (the one ParaView's Python modules are built for), not one on PATH.
find_package(MPI REQUIRED COMPONENTS C)
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of Debian's ParaView")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

# Only the components actually used: a bare find_package(ParaView) asks for every
# VTK third-party package (FFMPEG, GDAL, ...) and fails on Debian.
find_package(ParaView 5.11 REQUIRED COMPONENTS VTKExtensionsIOCore)
if (PARAVIEW_USE_QT)
  # The plugin's properties-panel widget links ParaView's Qt components, whose
  # imported targets name these packages without finding them (as for MPI and
  # Python above); they must be found here, beside ParaView's imported targets.
  list(APPEND CMAKE_MODULE_PATH "${ParaView_DIR}/vtk")
  find_package(Qt5 REQUIRED COMPONENTS Core OpenGL Widgets)
  find_package(LibXml2 REQUIRED)
  find_package(Boost REQUIRED)
  find_package(HDF5 REQUIRED COMPONENTS C HL)
  find_package(NetCDF REQUIRED)
endif ()
if (BUILD_TESTING)
  # The rendering test's modules: their own dependencies (X11, GLEW, ...) are
  # found only when asked for by name, and must be found in this directory, where
  # ParaView's imported VTK targets live.
  find_package(VTK REQUIRED
    COMPONENTS RenderingOpenGL2 InteractionStyle TestingRendering
    HINTS "${ParaView_DIR}/vtk")
endif ()

# paraview_plugin_build() add_subdirectory()s the folder holding paraview.plugin,
# so that folder cannot be the project root (its binary folder is taken): the
# plugin's descriptor and CMake live in Plugin/ (see README, "Layout").
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS cloth_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS ${cloth_plugins})

# Where the built plugin library lands, for tests, the README and clothsim.
set(CLOTH_PLUGIN_LIBRARY
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/ClothSimulation/ClothSimulation.so")

add_subdirectory(Apps)
add_subdirectory(Benchmarks)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
