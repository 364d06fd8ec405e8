# Warning flags for OUR targets only (tests, bench, examples, header checks).
# Never exported, never put on the dualquat INTERFACE target, so consumers are
# not affected. -Werror only with DUALQUAT_WERROR (OFF by default, ON in presets).
add_library(dualquat_warnings INTERFACE)
add_library(dualquat::warnings ALIAS dualquat_warnings)
if(MSVC)
  target_compile_options(dualquat_warnings INTERFACE /W4 /permissive-
    $<$<BOOL:${DUALQUAT_WERROR}>:/WX>)
else()
  target_compile_options(dualquat_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wold-style-cast -Wnon-virtual-dtor -Wdouble-promotion
    $<$<BOOL:${DUALQUAT_WERROR}>:-Werror>)
endif()
