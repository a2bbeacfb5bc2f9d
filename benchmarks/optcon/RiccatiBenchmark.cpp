// The Riccati backward pass of GNRiccatiSolver: n = 36, m = 12 (the quadruped's sizes), time per
// stage and achieved GFLOP/s (with Eigen's GEMM in the same build as the reference), and the time
// against the horizon K (it must stay linear). The paths: Eigen's products, the AVX2 + FMA and the
// AVX-512 small-matrix kernels, each forced (RiccatiProducts), in the same run; Auto takes the
// widest kernels the CPU has from n = 12 on. A path this CPU lacks is reported as skipped.
#include <benchmark/benchmark.h>
#include <ct/optcon/lq/GNRiccatiSolver.h>

#include <immintrin.h>

#include <random>

#include "TimeInvariantLQ.h"

using namespace ct::optcon;

namespace {
template <int N, int M>
std::shared_ptr<LQOCProblem<N, M>> makeProblem(int K, int n, int m) {
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    auto rnd = [&](int r, int c) {
        return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return d(gen); }).eval();
    };
    auto p = std::make_shared<LQOCProblem<N, M>>(K, n, m);
    const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) + 0.05 * rnd(n, n);
    const Eigen::MatrixXd B = 0.1 * rnd(n, m);
    ct_bench::fillTimeInvariant(*p, A, B, rnd);
    return p;
}

// Multiply-adds of one backward stage, counted from the products in GNRiccatiSolver::solve
// (unregularised H, the default here): S*A (n^3), the lower triangle of A'(SA) (n^3 / 2), S*B,
// B'(SA) (n^2 m each), B'(SB) (n m^2), the Cholesky (m^3/6) and its solve for L (n m^2), the lower
// triangle of L'G (n^2 m / 2); 2 flops per multiply-add.
double flopsPerStage(double n, double m) {
    return 2.0 * (1.5 * n * n * n + 2.5 * n * n * m + 2 * n * m * m + m * m * m / 6.0);
}

// The backward pass of K stages at n x m, with the stage products chosen.
template <int N, int M>
void runBackwardPass(benchmark::State& state, int K, int n, int m, RiccatiProducts products) {
    auto p = makeProblem<N, M>(K, n, m);
    GNRiccatiSolver<N, M> solver;
    try {
        solver.setMatrixProducts(products);
    } catch (const ct::Error& e) {
        state.SkipWithError(e.what());
        return;
    }
    solver.setProblem(p);
    state.SetLabel(solver.usesSmallMatrixKernels()
                       ? std::string(smallkernels::isaName(solver.smallMatrixKernels().isa())) +
                             " kernels"
                       : std::string("Eigen products"));
    for (auto _ : state) {
        solver.solve();
        benchmark::DoNotOptimize(solver.get_lv()[0].data());
        benchmark::ClobberMemory();
    }
    state.counters["ns_per_stage"] = benchmark::Counter(
        static_cast<double>(K) * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["GFLOPs"] = benchmark::Counter(flopsPerStage(n, m) * K * 1e-9,
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

// The benchmark argument "path": 0 Eigen's products, 1 the AVX2 kernels, 2 the AVX-512 kernels,
// 3 Auto.
RiccatiProducts pathOf(int64_t arg) {
    return arg == 0   ? RiccatiProducts::Eigen
           : arg == 1 ? RiccatiProducts::Avx2Kernels
           : arg == 2 ? RiccatiProducts::Avx512Kernels
                      : RiccatiProducts::Auto;
}

template <int N, int M>
void BM_RiccatiBackward(benchmark::State& state) {
    runBackwardPass<N, M>(state, static_cast<int>(state.range(1)), 36, 12, pathOf(state.range(0)));
}

// The quadrotor's sizes (n = 12, m = 4, where Auto starts to take the kernels), K = 100.
template <int N, int M>
void BM_RiccatiQuadrotorSizes(benchmark::State& state) {
    runBackwardPass<N, M>(state, 100, 12, 4, pathOf(state.range(0)));
}

// The same-run reference for the achieved rate: Eigen's dense product C = A B of n x n matrices
// in the same build (36: the pass's own size; 256: large enough for Eigen's GEMM to approach
// what this build can reach).
void BM_ReferenceGemm(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n), B = Eigen::MatrixXd::Random(n, n);
    Eigen::MatrixXd C(n, n);
    for (auto _ : state) {
        C.noalias() = A * B;
        benchmark::DoNotOptimize(C.data());
        benchmark::ClobberMemory();
    }
    state.counters["GFLOPs"] =
        benchmark::Counter(2.0 * n * n * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// The small-matrix kernels of one instruction set (second argument: 1 AVX2, 2 AVX-512) on the same
// product, C = A B of n x n matrices.
void BM_ReferenceSmallGemm(benchmark::State& state) {
    const auto isa =
        state.range(1) == 1 ? smallkernels::KernelIsa::Avx2 : smallkernels::KernelIsa::Avx512;
    if (!smallkernels::supported(isa)) {
        state.SkipWithError("this CPU does not run these kernels");
        return;
    }
    const smallkernels::Kernels kernels(isa);
    const int n = static_cast<int>(state.range(0));
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n), B = Eigen::MatrixXd::Random(n, n);
    Eigen::MatrixXd C(n, n);
    for (auto _ : state) {
        kernels.multiply(n, n, n, A.data(), n, B.data(), n, C.data(), n, false, false);
        benchmark::DoNotOptimize(C.data());
        benchmark::ClobberMemory();
    }
    state.counters["GFLOPs"] =
        benchmark::Counter(2.0 * n * n * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// The core's peak double-precision rate, measured: 16 independent AVX-512 FMA chains (enough to
// hide the FMA latency), 16 flops each. Compiled for AVX-512 whatever the build's flags and run
// only where the CPU has it, so that a portable build reports the peak it is not using.
// noinline, and n laundered per call, so that the loop is not hoisted out of the timing loop.
__attribute__((target("avx512f,fma"), noinline)) double fmaPeakKernel(long n) {
    __m512d acc[16];
    for (int i = 0; i < 16; ++i)
        acc[i] = _mm512_set1_pd(1.0 + i * 1e-3);
    const __m512d a = _mm512_set1_pd(0.999999), b = _mm512_set1_pd(1e-7);
    for (long k = 0; k < n; ++k) {
#pragma GCC unroll 16
        for (int i = 0; i < 16; ++i)
            acc[i] = _mm512_fmadd_pd(acc[i], a, b);
    }
    alignas(64) double lanes[8];
    double sum = 0.0;
    for (int i = 0; i < 16; ++i) {
        _mm512_store_pd(lanes, acc[i]);
        for (double v : lanes)
            sum += v;
    }
    return sum;
}

void BM_ReferencePeak(benchmark::State& state) {
    if (!__builtin_cpu_supports("avx512f")) {
        state.SkipWithError("no AVX-512 on this CPU");
        return;
    }
    const long n = 100000;
    for (auto _ : state) {
        long iterations = n;
        benchmark::DoNotOptimize(iterations);
        benchmark::DoNotOptimize(fmaPeakKernel(iterations));
    }
    state.counters["GFLOPs"] =
        benchmark::Counter(16.0 * 16.0 * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}
}  // namespace

BENCHMARK(BM_ReferencePeak)->Name("Reference/peak_fma_avx512");
BENCHMARK(BM_ReferenceGemm)->Name("Reference/gemm")->Arg(36)->Arg(256);
BENCHMARK(BM_ReferenceSmallGemm)
    ->Name("Reference/smallgemm")
    ->ArgNames({"n", "isa"})
    ->ArgsProduct({{36, 256}, {1, 2}});
BENCHMARK(BM_RiccatiBackward<36, 12>)
    ->Name("Riccati_n36_m12/fixed")
    ->ArgNames({"path", "K"})
    ->ArgsProduct({{0, 1, 2}, {100}});
BENCHMARK(BM_RiccatiBackward<Eigen::Dynamic, Eigen::Dynamic>)
    ->Name("Riccati_n36_m12/dynamic")
    ->ArgNames({"path", "K"})
    ->ArgsProduct({{0, 1, 2}, {100}});
BENCHMARK(BM_RiccatiQuadrotorSizes<12, 4>)
    ->Name("Riccati_n12_m4_K100/fixed")
    ->ArgName("path")
    ->DenseRange(0, 2);
BENCHMARK(BM_RiccatiQuadrotorSizes<Eigen::Dynamic, Eigen::Dynamic>)
    ->Name("Riccati_n12_m4_K100/dynamic")
    ->ArgName("path")
    ->DenseRange(0, 2);
BENCHMARK(BM_RiccatiBackward<Eigen::Dynamic, Eigen::Dynamic>)
    ->Name("Riccati_n36_m12/dynamic_auto")
    ->ArgNames({"path", "K"})
    ->ArgsProduct({{3}, {10, 100, 1000, 10000}});

BENCHMARK_MAIN();
