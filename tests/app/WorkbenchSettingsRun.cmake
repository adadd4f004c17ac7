# A scripted workbench run (--quit) with a colour map on the command line must leave the saved
# settings as they were (docs/workbench.md, "Scriptable start"), and a bad --step must be refused
# with its message. Run by CTest: cmake -DPROGRAM=... -DINPUT=... -DCONFIG=... -P this file.
set(settings_dir "${CONFIG}/pvgrid")
set(settings "${settings_dir}/pvgrid-workbench.conf")
file(REMOVE_RECURSE "${CONFIG}")
file(MAKE_DIRECTORY "${settings_dir}")
set(saved "[view]\ncolorMap=magma\n")
file(WRITE "${settings}" "${saved}")

execute_process(COMMAND "${PROGRAM}" "${INPUT}" --resolution 0.2 --colormap gray --size 800x600
                        --quit
                RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the scripted run failed (${status}): ${errors}")
endif()
file(READ "${settings}" after)
if(NOT after STREQUAL saved)
  message(FATAL_ERROR "the scripted run changed the saved settings to:\n${after}")
endif()
file(GLOB_RECURSE files RELATIVE "${CONFIG}" "${CONFIG}/*")
if(NOT files STREQUAL "pvgrid/pvgrid-workbench.conf")
  message(FATAL_ERROR "the scripted run wrote settings files: ${files}")
endif()

execute_process(COMMAND "${PROGRAM}" "${INPUT}" --resolution 0.2 --step x --quit
                RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 1 OR NOT errors MATCHES "--step: expected a step number 0, 1, ..., found 'x'")
  message(FATAL_ERROR "--step x: expected exit status 1 and its message, got ${status}: ${errors}")
endif()
