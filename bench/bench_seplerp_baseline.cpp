// The baselines of bench_seplerp.cpp, in a translation unit of their own: GCC's inliner budget is
// per translation unit (inline-unit-growth), and next to the library's always-inline kernels the
// baselines' products stopped being inlined (measured: textbook ScLERP 52 -> 66 ns). A user's
// own implementation would not share a file with ours either.

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_baseline_textbook_sep(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return textbook::sep(in.a[i], in.b[i], in.t[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::seplerp;
    dqbench::add(Row{"seplerp", "textbook"}
                     .as_baseline("textbook SEP: Eq. 1-3, acos SLERP, flip")
                     .frame()
                     .in_section(s),
                 BM_baseline_textbook_sep<float>, BM_baseline_textbook_sep<double>);
}};

}  // namespace
}  // namespace dqbench
