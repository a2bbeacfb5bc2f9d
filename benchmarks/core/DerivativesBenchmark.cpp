// Time per Jacobian of numerical differences, Eigen AD and generated code (the paper's Table 1),
// for a 12-state quadrotor (16 inputs x, u) and a 36-state function with long dependency chains.
#include <benchmark/benchmark.h>
#include <ct/core/core.h>
#include <unistd.h>

#include <chrono>

#include <cstdlib>
#include "../../tests/core/derivatives/ReferenceFunctions.h"

using namespace ct::core;
using ct_test::LongChain;
using ct_test::Quadrotor;

namespace {
std::string freshCacheDir() {
    char tmpl[] = "/tmp/ct-bench-cache-XXXXXX";
    const char* dir = ::mkdtemp(tmpl);
    return dir ? dir : "/tmp/ct-bench-cache";
}

template <int IN, int OUT, typename F>
void BM_NumDiff(benchmark::State& state) {
    DerivativesNumDiff<IN, OUT> d(
        [](const Eigen::Matrix<double, IN, 1>& x, Eigen::Matrix<double, OUT, 1>& y) { F{}(x, y); });
    const Eigen::Matrix<double, IN, 1> x = Eigen::Matrix<double, IN, 1>::Constant(0.3);
    DerivativesAD<IN, OUT> ref(F{});
    const Eigen::Matrix<double, OUT, IN> Jref = ref.jacobian(x);
    for (auto _ : state)
        benchmark::DoNotOptimize(d.jacobian(x).data());
    state.counters["max_error_vs_AD"] = (d.jacobian(x) - Jref).cwiseAbs().maxCoeff();
}

template <int IN, int OUT, typename F>
void BM_AD(benchmark::State& state) {
    DerivativesAD<IN, OUT> d(F{});
    const Eigen::Matrix<double, IN, 1> x = Eigen::Matrix<double, IN, 1>::Constant(0.3);
    for (auto _ : state)
        benchmark::DoNotOptimize(d.jacobian(x).data());
}

template <int IN, int OUT, typename F>
void BM_Codegen(benchmark::State& state) {
    codegen::JitSettings settings;
    settings.cacheDir = freshCacheDir();  // a real compile, not a cache hit
    const auto t0 = std::chrono::steady_clock::now();
    DerivativesCodegen<IN, OUT> d(F{}, IN, OUT,
                                  static_cast<codegen::DifferentiationMode>(state.range(0)), false);
    const auto t1 = std::chrono::steady_clock::now();
    d.compileJIT("ct_bench", settings);
    const auto t2 = std::chrono::steady_clock::now();
    const Eigen::Matrix<double, IN, 1> x = Eigen::Matrix<double, IN, 1>::Constant(0.3);
    DerivativesAD<IN, OUT> ref(F{});
    for (auto _ : state)
        benchmark::DoNotOptimize(d.jacobian(x).data());
    state.counters["max_error_vs_AD"] = (d.jacobian(x) - ref.jacobian(x)).cwiseAbs().maxCoeff();
    state.counters["trace_and_diff_s"] = std::chrono::duration<double>(t1 - t0).count();
    state.counters["jit_compile_s"] = std::chrono::duration<double>(t2 - t1).count();
    state.counters["graph_nodes"] = static_cast<double>(d.graphSize());
}
}  // namespace

BENCHMARK(BM_NumDiff<16, 12, Quadrotor>)->Name("Quadrotor12/numdiff_central");
BENCHMARK(BM_AD<16, 12, Quadrotor>)->Name("Quadrotor12/AD");
// Arg: 1 = forward mode, 2 = reverse mode on the graph (codegen::DifferentiationMode).
BENCHMARK(BM_Codegen<16, 12, Quadrotor>)
    ->Name("Quadrotor12/codegen_forward")
    ->Arg(1)
    ->Iterations(200000);
BENCHMARK(BM_Codegen<16, 12, Quadrotor>)
    ->Name("Quadrotor12/codegen_reverse")
    ->Arg(2)
    ->Iterations(200000);
BENCHMARK(BM_NumDiff<48, 36, LongChain>)->Name("Chain36/numdiff_central");
BENCHMARK(BM_AD<48, 36, LongChain>)->Name("Chain36/AD");
BENCHMARK(BM_Codegen<48, 36, LongChain>)
    ->Name("Chain36/codegen_forward")
    ->Arg(1)
    ->Iterations(50000);
BENCHMARK(BM_Codegen<48, 36, LongChain>)
    ->Name("Chain36/codegen_reverse")
    ->Arg(2)
    ->Iterations(50000);

BENCHMARK_MAIN();
