include(doctest)  # doctest_discover_tests(); on CMAKE_MODULE_PATH via doctest's config (or fetched tree)
add_subdirectory(glm)  # the GLM adapter tests in other GLM configurations, one executable each (ODR)
add_subdirectory(abi)  # translation units with different macros and instruction sets, one program

# ---- a user's translation unit under strict warnings, the headers by plain -I (not as system
# headers): built as part of `all`, so a warning in a header breaks the build; run as a test.
add_executable(dualquat_strict_user strict/strict_user.cpp)
target_include_directories(dualquat_strict_user PRIVATE "${PROJECT_SOURCE_DIR}/include")
target_compile_features(dualquat_strict_user PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(dualquat_strict_user PRIVATE -Werror -Wall -Wextra -Wpedantic
    -Wconversion -Wshadow -Wfloat-equal -Wdouble-promotion -Wold-style-cast)
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(dualquat_strict_user PRIVATE -Werror -Weverything -Wno-c++98-compat
    -Wno-c++98-compat-pedantic -Wno-padded -Wno-documentation-unknown-command)
endif()
add_test(NAME strict.user_translation_unit COMMAND dualquat_strict_user)
# The same translation unit as an engine builds it, -O2 -march=x86-64-v3 (AVX2 and FMA, where
# the batch kernels also dispatch to AVX-512): compiled only (the CPU running the tests need not
# have AVX2), so a warning there breaks the build. GCC (Clang builds do not dispatch), not under
# the sanitizers or -ffast-math (no dispatch; the sanitizers at -O2 take GCC very long).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND
   NOT CMAKE_CXX_FLAGS MATCHES "sanitize|fast-math")
  add_library(dualquat_strict_user_v3 OBJECT strict/strict_user.cpp)
  target_include_directories(dualquat_strict_user_v3 PRIVATE "${PROJECT_SOURCE_DIR}/include")
  target_compile_features(dualquat_strict_user_v3 PRIVATE cxx_std_17)
  target_compile_options(dualquat_strict_user_v3 PRIVATE -O2 -march=x86-64-v3 -Werror -Wall
    -Wextra -Wpedantic -Wconversion -Wshadow -Wfloat-equal -Wdouble-promotion -Wold-style-cast)
endif()

# ---- the umbrella header brings no string, container, algorithm or stream header (its compile
# time: README "Functions"); a heavier one fails the test, not the build.
add_executable(dualquat_umbrella_light strict/umbrella_light.cpp)
target_include_directories(dualquat_umbrella_light PRIVATE "${PROJECT_SOURCE_DIR}/include")
target_compile_features(dualquat_umbrella_light PRIVATE cxx_std_17)
add_test(NAME strict.umbrella_header_is_light COMMAND dualquat_umbrella_light)
set_tests_properties(strict.umbrella_header_is_light PROPERTIES LABELS unit SKIP_RETURN_CODE 77)

# ---- the README's function table names every public function (tools/check_function_table.py).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME readme.function_table
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_function_table.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(readme.function_table PROPERTIES LABELS unit)
endif()
set_tests_properties(strict.user_translation_unit PROPERTIES LABELS unit)

# ---- unit tests: every tests/test_*.cpp (+ the doctest main) in one executable.
# New test files are picked up on the next build (CONFIGURE_DEPENDS re-globs).
file(GLOB _dq_test_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
list(REMOVE_ITEM _dq_test_srcs "${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp")
list(SORT _dq_test_srcs)

# Data files (expected values) live in tests/reference/; tests get the absolute
# path as the string literal DUALQUAT_REFERENCE_DIR (no trailing slash).
set(_dq_test_defs "DUALQUAT_REFERENCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/reference\"")

function(_dq_add_test_executable name)
  add_executable(${name} test_main.cpp ${ARGN})
  # GLM is a test dependency: dualquat::glm always (= dualquat::dualquat + glm::glm).
  target_link_libraries(${name} PRIVATE
    dualquat::dualquat dualquat::glm doctest::doctest dualquat::warnings)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")  # "support/..."
  target_compile_definitions(${name} PRIVATE ${_dq_test_defs})
endfunction()

# Violated preconditions throw std::logic_error here (so tests can CHECK_THROWS them).
_dq_add_test_executable(dualquat_tests ${_dq_test_srcs})
target_compile_definitions(dualquat_tests PRIVATE DUALQUAT_ASSERT_THROWS)
# One CTest test per doctest TEST_CASE, discovered after each build.
doctest_discover_tests(dualquat_tests PROPERTIES LABELS unit)

# DUALQUAT_REPORT=1 prints the reference table once, each row once (no doctest MESSAGE copies).
add_test(NAME reference.report_prints_each_row_once
  COMMAND dualquat_tests "-tc=sclerp matches*,dlb matches*")
set_tests_properties(reference.report_prints_each_row_once PROPERTIES
  ENVIRONMENT DUALQUAT_REPORT=1 LABELS unit
  PASS_REGULAR_EXPRESSION "\nsclerp +f64 +random +[0-9]+ "
  FAIL_REGULAR_EXPRESSION "MESSAGE:;ERROR:;operation +prec.*operation +prec")

# ---- the same library with DUALQUAT_DISABLE_ASSERTS: tests/policy_*.cpp, if any.
file(GLOB _dq_policy_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/policy_*.cpp")
if(_dq_policy_srcs)
  list(SORT _dq_policy_srcs)
  _dq_add_test_executable(dualquat_tests_noassert ${_dq_policy_srcs})
  target_compile_definitions(dualquat_tests_noassert PRIVATE DUALQUAT_DISABLE_ASSERTS)
  # Prefixed so its TEST_CASE names can't clash with dualquat_tests'.
  doctest_discover_tests(dualquat_tests_noassert TEST_PREFIX "noassert." PROPERTIES LABELS unit)
endif()

# ---- the plain form (DUALQUAT_NO_SIMD: no vector registers, scalar and batch): what compilers
# without vector extensions, and targets other than x86, run. The accuracy suites again.
_dq_add_test_executable(dualquat_tests_nosimd
  test_reference.cpp test_edge_cases.cpp test_robustness.cpp test_batch.cpp test_skinning.cpp
  test_relative_accuracy.cpp)
target_compile_definitions(dualquat_tests_nosimd PRIVATE DUALQUAT_ASSERT_THROWS DUALQUAT_NO_SIMD)
doctest_discover_tests(dualquat_tests_nosimd TEST_PREFIX "nosimd." PROPERTIES LABELS unit)

# ---- the runtime dispatch (DUALQUAT_DISPATCH: GCC, x86-64, optimizing): the batch and skinning
# suites built with -O2, where the pair kernels and the skinning blocks run AVX-512 or AVX2
# registers on a CPU that has them; their batch = scalar tests (for skinning: every vertex of a mesh gets the
# bits of that vertex skinned alone) then hold them to the bits of the baseline code.
# Not under the sanitizers: there one file of it at -O2 took GCC over 20 minutes and 7 GB (the
# kernels inlined twice, instrumented); under -ffast-math the build does not dispatch, the tests
# still run.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND
   NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  _dq_add_test_executable(dualquat_tests_dispatch test_batch.cpp test_dispatch.cpp
    test_skinning.cpp)
  target_compile_definitions(dualquat_tests_dispatch PRIVATE DUALQUAT_ASSERT_THROWS)
  target_compile_options(dualquat_tests_dispatch PRIVATE -O2)
  doctest_discover_tests(dualquat_tests_dispatch TEST_PREFIX "dispatch." PROPERTIES LABELS unit)
  # Once more with the dispatch capped at AVX2 (test_dispatch.cpp reads the variable), so that
  # the AVX2 target's loops meet the same tests on a CPU that also has AVX-512.
  # (TEST_SPEC "*", every test case, only to give this discovery a file name of its own.)
  doctest_discover_tests(dualquat_tests_dispatch TEST_SPEC "*" TEST_PREFIX "dispatch_avx2."
    PROPERTIES LABELS unit ENVIRONMENT DUALQUAT_TEST_DISPATCH=avx2)
endif()

# ---- header self-containment: each header under include/ must compile on its own.
# Built as part of `all`, so a non-self-contained header breaks the build (not a test).
# GLM adapter headers (glm.hpp, anything with "glm" in its path) get dualquat::glm,
# all others only dualquat::dualquat (core headers must not need GLM).
# Writes a generated source only when its content changes (file(CONFIGURE) needs 3.18), so
# that a reconfigure does not rebuild it.
function(_dq_write_if_changed path content)
  set(_old "")
  if(EXISTS "${path}")
    file(READ "${path}" _old)
  endif()
  if(NOT _old STREQUAL content)
    file(WRITE "${path}" "${content}")
  endif()
endfunction()
file(GLOB_RECURSE _dq_headers CONFIGURE_DEPENDS
     RELATIVE "${PROJECT_SOURCE_DIR}/include" "${PROJECT_SOURCE_DIR}/include/*.hpp")
list(SORT _dq_headers)
set(_dq_hdr_core_srcs)
set(_dq_hdr_glm_srcs)
foreach(_h IN LISTS _dq_headers)
  string(MAKE_C_IDENTIFIER "${_h}" _id)
  set(_src "${CMAKE_CURRENT_BINARY_DIR}/header_check/${_id}.cpp")
  _dq_write_if_changed("${_src}" "#include <${_h}>\n")
  if(_h MATCHES "glm")
    list(APPEND _dq_hdr_glm_srcs "${_src}")
  else()
    list(APPEND _dq_hdr_core_srcs "${_src}")
  endif()
endforeach()
# ...and as CTest tests, one per header: the compiler alone on the one-line file, with the
# warnings of our targets (GCC/Clang flags).
if(NOT MSVC)
  foreach(_src IN LISTS _dq_hdr_core_srcs _dq_hdr_glm_srcs)
    get_filename_component(_id "${_src}" NAME_WE)
    set(_glm_inc "")
    if(_src IN_LIST _dq_hdr_glm_srcs)
      set(_glm_inc "-I$<JOIN:$<TARGET_PROPERTY:glm::glm,INTERFACE_INCLUDE_DIRECTORIES>,;-I>")
    endif()
    add_test(NAME header.${_id}
      COMMAND "${CMAKE_CXX_COMPILER}" -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Wshadow
              -Wconversion -Wsign-conversion -Wold-style-cast -Wdouble-promotion -Werror
              "-I${PROJECT_SOURCE_DIR}/include" ${_glm_inc} "${_src}"
      COMMAND_EXPAND_LISTS)
    set_tests_properties(header.${_id} PROPERTIES LABELS header)
  endforeach()
  # Every public core header in one file, sorted and reversed: a header must not depend on
  # what was included before it (skinning.hpp's dualquat::batch::detail once hid batch.hpp's
  # calls into dualquat::detail when batch.hpp came second).
  set(_dq_public_core)
  foreach(_h IN LISTS _dq_headers)
    if(NOT _h MATCHES "glm|/detail/")
      list(APPEND _dq_public_core "${_h}")
    endif()
  endforeach()
  set(_dq_reversed ${_dq_public_core})
  list(REVERSE _dq_reversed)
  foreach(_order IN ITEMS forward reverse)
    set(_list ${_dq_public_core})
    if(_order STREQUAL "reverse")
      set(_list ${_dq_reversed})
    endif()
    set(_content "")
    foreach(_h IN LISTS _list)
      string(APPEND _content "#include <${_h}>\n")
    endforeach()
    set(_src "${CMAKE_CURRENT_BINARY_DIR}/header_check/all_${_order}.cpp")
    _dq_write_if_changed("${_src}" "${_content}")
    add_test(NAME header.all_public_headers_${_order}
      COMMAND "${CMAKE_CXX_COMPILER}" -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Wshadow
              -Wconversion -Wsign-conversion -Wold-style-cast -Wdouble-promotion -Werror
              "-I${PROJECT_SOURCE_DIR}/include" "${_src}")
    set_tests_properties(header.all_public_headers_${_order} PROPERTIES LABELS header)
  endforeach()
endif()
if(_dq_hdr_core_srcs)
  add_library(dualquat_header_check OBJECT ${_dq_hdr_core_srcs})
  target_link_libraries(dualquat_header_check PRIVATE dualquat::dualquat dualquat::warnings)
endif()
if(_dq_hdr_glm_srcs)
  add_library(dualquat_header_check_glm OBJECT ${_dq_hdr_glm_srcs})
  target_link_libraries(dualquat_header_check_glm PRIVATE dualquat::glm dualquat::warnings)
endif()

# ---- packaging tests: install into a scratch prefix, then build and run a consumer
# (tests/package) with find_package(); and the same consumer with add_subdirectory().
set(_dq_consumer_opts "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
if(DUALQUAT_INSTALL)
  set(_pkg_prefix "${CMAKE_CURRENT_BINARY_DIR}/package-prefix")
  add_test(NAME package.install  # not `cmake --install` (3.15+): works with any CMake
    COMMAND "${CMAKE_COMMAND}" "-DCMAKE_INSTALL_PREFIX=${_pkg_prefix}" "-DCMAKE_INSTALL_CONFIG_NAME=$<CONFIG>"
            -P "${PROJECT_BINARY_DIR}/cmake_install.cmake")
  set_tests_properties(package.install PROPERTIES FIXTURES_SETUP dq_installed LABELS package)

  # find_package(dualquat 0.1 CONFIG REQUIRED), core target only
  add_test(NAME package.find_package
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test
            "${CMAKE_CURRENT_SOURCE_DIR}/package" "${CMAKE_CURRENT_BINARY_DIR}/package-find"
            --build-generator "${CMAKE_GENERATOR}"
            --build-options "-DCMAKE_PREFIX_PATH=${_pkg_prefix}" ${_dq_consumer_opts}
            --test-command consumer)
  # find_package(dualquat 0.1 CONFIG REQUIRED COMPONENTS glm) -> dualquat::glm
  add_test(NAME package.find_package_glm
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test
            "${CMAKE_CURRENT_SOURCE_DIR}/package" "${CMAKE_CURRENT_BINARY_DIR}/package-find-glm"
            --build-generator "${CMAKE_GENERATOR}"
            --build-options "-DCMAKE_PREFIX_PATH=${_pkg_prefix}" -DDUALQUAT_PACKAGE_TEST_GLM=ON
                            ${_dq_consumer_opts}
            --test-command consumer)
  # plain find_package(dualquat) must work without GLM (and then define no dualquat::glm)
  add_test(NAME package.find_package_no_glm
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test
            "${CMAKE_CURRENT_SOURCE_DIR}/package" "${CMAKE_CURRENT_BINARY_DIR}/package-find-no-glm"
            --build-generator "${CMAKE_GENERATOR}"
            --build-options "-DCMAKE_PREFIX_PATH=${_pkg_prefix}" -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON
                            -DDUALQUAT_PACKAGE_EXPECT_NO_GLM=ON ${_dq_consumer_opts}
            --test-command consumer)
  set_tests_properties(package.find_package package.find_package_glm package.find_package_no_glm
    PROPERTIES FIXTURES_REQUIRED dq_installed LABELS package)
endif()
add_test(NAME package.add_subdirectory
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test
          "${CMAKE_CURRENT_SOURCE_DIR}/package" "${CMAKE_CURRENT_BINARY_DIR}/package-subdir"
          --build-generator "${CMAKE_GENERATOR}"
          --build-options "-DDUALQUAT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${_dq_consumer_opts}
          --test-command consumer)
set_tests_properties(package.add_subdirectory PROPERTIES LABELS package)

# ---- the README's commands, run top to bottom in a fresh copy of the source tree
# (tools/readme_commands.py: the workflows, network, display and long jobs are skipped, each
# with its reason; apt-get lines are checked offline). Minutes: it configures and builds
# build/dev in the copy. `ctest -L readme` runs it alone; `tools/readme_commands.py --list
# README.md` shows what it runs. It does the same whatever this build's flags, so the asan, clang
# and fastmath test presets exclude its label (CI runs it once, in the test workflow).
find_package(Python3 QUIET COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME readme.commands
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/readme_commands.py"
            "${PROJECT_SOURCE_DIR}/README.md")
  set_tests_properties(readme.commands PROPERTIES
    LABELS readme TIMEOUT 3600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()

# ---- the GLSL skinning kernels (shaders/) against the CPU kernels: a WebGL2 page run in headless
# Chromium with transform feedback (tests/webgl). Skipped (exit 77) when Chromium is missing.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_executable(dualquat_webgl_skinning_page webgl/skinning_page.cpp)
  target_link_libraries(dualquat_webgl_skinning_page PRIVATE dualquat::dualquat dualquat::warnings)
  set(_dq_webgl_page "${CMAKE_CURRENT_BINARY_DIR}/webgl_skinning.html")
  set(_dq_webgl_expected "${CMAKE_CURRENT_BINARY_DIR}/webgl_skinning_expected.json")
  add_test(NAME webgl.skinning.page
           COMMAND dualquat_webgl_skinning_page "${PROJECT_SOURCE_DIR}/shaders" "${_dq_webgl_page}"
                   "${_dq_webgl_expected}")
  set_tests_properties(webgl.skinning.page PROPERTIES FIXTURES_SETUP dq_webgl_page LABELS webgl)
  add_test(NAME webgl.skinning.chromium
           COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/webgl/check_webgl_skinning.py"
                   "${_dq_webgl_page}" "${_dq_webgl_expected}")
  set_tests_properties(webgl.skinning.chromium PROPERTIES
    FIXTURES_REQUIRED dq_webgl_page LABELS webgl SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The same on the character's own vertices and bones (assimp-testmodels' Testwuson.X), when
  # Assimp and the model are installed.
  find_package(assimp CONFIG QUIET)
  set(_dq_character "/usr/share/assimp/models/X/Testwuson.X")
  if(TARGET assimp::assimp AND EXISTS "${_dq_character}")
    target_link_libraries(dualquat_webgl_skinning_page PRIVATE assimp::assimp)
    target_include_directories(dualquat_webgl_skinning_page PRIVATE "${PROJECT_SOURCE_DIR}/examples")
    target_compile_definitions(dualquat_webgl_skinning_page PRIVATE DUALQUAT_WEBGL_HAVE_ASSIMP)
    set(_dq_webgl_character_page "${CMAKE_CURRENT_BINARY_DIR}/webgl_skinning_character.html")
    set(_dq_webgl_character_expected
        "${CMAKE_CURRENT_BINARY_DIR}/webgl_skinning_character_expected.json")
    add_test(NAME webgl.skinning.character.page
             COMMAND dualquat_webgl_skinning_page "${PROJECT_SOURCE_DIR}/shaders"
                     "${_dq_webgl_character_page}" "${_dq_webgl_character_expected}"
                     "${_dq_character}")
    set_tests_properties(webgl.skinning.character.page PROPERTIES
      FIXTURES_SETUP dq_webgl_character_page LABELS webgl)
    add_test(NAME webgl.skinning.character.chromium
             COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/webgl/check_webgl_skinning.py"
                     "${_dq_webgl_character_page}" "${_dq_webgl_character_expected}")
    set_tests_properties(webgl.skinning.character.chromium PROPERTIES
      FIXTURES_REQUIRED dq_webgl_character_page LABELS webgl SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
endif()
