// DMS (Ipopt with DmsNlp's Hessian of the Lagrangian, and with Ipopt's limited-memory
// quasi-Newton) against GNMS on the same discrete problems, each solved from the same guess to
// convergence: the pendulum swing-up (2 states, 30 shots of 0.1 s) and the quadrotor flight
// (12 states, 50 shots of 0.04 s, generated Jacobians). Counters: iterations, time per
// iteration, and for DMS where the time goes (shot integrations for values and Jacobians, the
// Hessian, the rest: Ipopt's linear algebra and the node evaluations).
#include <benchmark/benchmark.h>

#include <chrono>

#include <ct/core/linearization/DynamicSizeLinearizer.h>
#include <ct/core/systems/DynamicSizeSystem.h>

#include "../../tests/optcon/dms/DmsTestProblems.h"
#include "../../tests/optcon/nloc/QuadrotorProblem.h"

using namespace ct::optcon;
constexpr int Dyn = Eigen::Dynamic;

namespace {

enum Method { GNMS = 0, DMS_EXACT = 1, DMS_LBFGS = 2 };

DmsSettings dms(Method method, int N, double T, double dtSim) {
    DmsSettings s = ct_test::dmsSettings(size_t(N), T, dtSim);
    s.solverSettings_.ipoptSettings_.tol_ = 1e-8;
    s.solverSettings_.ipoptSettings_.constr_viol_tol_ = 1e-8;
    s.solverSettings_.ipoptSettings_.max_iter_ = 1000;
    if (method == DMS_LBFGS)
        s.solverSettings_.ipoptSettings_.hessian_approximation_ = "limited-memory";
    return s;
}

NLOptConSettings gnms(double dt, int K_sim) {
    NLOptConSettings s = ct_test::gnmsSettings(dt, K_sim);
    s.min_cost_improvement = 1e-10;
    s.maxDefectSum = 1e-8;
    return s;
}

template <int N_STATE, int N_CONTROL>
void solveWith(benchmark::State& state, const ContinuousOptConProblem<N_STATE, N_CONTROL>& problem,
               const ct::core::StateFeedbackController<N_STATE, N_CONTROL>& guess, int N, double T,
               int K_sim) {
    const Method method = static_cast<Method>(state.range(0));
    const double h = T / N;
    using Dms = DmsSolver<N_STATE, N_CONTROL>;
    using Gnms = NLOptConSolver<N_STATE, N_CONTROL>;
    double iterations = 0, seconds = 0, integration = 0, hessian = 0;
    if (method == GNMS) {
        Gnms solver(problem, gnms(h, K_sim));
        for (auto _ : state) {
            solver.setInitialGuess(guess);
            const auto start = std::chrono::steady_clock::now();
            if (!solver.solve()) {
                state.SkipWithError("GNMS did not converge");
                break;
            }
            seconds +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            iterations += solver.getIterationRecords().size();
        }
        state.counters["cost"] = solver.getCost();
    } else {
        Dms solver(problem, dms(method, N, T, h / K_sim));
        for (auto _ : state) {
            const double i0 = solver.getNlp()->integrationSeconds();
            const double h0 = solver.getNlp()->hessianSeconds();
            solver.setInitialGuess(guess);
            const auto start = std::chrono::steady_clock::now();
            try {
                if (!solver.solve()) {
                    state.SkipWithError("DMS stopped at the iteration limit");
                    break;
                }
            } catch (const ct::Error& e) {
                state.SkipWithError(e.what());
                break;
            }
            seconds +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            iterations += solver.getIterationCount();
            integration += solver.getNlp()->integrationSeconds() - i0;
            hessian += solver.getNlp()->hessianSeconds() - h0;
        }
        state.counters["cost"] = solver.getCost();
        state.counters["integration_share"] = integration / seconds;
        state.counters["hessian_share"] = hessian / seconds;
        state.counters["rest_share"] = 1.0 - (integration + hessian) / seconds;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["iterations"] = iterations / n;
    state.counters["us_per_iteration"] = 1e6 * seconds / iterations;
}

void BM_Pendulum(benchmark::State& state) {
    const int N = 30;
    const double T = 3.0;
    solveWith<2, 1>(state, ct_test::pendulumProblem(T), ct_test::pendulumGuess(N, T / N, true), N,
                    T, 10);
}

//! The quadrotor problem of the GNMS benchmarks as a dynamic-size problem (DmsSolver<Dyn, Dyn>
//! and NLOptConSolver<Dyn, Dyn> are compiled in libct_optcon).
ContinuousOptConProblem<Dyn, Dyn> quadrotorProblem(double T) {
    auto fixed = ct_test::quadrotorProblem<12, 4>(T, "ct_bench_dms_quadrotor");
    const ct_test::QuadrotorWeights w;
    auto cost = std::make_shared<CostFunctionAnalytical<Dyn, Dyn>>(12, 4);
    const Eigen::MatrixXd Q = w.q.asDiagonal(), Qf = w.qf.asDiagonal(), R = w.r.asDiagonal();
    const Eigen::VectorXd xT = w.xTarget, uT = w.uTarget;
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<Dyn, Dyn>>(Q, R, xT, uT));
    cost->addFinalTerm(
        std::make_shared<TermQuadratic<Dyn, Dyn>>(Qf, Eigen::MatrixXd::Zero(4, 4), xT, uT));
    return ContinuousOptConProblem<Dyn, Dyn>(
        T, Eigen::VectorXd::Zero(12),
        std::make_shared<ct::core::DynamicSizeSystem<12, 4>>(fixed.getNonlinearSystem()), cost,
        std::make_shared<ct::core::DynamicSizeLinearizer<12, 4>>(fixed.getLinearSystem()));
}

void BM_Quadrotor(benchmark::State& state) {
    const int N = 50;
    const double T = 2.0, h = T / N;
    ct::core::StateVectorArray<Dyn> x(N + 1, Eigen::VectorXd::Zero(12));
    ct::core::ControlVectorArray<Dyn> u(N, Eigen::Vector4d(9.81, 0, 0, 0));
    ct::core::FeedbackArray<Dyn, Dyn> L(N, Eigen::MatrixXd::Zero(4, 12));
    solveWith<Dyn, Dyn>(state, quadrotorProblem(T),
                        ct::core::StateFeedbackController<Dyn, Dyn>(x, u, L, h), N, T, 4);
}

}  // namespace

BENCHMARK(BM_Pendulum)
    ->Name("Pendulum_N30/solve")
    ->Arg(GNMS)
    ->Arg(DMS_EXACT)
    ->Arg(DMS_LBFGS)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Quadrotor)
    ->Name("Quadrotor_N50/solve")
    ->Arg(GNMS)
    ->Arg(DMS_EXACT)
    ->Arg(DMS_LBFGS)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
