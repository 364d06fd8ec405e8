# Dependencies of the dev-only parts (tests, bench, examples); the library itself
# has none. find_package first (distro / vcpkg / conan / CMAKE_PREFIX_PATH), and
# FetchContent as a fallback only when that fails and DUALQUAT_FETCH_DEPS is ON.
# FetchContent_Declare(... FIND_PACKAGE_ARGS) needs CMake >= 3.24, its SYSTEM keyword 3.25.
#
# Knobs: -DDUALQUAT_FETCH_DEPS=OFF (plain find_package(... REQUIRED), never download),
#        -DFETCHCONTENT_TRY_FIND_PACKAGE_MODE=NEVER (always build the deps from source),
#        -DFETCHCONTENT_SOURCE_DIR_GLM=/path (use a local checkout; upper-case name),
#        -DFETCHCONTENT_FULLY_DISCONNECTED=ON (never touch the network).
include(FetchContent)

set(_dq_can_fetch OFF)
if(DUALQUAT_FETCH_DEPS AND NOT CMAKE_VERSION VERSION_LESS 3.25)
  set(_dq_can_fetch ON)
endif()

# Fetched deps must not add their tests/installs to ours (cache variables: some
# of them run under old policies where option() ignores plain variables).
set(DOCTEST_NO_INSTALL ON CACHE BOOL "")
set(DOCTEST_WITH_TESTS OFF CACHE BOOL "")
set(GLM_BUILD_LIBRARY OFF CACHE BOOL "")   # glm >= 1.0 builds a static lib by default
set(GLM_BUILD_TESTS OFF CACHE BOOL "")
set(GLM_BUILD_INSTALL OFF CACHE BOOL "")
set(BENCHMARK_ENABLE_TESTING OFF CACHE BOOL "")
set(BENCHMARK_ENABLE_GTEST_TESTS OFF CACHE BOOL "")
set(BENCHMARK_ENABLE_INSTALL OFF CACHE BOOL "")
set(BENCHMARK_INSTALL_DOCS OFF CACHE BOOL "")
set(BENCHMARK_ENABLE_WERROR OFF CACHE BOOL "")

# Which deps the enabled parts need (tests, bench and glm* examples all use GLM).
set(_dq_deps glm)
if(DUALQUAT_BUILD_TESTS)
  list(APPEND _dq_deps doctest)
endif()
if(DUALQUAT_BUILD_BENCHMARKS)
  list(APPEND _dq_deps benchmark)
endif()

# <name>: min version for find_package, git repo, pinned commit (GIT_SHALLOW needs a tag/branch)
set(_dq_glm_args       ${DUALQUAT_GLM_MIN_VERSION} https://github.com/g-truc/glm.git       8d1fd52e5ab5590e2c81768ace50c72bae28f2ed) # 1.0.3
set(_dq_doctest_args   2.4.9  https://github.com/doctest/doctest.git   1da23a3e8119ec5cce4f9388e91b065e20bf06f5) # v2.4.12 (2.4.11 breaks CMake 4)
set(_dq_benchmark_args 1.7.1  https://github.com/google/benchmark.git  eddb0241389718a23a42db6af5f0164b6e0139af) # v1.9.4

foreach(_dep IN LISTS _dq_deps)
  list(GET _dq_${_dep}_args 0 _ver)
  list(GET _dq_${_dep}_args 1 _repo)
  list(GET _dq_${_dep}_args 2 _tag)
  if(_dq_can_fetch)
    FetchContent_Declare(${_dep}
      GIT_REPOSITORY "${_repo}"
      GIT_TAG        "${_tag}"
      GIT_SHALLOW    FALSE
      SYSTEM                                  # 3.25: their headers are -isystem for us
      FIND_PACKAGE_ARGS ${_ver} CONFIG)
    FetchContent_MakeAvailable(${_dep})
  else()
    find_package(${_dep} ${_ver} CONFIG REQUIRED)
  endif()
  if(${_dep}_SOURCE_DIR)
    message(STATUS "dualquat: ${_dep} fetched into ${${_dep}_SOURCE_DIR}")
  else()
    message(STATUS "dualquat: ${_dep} ${${_dep}_VERSION} found: ${${_dep}_DIR}")
  endif()
endforeach()

# doctest_discover_tests(): the installed package puts doctest.cmake on
# CMAKE_MODULE_PATH in its config file; a fetched source tree has it in scripts/cmake.
if(DUALQUAT_BUILD_TESTS AND doctest_SOURCE_DIR)
  list(APPEND CMAKE_MODULE_PATH "${doctest_SOURCE_DIR}/scripts/cmake")
endif()
