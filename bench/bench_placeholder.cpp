// Placeholder benchmark so the bench target builds; the real benchmark replaces
// this file (delete it then: the real one brings its own main()).
#include <benchmark/benchmark.h>
#include <dualquat/dualquat.hpp>

namespace {

void BM_DualQuaternionProduct(benchmark::State& state) {
    using DQ = dualquat::DualQuaternion<double>;
    DQ a{{0.5, 0.5, 0.5, 0.5}, {0.0, 0.25, -0.5, 0.75}};
    DQ b{{0.0, 1.0, 0.0, 0.0}, {-0.5, 0.0, 1.0, 0.5}};
    for (auto _ : state) {
        benchmark::DoNotOptimize(a);
        benchmark::DoNotOptimize(b);
        DQ c = a * b;  // dualquat::operator* (found by ADL)
        benchmark::DoNotOptimize(c);
    }
}
BENCHMARK(BM_DualQuaternionProduct);

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
