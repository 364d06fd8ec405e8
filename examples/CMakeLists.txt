# Every examples/<name>.cpp becomes executable example_<name> and CTest test
# example.<name> (examples double as smoke tests). Names starting with "glm"
# use the GLM adapter and link dualquat::glm. No examples yet is fine.
# An example that writes files gets its output path from _dq_example_args_<name>
# (into this build directory, never into the source tree).
set(_dq_example_args_trajectories_svg "${CMAKE_CURRENT_BINARY_DIR}/trajectories.svg")
set(_dq_example_args_interactive "${CMAKE_CURRENT_BINARY_DIR}/interactive.html")
set(_dq_example_args_skinning "${CMAKE_CURRENT_BINARY_DIR}")

file(GLOB _dq_example_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(SORT _dq_example_srcs)
# Examples with an optional dependency are added below, when it is found.
list(REMOVE_ITEM _dq_example_srcs "${CMAKE_CURRENT_SOURCE_DIR}/skinning_character.cpp")
# trajectory_character needs Assimp (below), built only when it is found.
list(REMOVE_ITEM _dq_example_srcs "${CMAKE_CURRENT_SOURCE_DIR}/trajectory_character.cpp")
foreach(_src IN LISTS _dq_example_srcs)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(example_${_name} "${_src}")
  if(_name MATCHES "^glm")
    target_link_libraries(example_${_name} PRIVATE dualquat::glm dualquat::warnings)
  else()
    target_link_libraries(example_${_name} PRIVATE dualquat::dualquat dualquat::warnings)
  endif()
  add_test(NAME example.${_name} COMMAND example_${_name} ${_dq_example_args_${_name}})
  set_tests_properties(example.${_name} PROPERTIES LABELS example)
endforeach()

# ---- a real skinned character through Assimp (libassimp-dev), when it is found; the model comes
# from assimp-testmodels: the test skips (exit 77) when it is not installed.
find_package(assimp CONFIG QUIET)
if(TARGET assimp::assimp)
  add_executable(example_skinning_character skinning_character.cpp)
  target_include_directories(example_skinning_character PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(example_skinning_character PRIVATE dualquat::dualquat assimp::assimp
                                                           dualquat::warnings)
  add_test(NAME example.skinning_character
           COMMAND example_skinning_character "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example.skinning_character PROPERTIES LABELS example SKIP_RETURN_CODE 77)
else()
  message(STATUS "dualquat: Assimp not found: examples/skinning_character.cpp is not built")
endif()
# ---- trajectory_character: a bone channel of assimp-testmodels' Testwuson.X as a track, drawn as an
# SVG. Built when find_package(assimp) succeeds; otherwise its test is skipped (exit 77).
set(DUALQUAT_ASSIMP_MODEL "/usr/share/assimp/models/X/Testwuson.X" CACHE FILEPATH
    "The model example_trajectory_character reads (Debian: assimp-testmodels)")
set(_dq_example_args_trajectory_character
    "${DUALQUAT_ASSIMP_MODEL}" "${CMAKE_CURRENT_BINARY_DIR}/trajectory_character.svg")
find_package(assimp CONFIG QUIET)
if(assimp_FOUND AND TARGET assimp::assimp)
  add_executable(example_trajectory_character trajectory_character.cpp)
  target_link_libraries(example_trajectory_character PRIVATE dualquat::dualquat dualquat::warnings
                                                             assimp::assimp)
  add_test(NAME example.trajectory_character
           COMMAND example_trajectory_character ${_dq_example_args_trajectory_character})
else()
  message(STATUS "dualquat: Assimp not found: example_trajectory_character is not built")
  add_test(NAME example.trajectory_character COMMAND sh -c "exit 77")
endif()
set_tests_properties(example.trajectory_character PROPERTIES LABELS example SKIP_RETURN_CODE 77)

# ---- checks of the files the examples write (python3 stdlib only), run after them (fixtures)
find_package(Python3 COMPONENTS Interpreter)
set(_dq_checks "${CMAKE_CURRENT_SOURCE_DIR}/checks")
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "dualquat: python3 not found: the SVG and HTML checks of the examples are not added")
else()
  if(TARGET example_trajectories_svg)
    # Well-formed SVG with an origin path per method (the ids of examples/trajectories_svg.cpp).
    set_tests_properties(example.trajectories_svg PROPERTIES FIXTURES_SETUP dq_trajectories_svg)
    add_test(NAME example.trajectories_svg.check
             COMMAND Python3::Interpreter "${_dq_checks}/check_svg.py" "${_dq_example_args_trajectories_svg}"
                     sep dlb sclerp kenlerp-0 kenlerp-0.5 kenlerp-1 kenlerp-2)
    set_tests_properties(example.trajectories_svg.check PROPERTIES
      LABELS example FIXTURES_REQUIRED dq_trajectories_svg)
  endif()
  if(TARGET example_trajectory_character)
    # Well-formed SVG with a path per curve (the ids of examples/trajectory_character.cpp).
    set_tests_properties(example.trajectory_character PROPERTIES FIXTURES_SETUP dq_traj_character)
    add_test(NAME example.trajectory_character.check
             COMMAND Python3::Interpreter "${_dq_checks}/check_svg.py"
                     "${CMAKE_CURRENT_BINARY_DIR}/trajectory_character.svg" sep interpolating bspline)
    set_tests_properties(example.trajectory_character.check PROPERTIES
      LABELS example FIXTURES_REQUIRED dq_traj_character SKIP_RETURN_CODE 77)
  endif()
  if(TARGET example_interactive)
    # Headless Chromium: no script errors, the DOM marker set after drawing, a non-blank
    # screenshot (interactive.png here). Skipped (exit 77) when Chromium is not installed.
    set_tests_properties(example.interactive PROPERTIES FIXTURES_SETUP dq_interactive_html)
    add_test(NAME example.interactive.chromium
             COMMAND Python3::Interpreter "${_dq_checks}/check_html.py" "${_dq_example_args_interactive}"
                     "${CMAKE_CURRENT_BINARY_DIR}/interactive.png")
    set_tests_properties(example.interactive.chromium PROPERTIES
      LABELS example FIXTURES_REQUIRED dq_interactive_html SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()

  # Regenerates the images the README shows (committed under docs/); the screenshot needs
  # Chromium: cmake --build <build dir> --target update_docs
  if(TARGET example_trajectories_svg AND TARGET example_interactive)
    add_custom_target(update_docs
      COMMAND example_trajectories_svg "${PROJECT_SOURCE_DIR}/docs/trajectories.svg"
      COMMAND example_interactive "${_dq_example_args_interactive}"
      COMMAND Python3::Interpreter "${_dq_checks}/check_html.py" "${_dq_example_args_interactive}"
              "${PROJECT_SOURCE_DIR}/docs/interactive.png"
      COMMENT "Writing docs/trajectories.svg and docs/interactive.png"
      VERBATIM)
  endif()
endif()
