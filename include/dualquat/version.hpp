// dualquat version. The build reads the three DUALQUAT_VERSION_* lines below
// (single source of truth for CMake's project version): keep their exact form.
#ifndef DUALQUAT_VERSION_HPP
#define DUALQUAT_VERSION_HPP

#if !defined(__cplusplus) || \
    (__cplusplus < 201703L && !(defined(_MSVC_LANG) && _MSVC_LANG >= 201703L))
#error "dualquat requires C++17 or newer (use -std=c++17, or /std:c++17 with /Zc:__cplusplus)"
#endif

#define DUALQUAT_VERSION_MAJOR 0
#define DUALQUAT_VERSION_MINOR 1
#define DUALQUAT_VERSION_PATCH 0

// MAJOR * 10000 + MINOR * 100 + PATCH, usable in #if (0.1.0 -> 100).
#define DUALQUAT_VERSION \
    (DUALQUAT_VERSION_MAJOR * 10000 + DUALQUAT_VERSION_MINOR * 100 + DUALQUAT_VERSION_PATCH)

#endif  // DUALQUAT_VERSION_HPP
