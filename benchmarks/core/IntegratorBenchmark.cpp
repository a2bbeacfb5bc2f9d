// Steps per second of ct's Euler and RK4 integrators on a 12-state nonlinear system, at fixed and
// at dynamic size, against a hand-written loop doing the same arithmetic (the baseline).
#include <benchmark/benchmark.h>
#include <ct/core/core.h>

#include <array>
#include <cmath>

using namespace ct::core;

namespace {
constexpr int kN = 12;        // 6 coupled pendulums: positions q, velocities v
constexpr int kSteps = 1000;  // steps per benchmark iteration
constexpr double kDt = 1e-3;

// q_i'' = -sin(q_i) - c (2 q_i - q_{i-1} - q_{i+1}) - d q_i', with fixed ends.
template <typename In, typename Out>
inline void chainDynamics(const In& x, Out& dx) {
    constexpr int m = kN / 2;
    constexpr double c = 2.0, d = 0.1;
    for (int i = 0; i < m; ++i) {
        const double left = i > 0 ? x[i - 1] : 0.0;
        const double right = i + 1 < m ? x[i + 1] : 0.0;
        dx[i] = x[m + i];
        dx[m + i] = -std::sin(x[i]) - c * (2.0 * x[i] - left - right) - d * x[m + i];
    }
}

template <int N>
class Chain : public System<N> {
public:
    Chain() : System<N>(kN, GENERAL) {}
    Chain* clone() const override { return new Chain(*this); }
    void computeDynamics(const StateVector<N>& x, const double&, StateVector<N>& dx) override {
        chainDynamics(x, dx);
    }
};

StateVector<kN> initialState() {
    StateVector<kN> x;
    for (int i = 0; i < kN; ++i)
        x(i) = 0.1 * (i + 1) * (i % 2 ? -1.0 : 1.0);
    return x;
}

using Array = std::array<double, kN>;

void handEuler(Array& x, int steps) {
    Array dx;
    for (int s = 0; s < steps; ++s) {
        chainDynamics(x, dx);
        for (int i = 0; i < kN; ++i)
            x[i] += kDt * dx[i];
    }
}

void handRK4(Array& x, int steps) {
    Array k1, k2, k3, k4, tmp;
    const double h2 = 0.5 * kDt, h6 = kDt / 6.0;
    for (int s = 0; s < steps; ++s) {
        chainDynamics(x, k1);
        for (int i = 0; i < kN; ++i)
            tmp[i] = x[i] + h2 * k1[i];
        chainDynamics(tmp, k2);
        for (int i = 0; i < kN; ++i)
            tmp[i] = x[i] + h2 * k2[i];
        chainDynamics(tmp, k3);
        for (int i = 0; i < kN; ++i)
            tmp[i] = x[i] + kDt * k3[i];
        chainDynamics(tmp, k4);
        for (int i = 0; i < kN; ++i)
            x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
}

template <void (*Loop)(Array&, int)>
void BM_HandWritten(benchmark::State& state) {
    const StateVector<kN> x0 = initialState();
    Array x;
    for (auto _ : state) {
        for (int i = 0; i < kN; ++i)
            x[i] = x0(i);
        Loop(x, kSteps);
        benchmark::DoNotOptimize(x.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kSteps);
}

template <int N>
void runCt(benchmark::State& state, IntegrationType type) {
    auto system = std::make_shared<Chain<N>>();
    Integrator<N> integrator(system, type);
    const StateVector<N> x0 = initialState();
    StateVector<N> x = x0;
    for (auto _ : state) {
        x = x0;
        integrator.integrate_n_steps(x, 0.0, kSteps, kDt);
        benchmark::DoNotOptimize(x.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kSteps);
}
void BM_ctFixed(benchmark::State& state, IntegrationType type) {
    runCt<kN>(state, type);
}
void BM_ctDynamic(benchmark::State& state, IntegrationType type) {
    runCt<Eigen::Dynamic>(state, type);
}
}  // namespace

BENCHMARK(BM_HandWritten<handEuler>)->Name("Euler/hand_written");
BENCHMARK_CAPTURE(BM_ctFixed, euler_ct_fixed, EULERCT)->Name("Euler/EULERCT_fixed");
BENCHMARK_CAPTURE(BM_ctFixed, euler_odeint_fixed, EULER)->Name("Euler/EULER_odeint_fixed");
BENCHMARK_CAPTURE(BM_ctDynamic, euler_ct_dynamic, EULERCT)->Name("Euler/EULERCT_dynamic");
BENCHMARK_CAPTURE(BM_ctDynamic, euler_odeint_dynamic, EULER)->Name("Euler/EULER_odeint_dynamic");

BENCHMARK(BM_HandWritten<handRK4>)->Name("RK4/hand_written");
BENCHMARK_CAPTURE(BM_ctFixed, rk4_ct_fixed, RK4CT)->Name("RK4/RK4CT_fixed");
BENCHMARK_CAPTURE(BM_ctFixed, rk4_odeint_fixed, RK4)->Name("RK4/RK4_odeint_fixed");
BENCHMARK_CAPTURE(BM_ctDynamic, rk4_ct_dynamic, RK4CT)->Name("RK4/RK4CT_dynamic");
BENCHMARK_CAPTURE(BM_ctDynamic, rk4_odeint_dynamic, RK4)->Name("RK4/RK4_odeint_dynamic");

BENCHMARK_MAIN();
