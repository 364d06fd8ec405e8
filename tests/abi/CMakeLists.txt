# Translation units with different macros and instruction sets in one program (issue
# "Reliability, round 2", items 1 and 2): built at -O0, where nothing is inlined and the linker
# sees every copy. x86 with GCC or Clang only (the flags are theirs).
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86" OR
   NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  return()
endif()

foreach(_order IN ITEMS forward reverse)
  if(_order STREQUAL "forward")
    set(_srcs main.cpp tu_plain.cpp tu_default.cpp tu_avx2.cpp)
  else()
    set(_srcs tu_avx2.cpp tu_default.cpp tu_plain.cpp main.cpp)  # the -mavx2 copies first
  endif()
  set(_exe dualquat_abi_${_order})
  add_executable(${_exe} ${_srcs})
  target_link_libraries(${_exe} PRIVATE dualquat::dualquat)
  target_compile_options(${_exe} PRIVATE -O0)
  set_source_files_properties(tu_plain.cpp TARGET_DIRECTORY ${_exe}
                              PROPERTIES COMPILE_DEFINITIONS DUALQUAT_NO_SIMD)
  set_source_files_properties(tu_avx2.cpp TARGET_DIRECTORY ${_exe}
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  add_test(NAME abi.mixed_translation_units.${_order} COMMAND ${_exe})
  set_tests_properties(abi.mixed_translation_units.${_order} PROPERTIES LABELS unit)
endforeach()

find_program(DUALQUAT_OBJDUMP objdump)
find_package(Python3 COMPONENTS Interpreter)
foreach(_order IN ITEMS forward reverse)
  set(_test abi.no_avx_reachable_from_baseline_code.${_order})
  if(DUALQUAT_OBJDUMP AND Python3_Interpreter_FOUND)
    add_test(NAME ${_test}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_isa.py
                     $<TARGET_FILE:dualquat_abi_${_order}>)
  else()
    add_test(NAME ${_test} COMMAND ${CMAKE_COMMAND} -E echo "objdump or python3 missing")
    set_tests_properties(${_test} PROPERTIES DISABLED TRUE)
  endif()
  set_tests_properties(${_test} PROPERTIES LABELS unit)
endforeach()
