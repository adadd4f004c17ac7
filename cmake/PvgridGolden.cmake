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
#
#   pvgrid_add_window_golden_test(NAME <name> ARGS <pvgrid-workbench arguments...>
#                                 TOLERANCE <share> [MEAN ...] [THRESHOLD ...])
#
# The same for a screenshot of the whole workbench window: runs `pvgrid-workbench ARGS...
# --screenshot <build>/golden/<name>.png` (ARGS end in --quit) under the X server of the test
# command (xvfb-run), with fresh settings (no saved window layout or recent files).
set(_pvgrid_golden_runner "${CMAKE_CURRENT_LIST_DIR}/PvgridGoldenRun.cmake")

# _pvgrid_golden_common(<test> <program> <out flag> <name> <tolerance> <mean> <threshold> ARGS...)
function(_pvgrid_golden_common test program out_flag name tolerance mean threshold)
  if(NOT mean)
    set(mean 2.0)
  endif()
  if(NOT threshold)
    set(threshold 16)
  endif()
  string(JOIN "|" _args ${ARGN})
  set(_out "${PROJECT_BINARY_DIR}/golden/${name}.png")
  add_test(NAME ${test}
           COMMAND ${CMAKE_COMMAND}
                   "-DPROGRAM=${program}" "-DOUT_FLAG=${out_flag}"
                   "-DCOMPARE=$<TARGET_FILE:pvgrid_image_compare>"
                   "-DARGS=${_args}"
                   "-DOUTPUT=${_out}"
                   "-DBASELINE=${PROJECT_SOURCE_DIR}/tests/baselines/${name}.png"
                   "-DDIFF=${PROJECT_BINARY_DIR}/golden/${name}-diff.png"
                   "-DTOLERANCE=${tolerance}" "-DMEAN=${mean}"
                   "-DTHRESHOLD=${threshold}"
                   -P "${_pvgrid_golden_runner}")
endfunction()

function(pvgrid_add_window_golden_test)
  cmake_parse_arguments(ARG "" "NAME;TOLERANCE;MEAN;THRESHOLD" "ARGS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_TOLERANCE OR NOT ARG_ARGS)
    message(FATAL_ERROR "pvgrid_add_window_golden_test needs NAME, ARGS and TOLERANCE")
  endif()
  _pvgrid_golden_common(golden_${ARG_NAME} "$<TARGET_FILE:pvgrid-workbench>" --screenshot
                        ${ARG_NAME} ${ARG_TOLERANCE} "${ARG_MEAN}" "${ARG_THRESHOLD}" ${ARG_ARGS})
  set(_config "${PROJECT_BINARY_DIR}/golden/${ARG_NAME}-config")
  set_tests_properties(golden_${ARG_NAME} PROPERTIES
    ENVIRONMENT "XDG_CONFIG_HOME=${_config};PVGRID_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS "golden;gui" TIMEOUT ${PVGRID_SHORT_TEST_TIMEOUT} RESOURCE_LOCK ${PVGRID_DISPLAY_LOCK})
endfunction()

function(pvgrid_add_golden_test)
  cmake_parse_arguments(ARG "" "NAME;TOLERANCE;MEAN;THRESHOLD" "ARGS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_TOLERANCE OR NOT ARG_ARGS)
    message(FATAL_ERROR "pvgrid_add_golden_test needs NAME, ARGS and TOLERANCE")
  endif()
  _pvgrid_golden_common(golden_${ARG_NAME} "$<TARGET_FILE:pvgrid>" --out ${ARG_NAME}
                        ${ARG_TOLERANCE} "${ARG_MEAN}" "${ARG_THRESHOLD}" render ${ARG_ARGS})
  set_tests_properties(golden_${ARG_NAME} PROPERTIES
    ENVIRONMENT "DISPLAY=;PVGRID_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS "golden;render" TIMEOUT ${PVGRID_SHORT_TEST_TIMEOUT})
endfunction()
