// MPC cycle rate (prepare + feedback of one real-time GNMS iteration) on the 12-state quadrotor
// flying to p = (1, 0.5, 0.3): K = 100 stages of 20 ms, RK4, generated linearisation, 1 and 2
// threads. The plant moves between cycles (RK4 under the policy), as in a closed loop. Counters:
// the MPC's own cycle-time median and 99th percentile (rate_hz_median, rate_hz_p99) and the split
// of the solver iteration into rollout, linearisation, LQ solve and line search. The second
// argument: 1 = the backward pass pipelined behind the linearisation (the default), 0 = after it
// (the baseline; the same numbers, see MultiThreadTest). With the pipeline the phases overlap: the
// linearisation time runs to its last stage, the LQ time is the rest of the backward pass. The
// third: the Riccati pass's products, 0 Eigen's, 1 the AVX2 kernels, 2 the AVX-512 kernels, 3 Auto
// (a path this CPU lacks is reported as skipped).
//
// HyQ: whole-body NMPC of the quadruped (36 states, 12 torques, soft contacts), K = 100 stages of
// 5 ms (0.5 s), one GNMS iteration per cycle on AOT-generated dynamics and Jacobians, closed
// against the templated model on a 10x finer step for 2.5 s (500 cycles; a 0.3 m/s sideways push
// at 0.5 s). The MPC's stages are explicit Euler (the default; rk4:1 for RK4). One benchmark
// iteration is the whole closed loop; the counters are the medians over its cycles.
// products: the Riccati pass on 0 Eigen's products (the baseline in the same run), 1 the AVX2
// kernels, 2 the AVX-512 kernels, 3 Auto (the widest the CPU has). HyQ_MPC_K100/constrained_jump:
// the squat jump under torque and joint limits and friction cones (below), against the
// unconstrained NMPC in the same run.
#include <benchmark/benchmark.h>
#include <ct/models/HyQClosedLoop.h>
#include <ct/optcon/mpc/MPC.h>

#include "../../tests/optcon/nloc/QuadrotorProblem.h"
#include "../../tests/optcon/nloc/TestProblems.h"

using namespace ct::optcon;

namespace {
RiccatiProducts productsOf(int64_t arg) {
    return arg == 0   ? RiccatiProducts::Eigen
           : arg == 1 ? RiccatiProducts::Avx2Kernels
           : arg == 2 ? RiccatiProducts::Avx512Kernels
                      : RiccatiProducts::Auto;
}

// Skips the benchmark (true) where the CPU lacks the products asked for.
bool skipUnsupported(benchmark::State& state, RiccatiProducts products) {
    const bool unsupported = (products == RiccatiProducts::Avx2Kernels &&
                              !smallkernels::supported(smallkernels::KernelIsa::Avx2)) ||
                             (products == RiccatiProducts::Avx512Kernels &&
                              !smallkernels::supported(smallkernels::KernelIsa::Avx512));
    if (unsupported)
        state.SkipWithError("this CPU does not run these kernels");
    return unsupported;
}

void BM_QuadrotorMpcCycle(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    constexpr int K = 100;
    constexpr double dt = 0.02;
    NLOptConSettings s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, dt);
    s.max_iterations = 1;
    s.nThreads = threads;
    s.pipelineBackwardPass = state.range(1) != 0;
    MPC<NLOptConSolver<12, 4>> mpc(
        ct_test::quadrotorProblem<12, 4>(K * dt, "ct_bench_mpc_quadrotor"), s);
    const RiccatiProducts products = productsOf(state.range(2));
    if (skipUnsupported(state, products))
        return;
    if (products != RiccatiProducts::Auto) {
        auto riccati = std::make_shared<GNRiccatiSolver<12, 4>>();
        riccati->setMatrixProducts(products);
        mpc.getSolver().setLQSolver(riccati);
    }
    mpc.setInitialGuess(ct_test::hoverGuess<12, 4>(K, dt));
    ct_test::QuadrotorSystem<double, 12, 4> plant;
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
    ->ArgNames({"threads", "pipelined", "products"})
    ->Args({1, 0, 0})
    ->Args({1, 0, 1})
    ->Args({1, 0, 2})
    ->Args({2, 0, 3})
    ->Args({2, 1, 0})
    ->Args({2, 1, 3})
    ->Iterations(500)
    ->Unit(benchmark::kMicrosecond);

namespace {
//! The closed loop's rates and the medians of the iteration's phases.
void recordClosedLoop(benchmark::State& state, const ct::models::HyQClosedLoop::Result& r) {
    state.counters["rate_hz_median"] = r.rateHzMedian;
    state.counters["rate_hz_p99"] = r.rateHzP99;
    state.counters["rollout_us"] = 1e6 * r.rolloutMedian;
    state.counters["linearize_us"] = 1e6 * r.linearizationMedian;
    state.counters["lq_us"] = 1e6 * r.lqSolveMedian;
}

void BM_HyQMpcClosedLoop(benchmark::State& state) {
    ct::models::HyQNmpcSettings settings;
    settings.nThreads = static_cast<int>(state.range(0));
    settings.pipelineBackwardPass = state.range(1) != 0;
    settings.integrator = state.range(2) != 0 ? ct::core::RK4 : ct::core::EULER;
    settings.riccatiProducts = productsOf(state.range(3));
    if (skipUnsupported(state, settings.riccatiProducts))
        return;
    const ct::models::HyQNmpc nmpc(settings);
    ct::models::HyQScenario scenario;
    scenario.duration = 2.5;
    scenario.pushTime = 0.5;
    scenario.squatEnd = scenario.squatStart;  // stand and push only
    ct::models::HyQClosedLoop loop(nmpc, scenario);
    ct::models::HyQClosedLoop::Result r;
    for (auto _ : state)
        r = loop.run();
    recordClosedLoop(state, r);
    state.counters["cycle_us_median"] = 1e6 / r.rateHzMedian;
    state.counters["linesearch_us"] = 1e6 * r.lineSearchMedian;
    state.counters["max_base_error_mm"] = 1e3 * r.maxBaseError;
    state.counters["missed_deadlines"] = r.missedDeadlines;
    state.counters["failures"] = r.failures;
}
}  // namespace

BENCHMARK(BM_HyQMpcClosedLoop)
    ->Name("HyQ_MPC_K100/GNMS_RTI_closed_loop")
    ->ArgNames({"threads", "pipelined", "rk4", "products"})
    ->Args({1, 0, 0, 0})
    ->Args({1, 0, 0, 1})
    ->Args({1, 0, 0, 2})
    ->Args({2, 0, 0, 3})
    ->Args({2, 1, 0, 0})
    ->Args({2, 1, 0, 1})
    ->Args({2, 1, 0, 2})
    ->Args({1, 0, 1, 3})
    ->Args({2, 1, 1, 3})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

namespace {
// The squat jump with the robot's limits (example_hyq_nmpc's "limited" task): constraints:0 is the
// unconstrained NMPC on the same scenario (the baseline of the same run), constraints:1 adds a
// 75 Nm torque limit (below the unconstrained jump's peak of about 93 Nm), 2 also the URDF's joint
// limits, 3 also the soft friction cones. The LQ column is then the interior point's solve.
// pipelined:0 runs the interior point after the linearisation instead of stage-wise behind it.
void BM_HyQMpcConstrained(benchmark::State& state) {
    ct::models::HyQNmpcSettings settings;
    settings.nThreads = static_cast<int>(state.range(0));
    const int level = static_cast<int>(state.range(1));
    settings.torqueLimits = level >= 1;
    settings.torqueLimit = 75.0;
    settings.jointLimits = level >= 2;
    settings.frictionCone = level >= 3;
    settings.pipelineBackwardPass = state.range(2) != 0;
    const ct::models::HyQNmpc nmpc(settings);
    ct::models::HyQScenario scenario;
    scenario.duration = 2.5;
    scenario.pushTime = -1.0;
    scenario.squatStart = 0.3;
    scenario.squatEnd = scenario.jumpTime = 1.0;
    scenario.squatDepth = 0.1;
    ct::models::HyQClosedLoop loop(nmpc, scenario);
    ct::models::HyQClosedLoop::Result r;
    for (auto _ : state)
        r = loop.run();
    recordClosedLoop(state, r);
    state.counters["max_torque_nm"] = r.maxTorque;
    state.counters["torque_violation_nm"] = r.maxTorqueViolation;
    state.counters["flight_ms"] = 1e3 * r.longestFlight;
    state.counters["failures"] = r.failures;
}
}  // namespace

BENCHMARK(BM_HyQMpcConstrained)
    ->Name("HyQ_MPC_K100/constrained_jump")
    ->ArgNames({"threads", "constraints", "pipelined"})
    ->Args({1, 0, 1})
    ->Args({1, 1, 1})
    ->Args({1, 3, 1})
    ->Args({2, 0, 1})
    ->Args({2, 1, 1})
    ->Args({2, 2, 1})
    ->Args({2, 3, 1})
    ->Args({2, 1, 0})
    ->Args({2, 3, 0})
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(false)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
