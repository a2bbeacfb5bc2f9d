// Time per Jacobian of numerical differences, Eigen AD, generated code and hand-written analytic
// Jacobians (the paper's Table 1), for a 12-state quadrotor (16 inputs x, u) and a 36-state
// function with long dependency chains. Every engine reports its largest difference to the
// hand-written Jacobian, which is the baseline of benchmarks/ratios.py.
#include <benchmark/benchmark.h>
#include <ct/core/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

#include "../../tests/core/derivatives/AnalyticJacobians.h"
#include "../../tests/core/derivatives/ReferenceFunctions.h"

using namespace ct::core;
using ct_test::LongChain;
using ct_test::LongChainJacobian;
using ct_test::Quadrotor;
using ct_test::QuadrotorJacobian;

namespace {
std::string freshCacheDir() {
    char tmpl[] = "/tmp/ct-bench-cache-XXXXXX";
    const char* dir = ::mkdtemp(tmpl);
    return dir ? dir : "/tmp/ct-bench-cache";
}

template <int IN>
Eigen::Matrix<double, IN, 1> benchPoint() {
    return Eigen::Matrix<double, IN, 1>::Constant(0.3);
}

// The hand-written Jacobian of F (the accuracy reference of every engine).
template <typename F>
struct AnalyticOf;
template <>
struct AnalyticOf<Quadrotor> {
    using type = QuadrotorJacobian;
};
template <>
struct AnalyticOf<LongChain> {
    using type = LongChainJacobian;
};

template <int IN, int OUT, typename F>
double maxErrorVsAnalytic(const Eigen::Matrix<double, OUT, IN>& J) {
    Eigen::Matrix<double, OUT, IN> Jref;
    typename AnalyticOf<F>::type{}(benchPoint<IN>(), Jref);
    return (J - Jref).cwiseAbs().maxCoeff();
}

template <int IN, int OUT, typename F>
void BM_HandWritten(benchmark::State& state) {
    const typename AnalyticOf<F>::type jacobian;
    Eigen::Matrix<double, IN, 1> x = benchPoint<IN>();
    Eigen::Matrix<double, OUT, IN> J;
    for (auto _ : state) {
        // x "changes" every iteration so the call cannot be hoisted; J escapes so every entry
        // must be stored.
        benchmark::DoNotOptimize(x);
        jacobian(x, J);
        benchmark::DoNotOptimize(J);
        benchmark::ClobberMemory();
    }
    state.counters["max_error_vs_analytic"] = maxErrorVsAnalytic<IN, OUT, F>(J);
}

template <int IN, int OUT, typename F>
void BM_NumDiff(benchmark::State& state) {
    DerivativesNumDiff<IN, OUT> d(
        [](const Eigen::Matrix<double, IN, 1>& x, Eigen::Matrix<double, OUT, 1>& y) { F{}(x, y); });
    const Eigen::Matrix<double, IN, 1> x = benchPoint<IN>();
    for (auto _ : state)
        benchmark::DoNotOptimize(d.jacobian(x).data());
    state.counters["max_error_vs_analytic"] = maxErrorVsAnalytic<IN, OUT, F>(d.jacobian(x));
}

template <int IN, int OUT, typename F>
void BM_AD(benchmark::State& state) {
    DerivativesAD<IN, OUT> d(F{});
    const Eigen::Matrix<double, IN, 1> x = benchPoint<IN>();
    for (auto _ : state)
        benchmark::DoNotOptimize(d.jacobian(x).data());
    state.counters["max_error_vs_analytic"] = maxErrorVsAnalytic<IN, OUT, F>(d.jacobian(x));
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
    const Eigen::Matrix<double, IN, 1> x = benchPoint<IN>();
    for (auto _ : state)
        benchmark::DoNotOptimize(d.jacobian(x).data());
    state.counters["max_error_vs_analytic"] = maxErrorVsAnalytic<IN, OUT, F>(d.jacobian(x));
    state.counters["trace_and_diff_s"] = std::chrono::duration<double>(t1 - t0).count();
    state.counters["jit_compile_s"] = std::chrono::duration<double>(t2 - t1).count();
    state.counters["graph_nodes"] = static_cast<double>(d.graphSize());
}
}  // namespace

BENCHMARK(BM_HandWritten<16, 12, Quadrotor>)->Name("Quadrotor12/hand_written");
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
BENCHMARK(BM_HandWritten<48, 36, LongChain>)->Name("Chain36/hand_written");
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
