// Rigid-body algorithms on HyQ (12 joints) and HyA (6 joints): forward kinematics, RNEA, CRBA and
// ABA templated on double and as generated code, with Orocos KDL in the same run as the baseline
// (KDL has no floating base, so the KDL rows and their ct twins use the fixed-base models).
// Groups are <robot>_<algorithm>/<variant>; ratios.py ... kdl gives the speed-up over KDL.
#include <benchmark/benchmark.h>
#include <ct/models/models.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <random>

#include "BenchUtils.h"

#include "../../tests/rbd/KdlOracle.h"

using namespace ct::rbd;

namespace {
using rbd_bench::randomVector;

struct Fixture {
    explicit Fixture(const std::string& urdf, BaseType base)
        : model(RigidBodyModel<>::fromUrdfFile(urdf, base)),
          data(model),
          n(model.nJoints()),
          q(randomVector(n, 1)),
          v(randomVector(n, 2)),
          a(randomVector(n, 3)),
          tau(randomVector(n, 4, 20.0)) {
        pose.linear() = rotationFromEulerXYZ(Vector3<double>(0.1, -0.2, 0.3));
        pose.translation() << 0.1, 0.2, 0.5;
        twist << 0.1, 0.2, -0.1, 0.3, -0.2, 0.1;
    }
    RigidBodyModel<> model;
    RigidBodyData<> data;
    int n;
    Eigen::VectorXd q, v, a, tau;
    Isometry3<double> pose = Isometry3<double>::Identity();
    Vector6<double> twist;
};

Fixture& hyqFloating() {
    static Fixture f(ct::models::HyQ::urdfPath(), BaseType::Floating);
    return f;
}
Fixture& hyqFixed() {
    static Fixture f(ct::models::HyQ::urdfPath(), BaseType::Fixed);
    return f;
}
Fixture& hya() {
    static Fixture f(ct::models::HyA::urdfPath(), BaseType::Fixed);
    return f;
}

// ---- templated on double
void fixedFK(benchmark::State& s, Fixture& f) {
    for (auto _ : s) {
        forwardKinematics(f.model, f.data, f.q, f.v);
        benchmark::DoNotOptimize(f.data.X0.back());
    }
}
void fixedRNEA(benchmark::State& s, Fixture& f) {
    for (auto _ : s)
        benchmark::DoNotOptimize(rnea(f.model, f.data, f.q, f.v, f.a).data());
}
void fixedCRBA(benchmark::State& s, Fixture& f) {
    for (auto _ : s)
        benchmark::DoNotOptimize(crba(f.model, f.data, f.q).data());
}
void fixedABA(benchmark::State& s, Fixture& f) {
    for (auto _ : s)
        benchmark::DoNotOptimize(aba(f.model, f.data, f.q, f.v, f.tau).data());
}
BENCHMARK_CAPTURE(fixedFK, ct_templated, hyqFixed())->Name("HyQfixed_FK/ct_templated");
BENCHMARK_CAPTURE(fixedRNEA, ct_templated, hyqFixed())->Name("HyQfixed_RNEA/ct_templated");
BENCHMARK_CAPTURE(fixedCRBA, ct_templated, hyqFixed())->Name("HyQfixed_CRBA/ct_templated");
BENCHMARK_CAPTURE(fixedABA, ct_templated, hyqFixed())->Name("HyQfixed_ABA/ct_templated");
BENCHMARK_CAPTURE(fixedFK, ct_templated, hya())->Name("HyA_FK/ct_templated");
BENCHMARK_CAPTURE(fixedRNEA, ct_templated, hya())->Name("HyA_RNEA/ct_templated");
BENCHMARK_CAPTURE(fixedCRBA, ct_templated, hya())->Name("HyA_CRBA/ct_templated");
BENCHMARK_CAPTURE(fixedABA, ct_templated, hya())->Name("HyA_ABA/ct_templated");

void floatingFK(benchmark::State& s) {
    Fixture& f = hyqFloating();
    for (auto _ : s) {
        forwardKinematics(f.model, f.data, f.pose, f.twist, f.q, f.v);
        benchmark::DoNotOptimize(f.data.X0.back());
    }
}
void floatingRNEA(benchmark::State& s) {
    Fixture& f = hyqFloating();
    const Vector6<double> acc = randomVector(6, 5);
    for (auto _ : s)
        benchmark::DoNotOptimize(rnea(f.model, f.data, f.pose, f.twist, acc, f.q, f.v, f.a).data());
}
void floatingCRBA(benchmark::State& s) {
    Fixture& f = hyqFloating();
    for (auto _ : s)
        benchmark::DoNotOptimize(crba(f.model, f.data, f.q).data());
}
void floatingABA(benchmark::State& s) {
    Fixture& f = hyqFloating();
    for (auto _ : s)
        benchmark::DoNotOptimize(aba(f.model, f.data, f.pose, f.twist, f.q, f.v, f.tau).data());
}
BENCHMARK(floatingFK)->Name("HyQ_FK/ct_templated");
BENCHMARK(floatingRNEA)->Name("HyQ_RNEA/ct_templated");
BENCHMARK(floatingCRBA)->Name("HyQ_CRBA/ct_templated");
BENCHMARK(floatingABA)->Name("HyQ_ABA/ct_templated");

// ---- generated: HyQ's ahead-of-time code in ct_models, and JIT for HyA
Eigen::VectorXd floatingInput(int extra) {
    Fixture& f = hyqFloating();
    Eigen::VectorXd in(36 + extra);
    in << 0.1, -0.2, 0.3, f.pose.translation(), f.q, f.twist, f.v, randomVector(extra, 6);
    return in;
}
void hyqGeneratedABA(benchmark::State& s) {
    ct::models::HyQGeneratedDynamics gen;
    const Eigen::Matrix<double, 48, 1> in = floatingInput(12);
    Eigen::Matrix<double, 18, 1> out;
    for (auto _ : s) {
        gen.forwardDynamics(in, out);
        benchmark::DoNotOptimize(out.data());
    }
}
void hyqGeneratedRNEA(benchmark::State& s) {
    ct::models::HyQGeneratedDynamics gen;
    const Eigen::Matrix<double, 54, 1> in = floatingInput(18);
    Eigen::Matrix<double, 18, 1> out;
    for (auto _ : s) {
        gen.inverseDynamics(in, out);
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(hyqGeneratedABA)->Name("HyQ_ABA/ct_generated_aot");
BENCHMARK(hyqGeneratedRNEA)->Name("HyQ_RNEA/ct_generated_aot");

void generatedFixed(benchmark::State& s, Fixture& f, GeneratedDynamics::Function fn,
                    const char* name) {
    static std::map<std::string, std::unique_ptr<GeneratedDynamics>> cache;
    auto& gen = cache[name];
    if (!gen) {
        gen = std::make_unique<GeneratedDynamics>(f.model, fn);
        gen->compileJIT(name);
    }
    Eigen::VectorXd in(3 * f.n);
    in << f.q, f.v, (fn == GeneratedDynamics::ForwardDynamics ? f.tau : f.a);
    for (auto _ : s)
        benchmark::DoNotOptimize(gen->evaluate(in).data());
}
BENCHMARK_CAPTURE(generatedFixed, aba, hya(), GeneratedDynamics::ForwardDynamics,
                  "ct_bench_hya_aba")
    ->Name("HyA_ABA/ct_generated_jit");
BENCHMARK_CAPTURE(generatedFixed, rnea, hya(), GeneratedDynamics::InverseDynamics,
                  "ct_bench_hya_rnea")
    ->Name("HyA_RNEA/ct_generated_jit");
BENCHMARK_CAPTURE(generatedFixed, aba, hyqFixed(), GeneratedDynamics::ForwardDynamics,
                  "ct_bench_hyqfixed_aba")
    ->Name("HyQfixed_ABA/ct_generated_jit");
BENCHMARK_CAPTURE(generatedFixed, rnea, hyqFixed(), GeneratedDynamics::InverseDynamics,
                  "ct_bench_hyqfixed_rnea")
    ->Name("HyQfixed_RNEA/ct_generated_jit");

// ---- Orocos KDL, the baseline
struct Kdl {
    explicit Kdl(const std::string& urdf, const RigidBodyModel<>& model)
        : tree(kdl_oracle::treeFromUrdfFile(urdf)), index(kdl_oracle::jointIndices(tree)) {
        const int n = model.nJoints();
        q = toKdl(model, randomVector(n, 1));
        v = toKdl(model, randomVector(n, 2));
        a = toKdl(model, randomVector(n, 3));
        tau = toKdl(model, randomVector(n, 4, 20.0));
    }
    KDL::JntArray toKdl(const RigidBodyModel<>& model, const Eigen::VectorXd& x) const {
        KDL::JntArray out(tree.getNrOfJoints());
        for (int j = 0; j < model.nJoints(); ++j)
            out(index.at(model.jointNames()[j])) = x(j);
        return out;
    }
    KDL::Tree tree;
    std::map<std::string, unsigned> index;
    KDL::JntArray q, v, a, tau;
};

void kdlRNEA(benchmark::State& s, Fixture& f, const std::string& urdf) {
    Kdl k(urdf, f.model);
    KDL::TreeIdSolver_RNE solver(k.tree, KDL::Vector(0, 0, -9.81));
    KDL::JntArray out(k.tree.getNrOfJoints());
    const KDL::WrenchMap none;
    for (auto _ : s) {
        solver.CartToJnt(k.q, k.v, k.a, none, out);
        benchmark::DoNotOptimize(out.data.data());
    }
}
void kdlFK(benchmark::State& s, Fixture& f, const std::string& urdf) {
    Kdl k(urdf, f.model);
    KDL::TreeFkSolverPos_recursive solver(k.tree);
    // Every frame's pose, as forwardKinematics gives them all.
    KDL::Frame out;
    for (auto _ : s)
        for (const auto& name : f.model.frameNames()) {
            solver.JntToCart(k.q, out, name);
            benchmark::DoNotOptimize(out.p.data);
        }
}
BENCHMARK_CAPTURE(kdlRNEA, kdl, hyqFixed(), ct::models::HyQ::urdfPath())->Name("HyQfixed_RNEA/kdl");
BENCHMARK_CAPTURE(kdlRNEA, kdl, hya(), ct::models::HyA::urdfPath())->Name("HyA_RNEA/kdl");
BENCHMARK_CAPTURE(kdlFK, kdl, hyqFixed(), ct::models::HyQ::urdfPath())->Name("HyQfixed_FK/kdl");
BENCHMARK_CAPTURE(kdlFK, kdl, hya(), ct::models::HyA::urdfPath())->Name("HyA_FK/kdl");

// The arm is a chain: KDL's mass matrix and forward dynamics solvers apply.
void kdlChain(benchmark::State& s, int which) {
    Fixture& f = hya();
    Kdl k(ct::models::HyA::urdfPath(), f.model);
    KDL::Chain chain;
    k.tree.getChain("base_link", "ee", chain);
    KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
    KDL::ChainFdSolver_RNE fd(chain, KDL::Vector(0, 0, -9.81));
    KDL::JntSpaceInertiaMatrix M(6);
    KDL::JntArray qdd(6);
    const KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
    for (auto _ : s) {
        if (which == 0) {
            dyn.JntToMass(k.q, M);
            benchmark::DoNotOptimize(M.data.data());
        } else {
            fd.CartToJnt(k.q, k.v, k.tau, none, qdd);
            benchmark::DoNotOptimize(qdd.data.data());
        }
    }
}
BENCHMARK_CAPTURE(kdlChain, crba, 0)->Name("HyA_CRBA/kdl");
BENCHMARK_CAPTURE(kdlChain, aba, 1)->Name("HyA_ABA/kdl");
}  // namespace

BENCHMARK_MAIN();
