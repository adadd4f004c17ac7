# Warnings and sanitizers for pvgrid's own targets only (never global flags).
add_library(pvgrid_warnings INTERFACE)
target_compile_options(pvgrid_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                                                 -Wnon-virtual-dtor)
if(PVGRID_SANITIZE)
  target_compile_options(pvgrid_warnings INTERFACE -fsanitize=address,undefined
                                                   -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(pvgrid_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Marks the headers of a third-party target as system headers so their warnings stay out.
function(pvgrid_system_includes target)
  get_target_property(_dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(_dirs)
    set_target_properties(${target} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_dirs}")
  endif()
endfunction()
