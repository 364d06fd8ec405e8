#ifndef DUALQUAT_IO_HPP
#define DUALQUAT_IO_HPP

/// @file
/// @brief `operator<<` for Vector3, Quaternion, DualQuaternion, DualNumber, AxisAngle and
/// ScrewParameters: for logs, test failures and debugging.
///
/// Not part of the umbrella header `<dualquat/dualquat.hpp>`, so that code which never prints
/// does not pay for `<ostream>` (a large header: the compile time of every translation unit
/// that includes it). Include it where you print.
///
/// The format is the aggregate initializer of the value, so that a printed pose can be pasted
/// back into code: `{1, 0, 0}`, `{w, x, y, z}` (w first, as stored), `{{r.w, r.x, r.y, r.z},
/// {d.w, d.x, d.y, d.z}}`. The numbers use the stream's own flags and precision (default 6
/// significant digits; `os.precision(std::numeric_limits<T>::max_digits10)` prints values that
/// read back exactly).

#include <ostream>

#include <dualquat/conversions.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/screw.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {
inline namespace DUALQUAT_ABI {

/// @brief Writes `{x, y, z}`.
/// @param os the stream.
/// @param v the value.
/// @return os.
template <class T>
std::ostream& operator<<(std::ostream& os, const Vector3<T>& v) {
    return os << '{' << v.x << ", " << v.y << ", " << v.z << '}';
}

/// @brief Writes `{w, x, y, z}` (w first, as stored).
/// @param os the stream.
/// @param q the value.
/// @return os.
template <class T>
std::ostream& operator<<(std::ostream& os, const Quaternion<T>& q) {
    return os << '{' << q.w << ", " << q.x << ", " << q.y << ", " << q.z << '}';
}

/// @brief Writes `{{r.w, r.x, r.y, r.z}, {d.w, d.x, d.y, d.z}}` (real, then dual part; the
/// translation is translation(z), not printed: it is not stored).
/// @param os the stream.
/// @param z the value.
/// @return os.
template <class T>
std::ostream& operator<<(std::ostream& os, const DualQuaternion<T>& z) {
    return os << '{' << z.real << ", " << z.dual << '}';
}

/// @brief Writes `{real, dual}`.
/// @param os the stream.
/// @param n the value.
/// @return os.
template <class T>
std::ostream& operator<<(std::ostream& os, const DualNumber<T>& n) {
    return os << '{' << n.real << ", " << n.dual << '}';
}

/// @brief Writes `{{axis.x, axis.y, axis.z}, angle}`.
/// @param os the stream.
/// @param a the value.
/// @return os.
template <class T>
std::ostream& operator<<(std::ostream& os, const AxisAngle<T>& a) {
    return os << '{' << a.axis << ", " << a.angle << '}';
}

/// @brief Writes `{angle, distance, {direction}, {moment}}`.
/// @param os the stream.
/// @param s the value.
/// @return os.
template <class T>
std::ostream& operator<<(std::ostream& os, const ScrewParameters<T>& s) {
    return os << '{' << s.angle << ", " << s.distance << ", " << s.direction << ", " << s.moment
              << '}';
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_IO_HPP
