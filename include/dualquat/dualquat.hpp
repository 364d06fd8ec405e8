#ifndef DUALQUAT_DUALQUAT_HPP
#define DUALQUAT_DUALQUAT_HPP

/// @file
/// @brief The value types and their functions: the algebra, conversions, screw parameters,
/// powers, the interpolators, their velocities and the N-way blend. The headers that bring
/// containers, strings or the batch kernels you include yourself: <dualquat/batch.hpp>,
/// <dualquat/skinning.hpp>, <dualquat/trajectory.hpp>, <dualquat/io.hpp>, <dualquat/glm.hpp>.

#include <dualquat/blend.hpp>
#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/interpolation.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/screw.hpp>
#include <dualquat/vector3.hpp>
#include <dualquat/velocity.hpp>
#include <dualquat/version.hpp>

#endif  // DUALQUAT_DUALQUAT_HPP
