// The baselines of bench_screw.cpp, in a translation unit of their own: GCC's inliner budget is
// per translation unit (inline-unit-growth), and next to the library's always-inline kernels the
// baselines' products stopped being inlined (measured: textbook ScLERP 52 -> 66 ns). A user's
// own implementation would not share a file with ours either.

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_baseline_textbook_to_screw(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return textbook::to_screw(in.a[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::screw;
    dqbench::add(Row{"to_screw", "textbook"}
                     .as_baseline("textbook Eq. 11: acos, / sin(theta/2)")
                     .in_section(s),
                 BM_baseline_textbook_to_screw<float>, BM_baseline_textbook_to_screw<double>);
}};

}  // namespace
}  // namespace dqbench
