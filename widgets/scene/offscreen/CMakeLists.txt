# pvgrid_offscreen: the OSMesa render window for headless programs and tests (pvgrid, test
# executables). NEVER linked by pvgrid_scene or the GUI: OSMesa's GL symbols would capture the
# GUI's own OpenGL calls. See docs/rendering.md.
find_path(PVGRID_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(PVGRID_OSMESA_LIBRARY OSMesa)
if(NOT PVGRID_OSMESA_INCLUDE_DIR OR NOT PVGRID_OSMESA_LIBRARY)
  message(FATAL_ERROR "OSMesa not found (Debian: apt install libosmesa6-dev): headless rendering "
                      "of pvgrid render and the golden-image tests needs it")
endif()

add_library(pvgrid_offscreen STATIC
  src/GlewMessageFilter.cpp
  src/OffscreenRender.cpp
  src/OffscreenRenderWindow.cpp
)
add_library(pvgrid::offscreen ALIAS pvgrid_offscreen)
target_include_directories(pvgrid_offscreen PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(pvgrid_offscreen SYSTEM PRIVATE ${PVGRID_OSMESA_INCLUDE_DIR})
target_link_libraries(pvgrid_offscreen
  PUBLIC pvgrid::scene VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  PRIVATE pvgrid_warnings)
# libOSMesa must come before libOpenGL/libGL in the program's library search order, so that the
# OpenGL 1.1 functions VTK calls directly (glClear, glViewport, ...) bind to OSMesa. Link options
# are placed before every library on the link line, so the program's first DT_NEEDED entry is
# libOSMesa. The two glXGetProcAddress* definitions of OffscreenRenderWindow.cpp are exported from
# the executable so that they interpose libGLX's for GLEW.
target_link_options(pvgrid_offscreen INTERFACE
  "LINKER:--push-state,--no-as-needed" "${PVGRID_OSMESA_LIBRARY}" "LINKER:--pop-state"
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetProcAddress")
target_link_libraries(pvgrid_offscreen PRIVATE "${PVGRID_OSMESA_LIBRARY}")
