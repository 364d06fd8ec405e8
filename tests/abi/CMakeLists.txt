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

# The runtime dispatch (DUALQUAT_DISPATCH: GCC, optimizing): the same program at -O2, where the
# baseline files' batch kernels reach AVX-512 and AVX2 code, but only through the dispatch
# targets, which run after the CPU check; check_isa.py --dispatch allows those and nothing else.
# Not under the sanitizers (slow to build optimized, and their checks are the other programs').
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND
   NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_executable(dualquat_abi_dispatch main.cpp tu_plain.cpp tu_default.cpp tu_avx2.cpp)
  target_link_libraries(dualquat_abi_dispatch PRIVATE dualquat::dualquat)
  target_compile_options(dualquat_abi_dispatch PRIVATE -O2)
  set_source_files_properties(tu_plain.cpp TARGET_DIRECTORY dualquat_abi_dispatch
                              PROPERTIES COMPILE_DEFINITIONS DUALQUAT_NO_SIMD)
  set_source_files_properties(tu_avx2.cpp TARGET_DIRECTORY dualquat_abi_dispatch
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  add_test(NAME abi.mixed_translation_units.dispatch COMMAND dualquat_abi_dispatch)
  set_tests_properties(abi.mixed_translation_units.dispatch PROPERTIES LABELS unit)
  # -ffast-math builds do not dispatch: there the baseline code must reach no AVX at all.
  set(_dispatch_flag --dispatch)
  if(CMAKE_CXX_FLAGS MATCHES "fast-math")
    set(_dispatch_flag "")
  endif()
  if(DUALQUAT_OBJDUMP AND Python3_Interpreter_FOUND)
    add_test(NAME abi.no_avx_reachable_from_baseline_code.dispatch
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_isa.py
                     ${_dispatch_flag} $<TARGET_FILE:dualquat_abi_dispatch>)
    set_tests_properties(abi.no_avx_reachable_from_baseline_code.dispatch PROPERTIES LABELS unit)
  endif()
endif()
