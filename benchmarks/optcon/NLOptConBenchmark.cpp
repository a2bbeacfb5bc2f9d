// One iteration of iLQR and GNMS on the 12-state quadrotor (K = 100, dt = 0.02 s, RK4), with the
// generated linearisation at 1 and 2 threads, split into rollout, linearisation, LQ solve and line
// search; and iLQR with the numerical linearizer on one thread (Quadrotor_K100/ILQR_numerical), as
// a user without code generation runs it, on each Riccati path (0 Eigen, 1 AVX2, 2 AVX-512).
#include <benchmark/benchmark.h>

#include "../../tests/optcon/nloc/QuadrotorProblem.h"
#include "../../tests/optcon/nloc/TestProblems.h"

using namespace ct::optcon;

namespace {
void BM_Iteration(benchmark::State& state) {
    const auto algorithm = static_cast<NLOptConSettings::NLOCP_ALGORITHM>(state.range(0));
    const int threads = static_cast<int>(state.range(1));
    const bool numerical = state.range(2) != 0;
    const int64_t path = state.range(3);
    constexpr int K = 100;
    constexpr double dt = 0.02;
    NLOptConSettings s;
    s.nlocp_algorithm = algorithm;
    s.dt = dt;
    s.integrator = ct::core::RK4;
    s.useSensitivityIntegrator = true;
    s.nThreads = threads;
    s.epsilon = 1e-6;
    s.printSummary = false;
    // A full step every iteration, so that each one does the same work.
    s.lineSearchSettings.type = LineSearchSettings::TYPE::NONE;
    NLOptConSolver<12, 4> solver(
        ct_test::quadrotorProblem<12, 4>(K * dt, numerical ? "" : "ct_bench_quadrotor"), s);
    if (path >= 0) {
        const RiccatiProducts products = path == 0   ? RiccatiProducts::Eigen
                                         : path == 1 ? RiccatiProducts::Avx2Kernels
                                                     : RiccatiProducts::Avx512Kernels;
        auto riccati = std::make_shared<GNRiccatiSolver<12, 4>>();
        try {
            riccati->setMatrixProducts(products);
        } catch (const ct::Error& e) {
            state.SkipWithError(e.what());
            return;
        }
        solver.setLQSolver(riccati);
    }
    solver.setInitialGuess(ct_test::hoverGuess<12, 4>(K, dt));
    double rollout = 0, lin = 0, lq = 0, search = 0;
    for (auto _ : state) {
        solver.runIteration();
        const auto& r = solver.getIterationRecords().back();
        rollout += r.timeRollout;
        lin += r.timeLinearization;
        lq += r.timeLQSolve;
        search += r.timeLineSearch;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["rollout_us"] = 1e6 * rollout / n;
    state.counters["linearize_us"] = 1e6 * lin / n;
    state.counters["lq_us"] = 1e6 * lq / n;
    state.counters["linesearch_us"] = 1e6 * search / n;
    state.counters["cost"] = solver.getCost();
}
}  // namespace

// Arguments: algorithm, threads, numerical linearizer, Riccati path (-1: the solver's default).
BENCHMARK(BM_Iteration)
    ->Name("Quadrotor_K100/ILQR")
    ->Args({NLOptConSettings::ILQR, 1, 0, -1})
    ->Args({NLOptConSettings::ILQR, 2, 0, -1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Iteration)
    ->Name("Quadrotor_K100/GNMS")
    ->Args({NLOptConSettings::GNMS, 1, 0, -1})
    ->Args({NLOptConSettings::GNMS, 2, 0, -1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Iteration)
    ->Name("Quadrotor_K100/ILQR_numerical")
    ->Args({NLOptConSettings::ILQR, 1, 1, 0})
    ->Args({NLOptConSettings::ILQR, 1, 1, 1})
    ->Args({NLOptConSettings::ILQR, 1, 1, 2})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
