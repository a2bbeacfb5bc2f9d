// MPC cycle rate (prepare + feedback of one real-time GNMS iteration) on the 12-state quadrotor
// flying to p = (1, 0.5, 0.3): K = 100 stages of 20 ms, RK4, generated linearisation, 1 and 2
// threads. The plant moves between cycles (RK4 under the policy), as in a closed loop. Counters:
// the MPC's own cycle-time median and 99th percentile (rate_hz_median, rate_hz_p99) and the split
// of the solver iteration into rollout, linearisation, LQ solve and line search.
#include <benchmark/benchmark.h>
#include <ct/optcon/mpc/MPC.h>

#include "../../tests/optcon/nloc/TestProblems.h"

using namespace ct::optcon;

namespace {
void BM_QuadrotorMpcCycle(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    constexpr int K = 100;
    constexpr double dt = 0.02;
    NLOptConSettings s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, dt);
    s.max_iterations = 1;
    s.nThreads = threads;
    MPC<NLOptConSolver<12, 4>> mpc(ct_test::quadrotorProblem(K * dt, "ct_bench_mpc_quadrotor"), s);
    mpc.setInitialGuess(ct_test::hoverGuess(K, dt));
    ct_test::QuadrotorSystem<double> plant;
    Eigen::Matrix<double, 12, 1> x = Eigen::Matrix<double, 12, 1>::Zero();
    ct::core::StateFeedbackController<12, 4> policy;
    double t = 0.0, tPolicy = 0.0, rollout = 0, lin = 0, lq = 0, search = 0;
    for (auto _ : state) {
        mpc.prepareIteration(t);
        mpc.finishIteration(x, t, policy, tPolicy);
        state.PauseTiming();
        const auto& r = mpc.getSolver().getIterationRecords().back();
        rollout += r.timeRollout;
        lin += r.timeLinearization;
        lq += r.timeLQSolve;
        search += r.timeLineSearch;
        // One cycle of the plant under the policy (explicit Euler substeps are enough here).
        for (int i = 0; i < 10; ++i) {
            Eigen::Vector4d u;
            policy.computeControl(x, t + i * dt / 10 - tPolicy, u);
            Eigen::Matrix<double, 12, 1> dx;
            plant.computeControlledDynamics(x, 0.0, u, dx);
            x += dt / 10 * dx;
        }
        t += dt;
        state.ResumeTiming();
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["rate_hz_median"] = 1.0 / mpc.timings().percentile(0.5);
    state.counters["rate_hz_p99"] = 1.0 / mpc.timings().percentile(0.99);
    state.counters["rollout_us"] = 1e6 * rollout / n;
    state.counters["linearize_us"] = 1e6 * lin / n;
    state.counters["lq_us"] = 1e6 * lq / n;
    state.counters["linesearch_us"] = 1e6 * search / n;
    state.counters["failures"] = mpc.numFailures();
}
}  // namespace

BENCHMARK(BM_QuadrotorMpcCycle)
    ->Name("Quadrotor_MPC_K100/GNMS_RTI")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(500)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
