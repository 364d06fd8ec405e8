#include <dualquat/dualquat.hpp>

#include "poses.hpp"

namespace abi_test {
DQ plain_normalize(const DQ& z) { return dualquat::normalize(z); }
DQ plain_dlb(const DQ& a, const DQ& b, double t) { return dualquat::dlb(a, b, t); }
}  // namespace abi_test
