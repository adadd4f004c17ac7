cmake_minimum_required(VERSION 3.18)

# Debian's VTK package needs MPI's C target, so C is enabled beside C++.
project(pvgrid VERSION 0.1.0 DESCRIPTION "Probabilistic voxel grid maps from tilted 2D laser sweeps"
        LANGUAGES C CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(PVGRID_WITH_OCTOMAP "Read and write OctoMap .bt/.ot files and benchmark against liboctomap" ON)
option(PVGRID_BUILD_GUI "Build the Qt workbench and its widgets" ON)
option(PVGRID_BUILD_TESTS "Build the QtTest suite" ON)
option(PVGRID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

include(GNUInstallDirs)
include(PvgridCompilerOptions)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(MPI COMPONENTS C)
find_package(PCL 1.10 REQUIRED COMPONENTS common io kdtree search registration)
include(PvgridPcl)
if(PVGRID_WITH_OCTOMAP)
  find_package(octomap REQUIRED)
endif()
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms FiltersCore FiltersGeneral
  FiltersSources FiltersFlowPaths FiltersGeometry FiltersModeling IOImage IOGeometry IOPLY IOXML
  IOExport ImagingCore InteractionStyle InteractionWidgets RenderingCore RenderingOpenGL2
  RenderingAnnotation RenderingFreeType RenderingContextOpenGL2)
find_package(Qt5 5.12 REQUIRED COMPONENTS Core Test)
if(PVGRID_BUILD_GUI)
  find_package(Qt5 5.12 REQUIRED COMPONENTS Gui Widgets OpenGL Charts Concurrent)
  find_package(VTK REQUIRED COMPONENTS GUISupportQt)
endif()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)

if(PVGRID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install rules, the CMake package pvgrid::core and the .deb (docs/packaging.md).
include(PvgridInstall)
include(PvgridPackaging)
