// The four batch pair kernels and their scalar functions behind one signature (beta for
// kenlerp only): tests/test_batch.cpp and tests/test_dispatch.cpp.
#ifndef DUALQUAT_TEST_BATCH_OPS_HPP
#define DUALQUAT_TEST_BATCH_OPS_HPP

#include <cstddef>

#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>

namespace dualquat_test {

enum class Op { sclerp, seplerp, dlb, kenlerp };
inline constexpr Op all_ops[] = {Op::sclerp, Op::seplerp, Op::dlb, Op::kenlerp};
inline const char* op_name(Op op) {
    switch (op) {
        case Op::sclerp:
            return "sclerp";
        case Op::seplerp:
            return "seplerp";
        case Op::dlb:
            return "dlb";
        case Op::kenlerp:
            return "kenlerp";
    }
    return "?";
}
template <class T>
::dualquat::DualQuaternion<T> scalar_op(Op op, const ::dualquat::DualQuaternion<T>& a,
                                        const ::dualquat::DualQuaternion<T>& b, T t, T beta) {
    switch (op) {
        case Op::sclerp:
            return ::dualquat::sclerp(a, b, t);
        case Op::seplerp:
            return ::dualquat::seplerp(a, b, t);
        case Op::dlb:
            return ::dualquat::dlb(a, b, t);
        case Op::kenlerp:
            return ::dualquat::kenlerp(a, b, t, beta);
    }
    return {};
}
/// The public batch function for op; `t` a pointer (t per element) or a value (one t).
template <class T, class TArg>
void batch_op(Op op, const ::dualquat::DualQuaternion<T>* a, const ::dualquat::DualQuaternion<T>* b,
              TArg t, T beta, ::dualquat::DualQuaternion<T>* out, std::size_t n) {
    switch (op) {
        case Op::sclerp:
            return ::dualquat::batch::sclerp(a, b, t, out, n);
        case Op::seplerp:
            return ::dualquat::batch::seplerp(a, b, t, out, n);
        case Op::dlb:
            return ::dualquat::batch::dlb(a, b, t, out, n);
        case Op::kenlerp:
            return ::dualquat::batch::kenlerp(a, b, t, beta, out, n);
    }
}

}  // namespace dualquat_test

#endif  // DUALQUAT_TEST_BATCH_OPS_HPP
