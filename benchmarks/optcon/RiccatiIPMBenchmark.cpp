// RiccatiIPMSolver (Mehrotra predictor-corrector, one stabilised Riccati factorisation per
// iteration) against one unconstrained Riccati pass on the same problem, at dynamic sizes (the
// instantiation compiled into libct_optcon): n = 36, m = 12 (the quadruped's sizes) with K = 10,
// 100, 1000, and n = 12, m = 4 (the quadrotor's) with K = 100.
//
// The problem: A = 0.99 * the Cayley transform of a random skew matrix (stable, well scaled),
// B = 0.1 * random, Q = I, R = I, random gradients; box bounds on every input and on the first
// n / 2 states at stages 1..K, placed around the free rollout (du = 0, which satisfies them, so
// the problem is feasible) half-way towards the unconstrained solution, so that many of them bind.
// Solved to the default tolerances (1e-8).
//
// Rows, for each case:
//   .../ipm_solve/K      one cold IPM solve (the row's time). Counters: iterations, the IPM
//                        iterations; us_per_iteration, the solve time over them; riccati_us, one
//                        unconstrained pass timed in the same run (as the riccati_pass row);
//                        iteration_over_riccati, us_per_iteration / riccati_us;
//                        active_state_bounds, the state bounds held with equality (within 1e-6)
//                        at the solution (of (n / 2) K).
//   .../riccati_pass/K   the baseline: GNRiccatiSolver solve() + computeStatesAndControls() on the
//                        same problem without its constraints, default products (the AVX-512
//                        small-matrix kernels where the CPU has them), unstabilised recursion.
//   .../warm_resolve/K   a re-solve with RiccatiIPMSettings::warmStart after a 2 % change of the
//                        gradients q (every entry times 1 +- 0.02); iterations as above.
//
// Target: an IPM iteration costs at most 2x the unconstrained pass at n = 36, m = 12, K = 100
// (iteration_over_riccati <= 2 on that row).
#include <benchmark/benchmark.h>
#include <ct/optcon/lq/RiccatiIPMSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "TimeInvariantLQ.h"

using namespace ct::optcon;

namespace {
using ProblemT = LQOCProblem<Eigen::Dynamic, Eigen::Dynamic>;
using IPM = RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic>;
using Riccati = GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;

//! The unconstrained problem (see the top comment), and its box bounds in `bounded`.
struct Case {
    std::shared_ptr<ProblemT> free, bounded;
};

Case makeCase(int n, int m, int K) {
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    auto rnd = [&](int r, int c) {
        return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return d(gen); }).eval();
    };
    auto p = std::make_shared<ProblemT>(K, n, m);
    const Eigen::MatrixXd S = rnd(n, n);
    const Eigen::MatrixXd W = 0.05 * (S - S.transpose());
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd A = 0.99 * (I - W).inverse() * (I + W);
    const Eigen::MatrixXd B = 0.1 * rnd(n, m);
    ct_bench::fillTimeInvariant(*p, A, B, rnd);
    p->dx0_ = rnd(n, 1);

    Riccati unconstrained;
    unconstrained.setProblem(p);
    unconstrained.solve();
    unconstrained.computeStatesAndControls();
    const auto& x = unconstrained.getSolutionState();
    const auto& u = unconstrained.getSolutionControl();

    Case c;
    c.free = std::make_shared<ProblemT>(*p);
    // Bounds around the free rollout xf (du = 0), half-way to the unconstrained solution plus a
    // margin: the rollout is feasible, the unconstrained solution is not wherever it moves more.
    p->enableBoxConstraints();
    Eigen::VectorXd xf = p->dx0_;
    for (int k = 0; k <= K; ++k) {
        if (k > 0)
            for (int i = 0; i < n / 2; ++i) {
                const double g = 0.5 * std::abs(x[k](i) - xf(i)) + 0.02;
                p->x_lb_[k](i) = xf(i) - g;
                p->x_ub_[k](i) = xf(i) + g;
            }
        if (k == K)
            break;
        for (int j = 0; j < m; ++j) {
            const double g = 0.5 * std::abs(u[k](j)) + 0.02;
            p->u_lb_[k](j) = -g;
            p->u_ub_[k](j) = g;
        }
        xf = p->A_[k] * xf + p->b_[k];
    }
    c.bounded = p;
    return c;
}

//! State bounds of stages 1..K held with equality (within 1e-6) by the solution.
int activeStateBounds(const IPM& ipm, const ProblemT& p) {
    int active = 0;
    const auto& x = ipm.getSolutionState();
    for (int k = 1; k <= p.getNumberOfStages(); ++k)
        for (int i = 0; i < p.stateDim(); ++i) {
            const double v = x[k](i);
            if (v - p.x_lb_[k](i) < 1e-6 || p.x_ub_[k](i) - v < 1e-6)
                ++active;
        }
    return active;
}

void riccatiPass(Riccati& r) {
    r.solve();
    r.computeStatesAndControls();
    benchmark::DoNotOptimize(r.getSolutionState().back().data());
    benchmark::ClobberMemory();
}

//! Seconds of one unconstrained pass: the median of 7 batches of at least 20 ms each.
double timeRiccatiPass(Riccati& r) {
    using Clock = std::chrono::steady_clock;
    riccatiPass(r);
    const auto t0 = Clock::now();
    riccatiPass(r);
    const double once = std::chrono::duration<double>(Clock::now() - t0).count();
    const int reps = std::max(1, static_cast<int>(0.02 / std::max(once, 1e-9)));
    std::vector<double> batches;
    for (int b = 0; b < 7; ++b) {
        const auto start = Clock::now();
        for (int i = 0; i < reps; ++i)
            riccatiPass(r);
        batches.push_back(std::chrono::duration<double>(Clock::now() - start).count() / reps);
    }
    std::nth_element(batches.begin(), batches.begin() + 3, batches.end());
    return batches[3];
}

bool solveOrSkip(benchmark::State& state, IPM& ipm) {
    try {
        ipm.solve();
    } catch (const ct::Error& e) {
        state.SkipWithError(e.what());
        return false;
    }
    if (ipm.getStatus() != IPMStatus::CONVERGED) {
        state.SkipWithError(ipm.report().c_str());
        return false;
    }
    return true;
}

void BM_IPMSolve(benchmark::State& state, int n, int m) {
    const int K = static_cast<int>(state.range(0));
    const Case c = makeCase(n, m, K);
    Riccati riccati;
    riccati.setProblem(c.free);
    const double riccatiSeconds = timeRiccatiPass(riccati);

    IPM ipm;
    ipm.setProblem(c.bounded);
    if (!solveOrSkip(state, ipm))  // warm-up, and the iteration count (the same every solve)
        return;
    const int iterations = ipm.getIterations();
    // The loop timed here too, for the per-iteration counters (plain numbers, in microseconds).
    const auto start = std::chrono::steady_clock::now();
    for (auto _ : state) {
        if (!solveOrSkip(state, ipm))
            return;
        benchmark::DoNotOptimize(ipm.getSolutionControl()[0].data());
        benchmark::ClobberMemory();
    }
    const double solveSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
        static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
    const double iterationSeconds = solveSeconds / std::max(iterations, 1);
    if (ipm.getIterations() != iterations) {
        state.SkipWithError("the iteration count changed between identical solves");
        return;
    }
    state.SetLabel(riccati.usesSmallMatrixKernels() ? "small-matrix kernels" : "Eigen products");
    state.counters["iterations"] = iterations;
    state.counters["active_state_bounds"] = activeStateBounds(ipm, *c.bounded);
    state.counters["us_per_iteration"] = iterationSeconds * 1e6;
    state.counters["riccati_us"] = riccatiSeconds * 1e6;
    state.counters["iteration_over_riccati"] = iterationSeconds / riccatiSeconds;
}

void BM_RiccatiPass(benchmark::State& state, int n, int m) {
    const Case c = makeCase(n, m, static_cast<int>(state.range(0)));
    Riccati riccati;
    riccati.setProblem(c.free);
    riccatiPass(riccati);
    for (auto _ : state)
        riccatiPass(riccati);
    state.SetLabel(riccati.usesSmallMatrixKernels() ? "small-matrix kernels" : "Eigen products");
}

void BM_IPMWarmResolve(benchmark::State& state, int n, int m) {
    const int K = static_cast<int>(state.range(0));
    const Case c = makeCase(n, m, K);
    // q and q perturbed by 2 %; each timed solve swaps them in and re-solves from the solution of
    // the other, so every solve is the same kind of warm re-solve.
    std::vector<Eigen::VectorXd> other = c.bounded->qv_;
    std::mt19937 gen(7);
    std::bernoulli_distribution sign(0.5);
    for (auto& q : other)
        for (Eigen::Index i = 0; i < q.size(); ++i)
            q(i) *= sign(gen) ? 1.02 : 0.98;

    RiccatiIPMSettings settings;
    settings.warmStart = true;
    IPM ipm(settings);
    ipm.setProblem(c.bounded);
    if (!solveOrSkip(state, ipm))  // cold: no solution to start from yet
        return;
    const int coldIterations = ipm.getIterations();
    long solves = 0, iterations = 0;
    int maxIterations = 0;
    for (auto _ : state) {
        c.bounded->qv_.swap(other);
        if (!solveOrSkip(state, ipm))
            return;
        ++solves;
        iterations += ipm.getIterations();
        maxIterations = std::max(maxIterations, ipm.getIterations());
        benchmark::DoNotOptimize(ipm.getSolutionControl()[0].data());
        benchmark::ClobberMemory();
    }
    state.counters["iterations"] =
        solves > 0 ? static_cast<double>(iterations) / static_cast<double>(solves) : 0.0;
    state.counters["max_iterations"] = maxIterations;
    state.counters["cold_iterations"] = coldIterations;
    state.counters["active_state_bounds"] = activeStateBounds(ipm, *c.bounded);
}

void registerCase(int n, int m, const std::vector<int>& horizons) {
    const std::string prefix = "RiccatiIPM_n" + std::to_string(n) + "_m" + std::to_string(m);
    auto withHorizons = [&](benchmark::internal::Benchmark* b) {
        b->ArgName("K")->Unit(benchmark::kMicrosecond);
        for (int K : horizons)
            b->Arg(K);
    };
    withHorizons(benchmark::RegisterBenchmark((prefix + "/ipm_solve").c_str(),
                                              [=](benchmark::State& s) { BM_IPMSolve(s, n, m); }));
    withHorizons(benchmark::RegisterBenchmark(
        (prefix + "/riccati_pass").c_str(), [=](benchmark::State& s) { BM_RiccatiPass(s, n, m); }));
    withHorizons(
        benchmark::RegisterBenchmark((prefix + "/warm_resolve").c_str(),
                                     [=](benchmark::State& s) { BM_IPMWarmResolve(s, n, m); }));
}
}  // namespace

int main(int argc, char** argv) {
    registerCase(36, 12, {10, 100, 1000});
    registerCase(12, 4, {100});
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
