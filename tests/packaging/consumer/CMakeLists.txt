# A consumer of the installed CMake package: find_package(pvgrid) and pvgrid::core, nothing else
# (tests/packaging/CMakeLists.txt builds it against a temporary install prefix).
cmake_minimum_required(VERSION 3.18)
project(pvgrid_consumer LANGUAGES CXX)

find_package(pvgrid 0.1 REQUIRED)
message(STATUS "pvgrid ${pvgrid_VERSION} from ${pvgrid_DIR}")

add_executable(pvgrid_consumer main.cpp)
target_link_libraries(pvgrid_consumer PRIVATE pvgrid::core)
