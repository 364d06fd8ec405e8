// pow of the canonical relative motion a* (+-b) (w >= 0) to the power t: dualquat::pow against
// the textbook screw power (the article's Eq. 11 + 13).

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_pow(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::pow(in.rel[i], in.t[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::pow;
    dqbench::add(Row{"pow", "dualquat"}.versus("pow/textbook").in_section(s), BM_pow<float>,
                 BM_pow<double>);
}};

}  // namespace
}  // namespace dqbench
