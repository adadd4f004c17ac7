# Test timeouts in seconds, written once: sanitizer builds run the registration and the GUI
# several times slower.
if(PVGRID_SANITIZE)
  set(PVGRID_TEST_TIMEOUT 3600)
  set(PVGRID_SHORT_TEST_TIMEOUT 3600)
else()
  set(PVGRID_TEST_TIMEOUT 600)
  set(PVGRID_SHORT_TEST_TIMEOUT 300)
endif()

# The X display of xvfb-run is one for the whole suite, and its pointer and keyboard focus are
# shared: a test that activates a window, types or moves the mouse can lose the focus to another
# GUI test's window. Tests that use the display take this CTest resource lock, so at most one of
# them runs at a time (the other tests still run beside it).
set(PVGRID_DISPLAY_LOCK pvgrid_x_display)

# pvgrid_add_qtest(NAME <name> SOURCES <files...> LIBS <targets...> [GUI] [LABELS <labels...>])
# One QtTest executable per module, registered with CTest. GUI tests need an X display: the test
# command runs the suite under xvfb-run; every other test runs with DISPLAY unset.
function(pvgrid_add_qtest)
  cmake_parse_arguments(ARG "GUI" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  set_target_properties(${ARG_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${ARG_NAME} PRIVATE Qt5::Test pvgrid_warnings pvgrid_test_support ${ARG_LIBS})
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set(_env "PVGRID_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PVGRID_BINARY_DIR=${PROJECT_BINARY_DIR}"
           "PVGRID_REALDATA_DIR=${PVGRID_REALDATA_DIR}")
  if(ARG_GUI)
    list(APPEND ARG_LABELS gui)
    set_tests_properties(${ARG_NAME} PROPERTIES RESOURCE_LOCK ${PVGRID_DISPLAY_LOCK})
  else()
    list(APPEND _env "QT_QPA_PLATFORM=offscreen" "DISPLAY=")
  endif()
  set_tests_properties(${ARG_NAME} PROPERTIES ENVIRONMENT "${_env}" LABELS "${ARG_LABELS}"
                                              TIMEOUT ${PVGRID_TEST_TIMEOUT})
endfunction()
