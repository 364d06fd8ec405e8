# The GLM adapter's tests (tests/test_glm.cpp) once more for each other GLM configuration, one
# executable per configuration. (GLM's default configuration is tested in dualquat_tests.)
#
# Why not a second translation unit of dualquat_tests: GLM's configuration macros change the
# definitions of GLM's own classes (GLM_FORCE_QUAT_DATA_WXYZ swaps the members of glm::qua;
# GLM_FORCE_DEFAULT_ALIGNED_GENTYPES redefines glm::defaultp), so two translation units of one
# program that disagree on them break the One Definition Rule. Measured with GCC 12 at -O0 and
# GLM 0.9.9.8, q = (w 1, x 2, y 3, z 4) set by name in each translation unit: the inline
# glm::qua(w, x, y, z) constructor and dualquat::from_glm<float, glm::packed_highp> are weak
# symbols with one mangled name in both objects, the linker keeps the first one, and the other
# translation unit reads w from another slot (from_glm(q).w == 4 or 2, depending on the link
# order). At -O2 the calls were inlined and the bug hid. A test binary mixing configurations
# would therefore test nothing reliably; a separate executable has one definition of everything.

# The doctest main has no GLM in it: one object file for all configurations.
add_library(dualquat_test_main_glm OBJECT ../test_main.cpp)
target_link_libraries(dualquat_test_main_glm PRIVATE doctest::doctest dualquat::warnings)

# <name>: the GLM_FORCE_* macros of the configuration.
set(_dq_glm_configs wxyz precision)
# Storage w first; GLM_ENABLE_EXPERIMENTAL defined by the user (the header must keep it).
set(_dq_glm_defs_wxyz GLM_FORCE_QUAT_DATA_WXYZ GLM_ENABLE_EXPERIMENTAL)
# Other precisions for glm::vec3/quat/mat4 and the other "semantic" switches of GLM 0.9.9.8;
# GLM_FORCE_QUAT_DATA_XYZW is GLM 1.x's switch (storage and constructor order), a no-op here.
set(_dq_glm_defs_precision
    GLM_FORCE_PRECISION_MEDIUMP_FLOAT GLM_FORCE_PRECISION_LOWP_DOUBLE GLM_FORCE_CTOR_INIT
    GLM_FORCE_SIZE_T_LENGTH GLM_FORCE_EXPLICIT_CTOR GLM_FORCE_XYZW_ONLY GLM_FORCE_QUAT_DATA_XYZW)
# Aligned SIMD types as glm::defaultp: needs GLM_FORCE_INTRINSICS, i.e. SSE2 (x86).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  list(APPEND _dq_glm_configs aligned)
  set(_dq_glm_defs_aligned GLM_FORCE_INTRINSICS GLM_FORCE_DEFAULT_ALIGNED_GENTYPES)
endif()

foreach(_cfg IN LISTS _dq_glm_configs)
  set(_exe dualquat_tests_glm_${_cfg})
  add_executable(${_exe} ../test_glm.cpp $<TARGET_OBJECTS:dualquat_test_main_glm>)
  target_link_libraries(${_exe} PRIVATE dualquat::glm doctest::doctest dualquat::warnings)
  target_include_directories(${_exe} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")  # "support/..."
  target_compile_definitions(${_exe} PRIVATE
    DUALQUAT_ASSERT_THROWS ${_dq_glm_defs_${_cfg}} "DUALQUAT_TEST_GLM_CONFIG=\"${_cfg}\"")
  # Prefixed: the TEST_CASE names are those of dualquat_tests.
  doctest_discover_tests(${_exe} TEST_PREFIX "glm_${_cfg}." PROPERTIES LABELS unit)
endforeach()
