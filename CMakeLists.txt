# Consumers (add_subdirectory / FetchContent / find_package) need only 3.14;
# the dev tooling (CMakePresets v6 workflows, FIND_PACKAGE_ARGS) needs 3.24/3.25.
cmake_minimum_required(VERSION 3.14...3.25)

# Single source of truth for the version: include/dualquat/version.hpp
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/dualquat/version.hpp" _dq_ver
     REGEX "^#define DUALQUAT_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*#define DUALQUAT_VERSION_${_part} ([0-9]+).*" "\\1" _dq_${_part} "${_dq_ver}")
  if(NOT _dq_${_part} MATCHES "^[0-9]+$")
    message(FATAL_ERROR "dualquat: cannot read DUALQUAT_VERSION_${_part} from include/dualquat/version.hpp")
  endif()
endforeach()

project(dualquat
  VERSION ${_dq_MAJOR}.${_dq_MINOR}.${_dq_PATCH}
  DESCRIPTION "Header-only dual-quaternion rigid transforms and interpolation"
  HOMEPAGE_URL "https://example.invalid/dualquat"
  LANGUAGES CXX)

if(CMAKE_VERSION VERSION_LESS 3.21)  # PROJECT_IS_TOP_LEVEL is 3.21+
  string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PROJECT_IS_TOP_LEVEL)
endif()

include(GNUInstallDirs)

# ---- options: dev-only parts default ON only when this is the top-level project
option(DUALQUAT_BUILD_TESTS      "Build the unit tests"                   ${PROJECT_IS_TOP_LEVEL})
option(DUALQUAT_BUILD_BENCHMARKS "Build the micro-benchmarks"             ${PROJECT_IS_TOP_LEVEL})
option(DUALQUAT_BUILD_EXAMPLES   "Build the examples"                     ${PROJECT_IS_TOP_LEVEL})
option(DUALQUAT_INSTALL          "Generate install/export rules"          ${PROJECT_IS_TOP_LEVEL})
option(DUALQUAT_WERROR           "Warnings are errors (own targets only)" OFF)
option(DUALQUAT_FETCH_DEPS       "Download test/bench deps with FetchContent if find_package fails" ON)
set(DUALQUAT_GLM_MIN_VERSION 0.9.9)

# ---- core target: header-only, C++17, no dependencies
add_library(dualquat INTERFACE)
add_library(dualquat::dualquat ALIAS dualquat)
target_include_directories(dualquat INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(dualquat INTERFACE cxx_std_17)

# ---- dependencies of the dev-only parts (tests/bench/examples), BEFORE dualquat::glm
# so that a fetched GLM (FetchContent fallback) is the glm::glm we link.
if(DUALQUAT_BUILD_TESTS OR DUALQUAT_BUILD_BENCHMARKS OR DUALQUAT_BUILD_EXAMPLES)
  include(cmake/dualquatWarnings.cmake)   # defines dualquat::warnings (never exported)
  include(cmake/dualquatDependencies.cmake)
endif()

# ---- optional adapter target: dualquat::glm (for <dualquat/glm.hpp>)
# Always defined and exported (it only names glm::glm). Names in a link interface
# are resolved in THIS directory's scope, so a parent's non-GLOBAL glm::glm found in
# a sibling directory is invisible here: look for GLM quietly ourselves.
# For installed packages, dualquatConfig.cmake does the same at find time.
if(NOT TARGET glm::glm)
  find_package(glm ${DUALQUAT_GLM_MIN_VERSION} CONFIG QUIET)
endif()
add_library(dualquat_glm INTERFACE)
add_library(dualquat::glm ALIAS dualquat_glm)
set_target_properties(dualquat_glm PROPERTIES EXPORT_NAME glm)
# glm::glm only in the build interface: a fetched (non-imported, non-exported) glm
# would make install(EXPORT) fail, even inside $<INSTALL_INTERFACE:>.
# The installed dualquatConfig.cmake appends glm::glm after finding GLM.
target_link_libraries(dualquat_glm INTERFACE dualquat "$<BUILD_INTERFACE:glm::glm>")

# ---- dev-only parts
if(DUALQUAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUALQUAT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DUALQUAT_BUILD_EXAMPLES)
  enable_testing()
  add_subdirectory(examples)
endif()

# ---- install / package config
if(DUALQUAT_INSTALL)
  include(CMakePackageConfigHelpers)
  set(DUALQUAT_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/cmake/dualquat" CACHE STRING
      "Install dir (relative to prefix) of dualquatConfig.cmake")
  set(DUALQUAT_PKGCONFIG_DIR "${CMAKE_INSTALL_DATADIR}/pkgconfig" CACHE STRING
      "Install dir (relative to prefix) of dualquat.pc")

  install(DIRECTORY include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(TARGETS dualquat     EXPORT dualquatTargets)
  install(TARGETS dualquat_glm EXPORT dualquatGlmTargets)
  install(EXPORT dualquatTargets    NAMESPACE dualquat:: DESTINATION "${DUALQUAT_CMAKE_DIR}")
  install(EXPORT dualquatGlmTargets NAMESPACE dualquat:: DESTINATION "${DUALQUAT_CMAKE_DIR}")

  configure_package_config_file(cmake/dualquatConfig.cmake.in
    "${PROJECT_BINARY_DIR}/dualquatConfig.cmake"
    INSTALL_DESTINATION "${DUALQUAT_CMAKE_DIR}")
  # SameMinorVersion while 0.x: with SameMajorVersion, find_package(dualquat 0.0.9)
  # would accept 0.1.0. Switch to SameMajorVersion at 1.0.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/dualquatConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion
    ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/dualquatConfig.cmake"
                "${PROJECT_BINARY_DIR}/dualquatConfigVersion.cmake"
          DESTINATION "${DUALQUAT_CMAKE_DIR}")

  # pkg-config, relocatable: prefix is computed from the .pc file's own location
  file(RELATIVE_PATH DUALQUAT_PC_RELPREFIX "/${DUALQUAT_PKGCONFIG_DIR}" "/")
  string(REGEX REPLACE "/$" "" DUALQUAT_PC_RELPREFIX "${DUALQUAT_PC_RELPREFIX}")
  configure_file(cmake/dualquat.pc.in "${PROJECT_BINARY_DIR}/dualquat.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/dualquat.pc" DESTINATION "${DUALQUAT_PKGCONFIG_DIR}")
endif()

# Source tarball: cpack --preset source (or cmake --build <dir> --target package_source)
if(DUALQUAT_INSTALL AND PROJECT_IS_TOP_LEVEL)  # never include(CPack) as a subproject
  set(CPACK_PACKAGE_NAME dualquat)
  set(CPACK_GENERATOR TGZ)
  set(CPACK_SOURCE_GENERATOR TGZ)
  set(CPACK_SOURCE_PACKAGE_FILE_NAME "dualquat-${PROJECT_VERSION}")
  set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build/" "/install/" "/CMakeUserPresets\\\\.json$"
                                "/__pycache__/" "\\\\.pyc$")
  include(CPack)
endif()

# API reference (Doxygen, optional): `cmake --build <dir> --target api_docs` writes
# <dir>/api/html/index.html; the CTest test docs.api_reference fails on any Doxygen warning and
# is skipped (exit 77) where Doxygen is missing.
if(PROJECT_IS_TOP_LEVEL)
  find_package(Doxygen QUIET)
  set(DUALQUAT_API_OUT "${PROJECT_BINARY_DIR}/api")
  if(DOXYGEN_FOUND)
    configure_file(docs/api/Doxyfile.in "${PROJECT_BINARY_DIR}/Doxyfile" @ONLY)
    add_custom_target(api_docs
      COMMAND ${CMAKE_COMMAND} -E make_directory "${DUALQUAT_API_OUT}"
      COMMAND "${DOXYGEN_EXECUTABLE}" "${PROJECT_BINARY_DIR}/Doxyfile"
      WORKING_DIRECTORY "${PROJECT_BINARY_DIR}"
      COMMENT "API reference (Doxygen) in ${DUALQUAT_API_OUT}/html"
      VERBATIM)
  endif()
  if(DUALQUAT_BUILD_TESTS)
    if(DOXYGEN_FOUND)
      add_test(NAME docs.api_reference
               COMMAND ${CMAKE_COMMAND} --build "${PROJECT_BINARY_DIR}" --target api_docs)
    else()
      add_test(NAME docs.api_reference COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found")
      set_tests_properties(docs.api_reference PROPERTIES DISABLED TRUE)
    endif()
    set_tests_properties(docs.api_reference PROPERTIES LABELS docs)
  endif()
endif()
