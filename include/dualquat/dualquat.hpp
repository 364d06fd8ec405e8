#ifndef DUALQUAT_DUALQUAT_HPP
#define DUALQUAT_DUALQUAT_HPP

/// @file
/// @brief Everything of dualquat except the GLM adapter (<dualquat/glm.hpp>).

#include <dualquat/blend.hpp>
#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/interpolation.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/screw.hpp>
#include <dualquat/trajectory.hpp>
#include <dualquat/vector3.hpp>
#include <dualquat/version.hpp>

#endif  // DUALQUAT_DUALQUAT_HPP
