# Every examples/<name>.cpp becomes executable example_<name> and CTest test
# example.<name> (examples double as smoke tests). Names starting with "glm"
# use the GLM adapter and link dualquat::glm. No examples yet is fine.
file(GLOB _dq_example_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(SORT _dq_example_srcs)
foreach(_src IN LISTS _dq_example_srcs)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(example_${_name} "${_src}")
  if(_name MATCHES "^glm")
    target_link_libraries(example_${_name} PRIVATE dualquat::glm dualquat::warnings)
  else()
    target_link_libraries(example_${_name} PRIVATE dualquat::dualquat dualquat::warnings)
  endif()
  add_test(NAME example.${_name} COMMAND example_${_name})
  set_tests_properties(example.${_name} PROPERTIES LABELS example)
endforeach()
