# Golden-image tests: one line each.
#
#   pvgrid_add_golden_test(NAME <name> ARGS <pvgrid render arguments...> TOLERANCE <share>
#                          [MEAN <mean abs error>] [THRESHOLD <channel difference>])
#
# Runs `pvgrid render ARGS... --out <build>/golden/<name>.png` with DISPLAY unset (headless
# OSMesa) and compares the image with the committed baseline tests/baselines/<name>.png using
# pvgrid_image_compare: a pixel differs when a channel differs by more than THRESHOLD (default
# 16); the test fails when the share of differing pixels exceeds TOLERANCE or the mean absolute
# channel error exceeds MEAN (default 2.0). On failure <build>/golden/<name>-diff.png shows the
# differing pixels in red. Write the reason for the TOLERANCE in a comment on the test line.
#
# Update baselines after an intended change of the pictures:
#   PVGRID_UPDATE_BASELINES=1 ctest -L golden     (then review and commit tests/baselines/*.png)
set(_pvgrid_golden_runner "${CMAKE_CURRENT_LIST_DIR}/PvgridGoldenRun.cmake")

function(pvgrid_add_golden_test)
  cmake_parse_arguments(ARG "" "NAME;TOLERANCE;MEAN;THRESHOLD" "ARGS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_TOLERANCE OR NOT ARG_ARGS)
    message(FATAL_ERROR "pvgrid_add_golden_test needs NAME, ARGS and TOLERANCE")
  endif()
  if(NOT ARG_MEAN)
    set(ARG_MEAN 2.0)
  endif()
  if(NOT ARG_THRESHOLD)
    set(ARG_THRESHOLD 16)
  endif()
  string(JOIN "|" _args ${ARG_ARGS})
  set(_out "${PROJECT_BINARY_DIR}/golden/${ARG_NAME}.png")
  add_test(NAME golden_${ARG_NAME}
           COMMAND ${CMAKE_COMMAND}
                   "-DPVGRID=$<TARGET_FILE:pvgrid>"
                   "-DCOMPARE=$<TARGET_FILE:pvgrid_image_compare>"
                   "-DARGS=${_args}"
                   "-DOUTPUT=${_out}"
                   "-DBASELINE=${PROJECT_SOURCE_DIR}/tests/baselines/${ARG_NAME}.png"
                   "-DDIFF=${PROJECT_BINARY_DIR}/golden/${ARG_NAME}-diff.png"
                   "-DTOLERANCE=${ARG_TOLERANCE}" "-DMEAN=${ARG_MEAN}"
                   "-DTHRESHOLD=${ARG_THRESHOLD}"
                   -P "${_pvgrid_golden_runner}")
  set_tests_properties(golden_${ARG_NAME} PROPERTIES
    ENVIRONMENT "DISPLAY=;PVGRID_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS "golden;render" TIMEOUT 300)
endfunction()
