// <dualquat/io.hpp>: operator<< writes the aggregate initializer, with the stream's precision.

#include <limits>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

#include <dualquat/io.hpp>

namespace dq = dualquat;

namespace {

template <class V>
std::string print(const V& v, int precision = 6) {
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

}  // namespace

TEST_SUITE("io") {
    TEST_CASE_TEMPLATE("operator<< writes each type as its aggregate initializer", T, float,
                       double) {
        CHECK(print(dq::Vector3<T>{T(1), T(-2.5), T(0)}) == "{1, -2.5, 0}");
        CHECK(print(dq::Quaternion<T>::identity()) == "{1, 0, 0, 0}");
        // w first, as stored
        CHECK(print(dq::Quaternion<T>{T(0.5), T(1), T(2), T(3)}) == "{0.5, 1, 2, 3}");
        const auto z = dq::from_translation(dq::Vector3<T>{T(2), T(0), T(-4)});
        CHECK(print(z) == "{{1, 0, 0, 0}, {0, 1, 0, -2}}");
        CHECK(print(dq::DualNumber<T>{T(1), T(0.25)}) == "{1, 0.25}");
        CHECK(print(dq::AxisAngle<T>{{T(0), T(0), T(1)}, T(0.5)}) == "{{0, 0, 1}, 0.5}");
        CHECK(print(dq::ScrewParameters<T>{T(1), T(2), {T(0), T(1), T(0)}, {T(0), T(0), T(3)}}) ==
              "{1, 2, {0, 1, 0}, {0, 0, 3}}");
    }

    TEST_CASE_TEMPLATE("operator<< uses the stream's precision: max_digits10 reads back exactly", T,
                       float, double) {
        const auto z = dq::from_axis_angle_translation(dq::Vector3<T>{T(0), T(0.6), T(0.8)}, T(1),
                                                       dq::Vector3<T>{T(0.1), T(1e6), T(-3e-7)});
        // default precision: 6 significant digits
        CHECK(print(dq::Vector3<T>{T(0.1), T(1) / T(3), T(2)}) == "{0.1, 0.333333, 2}");
        // max_digits10: every component reads back bit for bit
        std::istringstream in(print(z, std::numeric_limits<T>::max_digits10));
        T c[8];
        char ch = 0;
        in >> ch >> ch >> c[0] >> ch >> c[1] >> ch >> c[2] >> ch >> c[3] >> ch >> ch >> ch >>
            c[4] >> ch >> c[5] >> ch >> c[6] >> ch >> c[7];
        REQUIRE(in);
        CHECK(dq::DualQuaternion<T>{{c[0], c[1], c[2], c[3]}, {c[4], c[5], c[6], c[7]}} == z);
    }
}
