// The baselines of bench_pow.cpp, in a translation unit of their own: GCC's inliner budget is
// per translation unit (inline-unit-growth), and next to the library's always-inline kernels the
// baselines' products stopped being inlined (measured: textbook ScLERP 52 -> 66 ns). A user's
// own implementation would not share a file with ours either.

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_baseline_textbook_pow(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return textbook::pow(in.rel[i], in.t[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::pow;
    dqbench::add(Row{"pow", "textbook"}.as_baseline("textbook power: Eq. 11 + 13").in_section(s),
                 BM_baseline_textbook_pow<float>, BM_baseline_textbook_pow<double>);
}};

}  // namespace
}  // namespace dqbench
