// Time per Jacobian of numerical differences, Eigen AD and generated code (the paper's Table 1),
// for a 12-state quadrotor (16 inputs x, u) and a 36-state function with long dependency chains.
#include <benchmark/benchmark.h>
#include <ct/core/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

using namespace ct::core;

namespace {
// Quadrotor: z = [position, ZYX Euler angles (roll, pitch, yaw), velocity, body rates, u], with
// u = [thrust, roll/pitch/yaw moments]; mass 1 kg, inertia diag(0.03, 0.03, 0.05).
struct Quadrotor {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 16, 1>& z, Eigen::Matrix<T, 12, 1>& dz) const {
        using std::cos;
        using std::sin;
        const T phi = z(3), theta = z(4), psi = z(5);
        const T cphi = cos(phi), sphi = sin(phi), cth = cos(theta), sth = sin(theta);
        const T cpsi = cos(psi), spsi = sin(psi);
        const T p = z(9), q = z(10), r = z(11);
        const T thrust = z(12);
        for (int i = 0; i < 3; ++i)
            dz(i) = z(6 + i);
        // Euler-angle rates from body rates.
        dz(3) = p + sphi * sth / cth * q + cphi * sth / cth * r;
        dz(4) = cphi * q - sphi * r;
        dz(5) = sphi / cth * q + cphi / cth * r;
        // Acceleration: R(phi, theta, psi) [0, 0, thrust] / m - g.
        dz(6) = (cphi * sth * cpsi + sphi * spsi) * thrust;
        dz(7) = (cphi * sth * spsi - sphi * cpsi) * thrust;
        dz(8) = cphi * cth * thrust - 9.81;
        const double Jx = 0.03, Jy = 0.03, Jz = 0.05;
        dz(9) = (z(13) - (Jz - Jy) * q * r) / Jx;
        dz(10) = (z(14) - (Jx - Jz) * p * r) / Jy;
        dz(11) = (z(15) - (Jy - Jx) * p * q) / Jz;
    }
};

// 36 states, 12 inputs: a chain of coupled links, each depending on its predecessor, as in a
// recursive rigid-body pass: c_i = sin(c_{i-1} + x_i) * cos(x_{i+18}) + u_{i mod 12} c_{i-1}.
struct LongChain {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 48, 1>& z, Eigen::Matrix<T, 36, 1>& y) const {
        using std::cos;
        using std::sin;
        T c = z(0);
        for (int i = 0; i < 18; ++i) {
            c = sin(c + z(i)) * cos(z(i + 18)) + z(36 + i % 12) * c;
            y(i) = c;
        }
        T d = z(35);
        for (int i = 0; i < 18; ++i) {
            d = cos(d * z(18 + i)) + sin(z(i)) * z(36 + (i + 5) % 12) + c;
            y(18 + i) = d;
        }
    }
};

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
