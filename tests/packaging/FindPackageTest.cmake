# The body of packaging_find_package (cmake -P): installs the development component of the build
# into a fresh prefix, builds tests/packaging/consumer against it with find_package(pvgrid), runs
# the consumer and compares its output with EXPECTED.
#   -DBUILD_DIR=<pvgrid build> -DCONSUMER=<consumer source> -DWORK=<scratch folder>
#   -DGENERATOR=<cmake generator> -DCXX=<C++ compiler> [-DLAUNCHER=<compiler launcher>]
#   -DEXPECTED=<the consumer's output line>
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(NOT _rc EQUAL 0)
    string(JOIN " " _command ${ARGN})
    message(FATAL_ERROR "failed (${_rc}): ${_command}\n${_out}")
  endif()
  set(run_output "${_out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
set(_prefix "${WORK}/prefix")
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${_prefix}" --component development)

foreach(_file include/pvgrid/map/VoxelGrid.h)
  if(NOT EXISTS "${_prefix}/${_file}")
    message(FATAL_ERROR "not installed: ${_file}")
  endif()
endforeach()
file(GLOB_RECURSE _configs "${_prefix}/*/pvgridConfig.cmake" "${_prefix}/*/pvgridConfigVersion.cmake"
     "${_prefix}/*/pvgridTargets.cmake")
list(LENGTH _configs _count)
if(NOT _count EQUAL 3)
  message(FATAL_ERROR "expected pvgridConfig, pvgridConfigVersion and pvgridTargets.cmake in "
                      "${_prefix}, found: ${_configs}")
endif()

set(_configure "${CMAKE_COMMAND}" -S "${CONSUMER}" -B "${WORK}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_PREFIX_PATH=${_prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(LAUNCHER)
  list(APPEND _configure "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
run(${_configure})
string(FIND "${run_output}" "from ${_prefix}/" _at)
if(_at EQUAL -1)
  message(FATAL_ERROR "find_package(pvgrid) did not use the installed package:\n${run_output}")
endif()
run("${CMAKE_COMMAND}" --build "${WORK}/build" --parallel 1)

run("${WORK}/build/pvgrid_consumer")
string(STRIP "${run_output}" _line)
message(STATUS "consumer: ${_line}")
if(NOT _line STREQUAL EXPECTED)
  message(FATAL_ERROR "consumer printed\n  ${_line}\nexpected\n  ${EXPECTED}")
endif()
file(REMOVE_RECURSE "${WORK}")
