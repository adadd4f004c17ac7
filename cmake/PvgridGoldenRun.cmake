# The body of one golden-image test (see PvgridGolden.cmake); run with cmake -P.
string(REPLACE "|" ";" _args "${ARGS}")
get_filename_component(_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${_dir}")
file(REMOVE "${OUTPUT}" "${DIFF}")

if(NOT OUT_FLAG)
  set(OUT_FLAG --out)
endif()
execute_process(COMMAND "${PROGRAM}" ${_args} ${OUT_FLAG} "${OUTPUT}" RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0 OR NOT EXISTS "${OUTPUT}")
  message(FATAL_ERROR "${PROGRAM} failed (exit status ${_rc}) or wrote no ${OUTPUT}")
endif()

if("$ENV{PVGRID_UPDATE_BASELINES}" STREQUAL "1")
  get_filename_component(_bdir "${BASELINE}" DIRECTORY)
  file(MAKE_DIRECTORY "${_bdir}")
  file(COPY_FILE "${OUTPUT}" "${BASELINE}")
  message(STATUS "baseline updated: ${BASELINE}")
  return()
endif()

if(NOT EXISTS "${BASELINE}")
  message(FATAL_ERROR "no baseline ${BASELINE}: create it with PVGRID_UPDATE_BASELINES=1 ctest -R "
                      "golden_ and review the image before committing it")
endif()
execute_process(COMMAND "${COMPARE}" "${OUTPUT}" "${BASELINE}" --threshold "${THRESHOLD}"
                        --max-share "${TOLERANCE}" --max-mean "${MEAN}" --diff "${DIFF}"
                RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "image differs from ${BASELINE} (rendered: ${OUTPUT}, diff: ${DIFF})")
endif()
