// Derivatives of robot dynamics: HyQ's full 36 x 48 linearisation with soft contacts (A, B of
// HyQ::system()) and the Jacobians of HyQ's and HyA's ABA, from generated code (ahead of time
// and JIT), Eigen AD and central differences. Groups <robot>_<what>/<variant>; the baseline for
// ratios.py is numdiff.
#include <benchmark/benchmark.h>
#include <ct/core/linearization/ADCodegenLinearizer.h>
#include <ct/core/linearization/AutoDiffLinearizer.h>
#include <ct/core/linearization/SystemLinearizer.h>
#include <ct/models/models.h>
#include <random>

#include "BenchUtils.h"

using namespace ct::rbd;
using AD = ct::core::ADScalar;

namespace {
using rbd_bench::randomVector;

// A stance state with the feet in contact and some motion.
Eigen::Matrix<double, 36, 1> hyqState() {
    Eigen::Matrix<double, 36, 1> x = ct::models::HyQ::standingState(0.55);
    x.tail<18>() = randomVector(18, 7, 0.2);
    return x;
}
const Eigen::Matrix<double, 12, 1> hyqControl = randomVector(12, 8, 20.0);

template <typename Linearizer>
void linearize(benchmark::State& s, Linearizer& lin) {
    const Eigen::Matrix<double, 36, 1> x = hyqState();
    for (auto _ : s) {
        benchmark::DoNotOptimize(lin.getDerivativeState(x, hyqControl, 0.0).data());
        benchmark::DoNotOptimize(lin.getDerivativeControl(x, hyqControl, 0.0).data());
    }
}

void hyqAot(benchmark::State& s) {
    ct::models::HyQLinearizer lin;
    linearize(s, lin);
}
void hyqJit(benchmark::State& s) {
    static auto lin = [] {
        auto l = std::make_unique<ct::core::ADCodegenLinearizer<36, 12>>(
            ct::models::HyQ::system<ct::core::ADCGScalar>());
        l->compileJIT("ct_bench_hyq_linearization");
        return l;
    }();
    linearize(s, *lin);
}
void hyqAD(benchmark::State& s) {
    ct::core::AutoDiffLinearizer<36, 12> lin(ct::models::HyQ::system<AD>());
    linearize(s, lin);
}
// Eigen AD with the derivative vector fixed at compile time (48 = 36 + 12 directions, no heap).
void hyqADFixed(benchmark::State& s) {
    using ADN = ct::core::ADScalarN<48>;
    ct::core::AutoDiffLinearizer<36, 12, ADN> lin(ct::models::HyQ::system<ADN>());
    linearize(s, lin);
}
void hyqNumDiff(benchmark::State& s) {
    ct::core::SystemLinearizer<36, 12> lin(ct::models::HyQ::system(), true);
    linearize(s, lin);
}
BENCHMARK(hyqAot)->Name("HyQ_linearization/ct_generated_aot");
BENCHMARK(hyqJit)->Name("HyQ_linearization/ct_generated_jit");
BENCHMARK(hyqAD)->Name("HyQ_linearization/ad");
BENCHMARK(hyqADFixed)->Name("HyQ_linearization/ad_fixed_size");
BENCHMARK(hyqNumDiff)->Name("HyQ_linearization/numdiff");

// d(ABA)/d(inputs) in GeneratedDynamics' layout.
struct AbaJacobian {
    AbaJacobian(const RigidBodyModel<>& m, const std::string& name)
        : model(m),
          adModel(m.cast<AD>()),
          data(model),
          adData(adModel),
          gen(m, GeneratedDynamics::ForwardDynamics),
          in(randomVector(GeneratedDynamics::inputDimFor(m, GeneratedDynamics::ForwardDynamics),
                          9)) {
        gen.compileJIT(name);
    }
    template <typename S>
    VectorX<S> eval(const RigidBodyModel<S>& m, RigidBodyData<S>& d, const VectorX<S>& z) {
        const int n = m.nJoints();
        if (!m.floatingBase())
            return aba(m, d, VectorX<S>(z.head(n)), VectorX<S>(z.segment(n, n)),
                       VectorX<S>(z.segment(2 * n, n)));
        Isometry3<S> pose = Isometry3<S>::Identity();
        pose.linear() = rotationFromEulerXYZ(Vector3<S>(z.template head<3>()));
        pose.translation() = z.template segment<3>(3);
        return aba(m, d, pose, MotionVector<S>(z.template segment<6>(6 + n)),
                   VectorX<S>(z.segment(6, n)), VectorX<S>(z.segment(12 + n, n)),
                   VectorX<S>(z.segment(12 + 2 * n, n)));
    }
    RigidBodyModel<> model;
    RigidBodyModel<AD> adModel;
    RigidBodyData<> data;
    RigidBodyData<AD> adData;
    GeneratedDynamics gen;
    Eigen::VectorXd in;
};

AbaJacobian& hyqAba() {
    static AbaJacobian j(ct::models::HyQ::model(), "ct_bench_hyq_aba_jacobian");
    return j;
}
AbaJacobian& hyaAba() {
    static AbaJacobian j(ct::models::HyA::model(), "ct_bench_hya_aba_jacobian");
    return j;
}

void abaGenerated(benchmark::State& s, AbaJacobian& j) {
    for (auto _ : s)
        benchmark::DoNotOptimize(j.gen.jacobian(j.in).data());
}
void abaAD(benchmark::State& s, AbaJacobian& j) {
    const int dim = int(j.in.size());
    VectorX<AD> z(dim);
    Eigen::MatrixXd J(j.model.nv(), dim);
    for (auto _ : s) {
        for (int i = 0; i < dim; ++i)
            z(i) = AD(j.in(i), Eigen::VectorXd::Unit(dim, i));
        const VectorX<AD> out = j.eval(j.adModel, j.adData, z);
        for (int r = 0; r < out.size(); ++r)
            J.row(r) = out(r).derivatives().transpose();
        benchmark::DoNotOptimize(J.data());
    }
}
void abaNumDiff(benchmark::State& s, AbaJacobian& j) {
    const int dim = int(j.in.size());
    Eigen::MatrixXd J(j.model.nv(), dim);
    Eigen::VectorXd z = j.in;
    for (auto _ : s) {
        for (int i = 0; i < dim; ++i) {
            const double h = 1e-6 * (1 + std::abs(z(i)));
            z(i) += h;
            const Eigen::VectorXd plus = j.eval(j.model, j.data, z);
            z(i) -= 2 * h;
            J.col(i) = (plus - j.eval(j.model, j.data, z)) / (2 * h);
            z(i) += h;
        }
        benchmark::DoNotOptimize(J.data());
    }
}
BENCHMARK_CAPTURE(abaGenerated, jit, hyqAba())->Name("HyQ_ABA_jacobian/ct_generated_jit");
BENCHMARK_CAPTURE(abaAD, ad, hyqAba())->Name("HyQ_ABA_jacobian/ad");
BENCHMARK_CAPTURE(abaNumDiff, numdiff, hyqAba())->Name("HyQ_ABA_jacobian/numdiff");
BENCHMARK_CAPTURE(abaGenerated, jit, hyaAba())->Name("HyA_ABA_jacobian/ct_generated_jit");
BENCHMARK_CAPTURE(abaAD, ad, hyaAba())->Name("HyA_ABA_jacobian/ad");
BENCHMARK_CAPTURE(abaNumDiff, numdiff, hyaAba())->Name("HyA_ABA_jacobian/numdiff");
}  // namespace

BENCHMARK_MAIN();
