// RiccatiIPMSolver allocates nothing once set up: after setProblem and one warm-up solve, cold
// and warm solve() calls and computeStatesAndControls() with a changed dx_0 (box, general and soft
// constraints all present) make no heap allocation, counted two ways in this one binary:
//  - the global operator new, replaced (AllocationCounter.h, included here and nowhere else in
//    this binary): std::vector, std::string, shared_ptr, ... and fixed-size solvers' everything;
//  - Eigen's run-time malloc check (EIGEN_RUNTIME_NO_MALLOC, reported to a counter rather than
//    aborting, as in SensitivityApproximationTest): dynamic-size Eigen objects allocate through
//    malloc, not operator new. The solvers are instantiated in this file with the check compiled
//    in: RiccatiIPMSolver<Dynamic, 2>, not <Dynamic, Dynamic>, which libct_optcon compiles
//    without it (extern template), so that its allocations would go unseen here.
// The solves are checked to be real ones: converged, with iterations and bounds held.

// Set before Eigen is included; it also turns Eigen's other assertions on in this file, which
// still abort.
#include "../../common/EigenMallocCounter.h"  // first: before Eigen

#include <gtest/gtest.h>

#include <ct/optcon/lq/RiccatiIPMSolver.h>

#include "../AllocationCounter.h"
#include "RandomLQ.h"

using namespace ct::optcon;

namespace {
struct Allocations {
    long operatorNew = 0;  //!< calls of the global operator new / new[]
    int eigen = 0;         //!< Eigen heap allocations (malloc, with the run-time check)
};

//! Both counts while f() runs; allocation is allowed again however f() exits.
template <typename F>
Allocations countAllocations(F&& f) {
    struct Allow {
        ~Allow() { Eigen::internal::set_is_malloc_allowed(true); }
    } allow;
    Allocations a;
    ct_test::g_eigenAllocations = 0;
    Eigen::internal::set_is_malloc_allowed(false);
    a.operatorNew = ct_test::countAllocations(f);
    Eigen::internal::set_is_malloc_allowed(true);
    a.eigen = ct_test::g_eigenAllocations.load();
    return a;
}

/**
 * A random problem (RandomLQ.h) with every kind of constraint, feasible and binding: box bounds
 * on all entries at every stage within 0.6 |unconstrained - rollout| + 0.02 of the rollout with
 * du = 0 (which satisfies them), soft on some entries; two general rows, a hard one within
 * [-0.04, 0.02] of the rollout's value and a soft one within 0.01 of it.
 */
template <int N, int M>
std::shared_ptr<LQOCProblem<N, M>> constrainedProblem(int K, int n, int m, unsigned seed) {
    auto p = ct_test::randomProblem<N, M>(K, n, m, seed);
    auto free = std::make_shared<LQOCProblem<N, M>>(*p);
    GNRiccatiSolver<N, M> riccati;
    riccati.setProblem(free);
    riccati.solve();
    riccati.computeStatesAndControls();

    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, n), D = Eigen::MatrixXd::Zero(2, m);
    C(0, 0) = 1.0;
    C(0, 1) = -1.0;
    C(0, 3) = 0.5;
    D(0, 0) = D(0, 1) = 0.3;
    C(1, 2) = 1.0;
    D(1, 0) = 1.0;
    D(1, 1) = -1.0;
    p->enableBoxConstraints();
    p->setGeneralConstraints(Eigen::Vector2d::Constant(-1.0), Eigen::Vector2d::Constant(1.0), C, D);
    Eigen::VectorXd xf = p->dx0_;
    for (int k = 0; k <= K; ++k) {
        if (k > 0) {
            const Eigen::VectorXd gap =
                (0.6 * (riccati.getSolutionState()[k] - xf).cwiseAbs()).array() + 0.02;
            p->x_lb_[k] = xf - gap;
            p->x_ub_[k] = xf + gap;
        }
        const Eigen::VectorXd y = C * xf;
        p->d_lb_[k] << y(0) - 0.04, y(1) - 0.01;
        p->d_ub_[k] << y(0) + 0.02, y(1) + 0.01;
        if (k == K)
            break;
        const Eigen::VectorXd gap =
            (0.6 * riccati.getSolutionControl()[k].cwiseAbs()).array() + 0.02;
        p->u_lb_[k] = -gap;
        p->u_ub_[k] = 0.7 * gap;
        xf = p->A_[k] * xf + p->b_[k];
    }
    // Soft: quadratic and linear penalties on some entries; the rest (state 2, ...) stays hard.
    Eigen::VectorXd xZ = Eigen::VectorXd::Zero(n), xz = Eigen::VectorXd::Zero(n);
    xZ(0) = 10.0;
    xZ(3) = 3.0;
    xz(1) = 0.5;
    xz(3) = 1.0;
    p->setSoftBoxConstraints(xZ, xz, Eigen::Vector2d(0.0, 5.0), Eigen::Vector2d(0.2, 0.0));
    p->setSoftGeneralConstraints(Eigen::Vector2d(0.0, 2.0), Eigen::Vector2d(0.0, 0.1),
                                 Eigen::Vector2d(0.0, 2.0), Eigen::Vector2d(0.0, 0.1));
    return p;
}

//! Hard box entries of the solution within 1e-7 of a bound.
template <int N, int M>
int activeHardBoxBounds(const RiccatiIPMSolver<N, M>& ipm, const LQOCProblem<N, M>& p) {
    int active = 0;
    auto count = [&](const auto& v, const auto& lb, const auto& ub, const auto& Z, const auto& z) {
        for (Eigen::Index i = 0; i < v.size(); ++i)
            if (Z(i) == 0.0 && z(i) == 0.0 &&
                (std::abs(v(i) - lb(i)) < 1e-7 || std::abs(v(i) - ub(i)) < 1e-7))
                ++active;
    };
    for (int k = 0; k <= p.getNumberOfStages(); ++k) {
        if (k > 0)
            count(ipm.getSolutionState()[k], p.x_lb_[k], p.x_ub_[k], p.x_soft_Z_[k],
                  p.x_soft_z_[k]);
        if (k < p.getNumberOfStages())
            count(ipm.getSolutionControl()[k], p.u_lb_[k], p.u_ub_[k], p.u_soft_Z_[k],
                  p.u_soft_z_[k]);
    }
    return active;
}

//! Every solve after the warm-up: allocations and whether it was a real solve.
template <int N, int M>
void expectNoAllocations(int K, int n, unsigned seed) {
    const int m = 2;
    auto p = constrainedProblem<N, M>(K, n, m, seed);
    RiccatiIPMSolver<N, M> ipm;
    ipm.setProblem(p);
    ipm.solve();  // the warm-up
    ASSERT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
    const int warmUpIterations = ipm.getIterations();

    auto expectRealSolve = [&](const char* what, int maxIterations) {
        EXPECT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << what << ": " << ipm.report();
        EXPECT_GT(ipm.getIterations(), 0) << what;
        EXPECT_LE(ipm.getIterations(), maxIterations) << what;
        EXPECT_GT(activeHardBoxBounds(ipm, *p), 3) << what;
    };

    // The same problem cold again: the same iterations.
    Allocations a = countAllocations([&] { ipm.solve(); });
    EXPECT_EQ(a.operatorNew, 0) << "cold solve()";
    EXPECT_EQ(a.eigen, 0) << "cold solve()";
    expectRealSolve("cold solve()", warmUpIterations);
    EXPECT_EQ(ipm.getIterations(), warmUpIterations);

    // Changed gradients (in place), solved cold, then warm from that solution after another change.
    for (auto& q : p->qv_)
        q *= 1.02;
    a = countAllocations([&] { ipm.solve(); });
    EXPECT_EQ(a.operatorNew, 0) << "cold solve(), changed q";
    EXPECT_EQ(a.eigen, 0) << "cold solve(), changed q";
    expectRealSolve("cold solve(), changed q", 50);

    RiccatiIPMSettings warm;
    warm.warmStart = true;
    ipm.configure(warm);
    for (auto& q : p->qv_)
        q *= 0.98;
    a = countAllocations([&] { ipm.solve(); });
    EXPECT_EQ(a.operatorNew, 0) << "warm solve()";
    EXPECT_EQ(a.eigen, 0) << "warm solve()";
    expectRealSolve("warm solve()", 50);

    // A changed dx_0 (the real-time iteration's feedback phase): solved again from the last
    // solution. Small enough to stay feasible (the bounds have 0.02 of room around the rollout).
    p->dx0_.array() += 0.005;
    a = countAllocations([&] { ipm.computeStatesAndControls(); });
    EXPECT_EQ(a.operatorNew, 0) << "computeStatesAndControls(), changed dx0";
    EXPECT_EQ(a.eigen, 0) << "computeStatesAndControls(), changed dx0";
    expectRealSolve("computeStatesAndControls(), changed dx0", 50);
    EXPECT_LT((ipm.getSolutionState()[0] - p->dx0_).cwiseAbs().maxCoeff(), 1e-12);

    // Unchanged dx_0: nothing to do, and nothing allocated.
    a = countAllocations([&] { ipm.computeStatesAndControls(); });
    EXPECT_EQ(a.operatorNew, 0) << "computeStatesAndControls(), same dx0";
    EXPECT_EQ(a.eigen, 0) << "computeStatesAndControls(), same dx0";
}
}  // namespace

// The counters themselves, so that a zero above means something (the containers outlive the
// counted calls, so that their allocations cannot be optimised away).
TEST(RiccatiIPMNoAllocation, CountersSeeAllocations) {
    std::vector<double> v;
    EXPECT_GT(countAllocations([&] { v.resize(10); }).operatorNew, 0);
    Eigen::VectorXd e;
    EXPECT_GT(countAllocations([&] { e.setZero(10); }).eigen, 0);
    // And the solver's code in this binary: setProblem sizes the workspace, both ways.
    auto p = constrainedProblem<Eigen::Dynamic, 2>(5, 6, 2, 1u);
    RiccatiIPMSolver<Eigen::Dynamic, 2> ipm;
    const Allocations setup = countAllocations([&] { ipm.setProblem(p); });
    EXPECT_GT(setup.operatorNew, 0);
    EXPECT_GT(setup.eigen, 0);
}

TEST(RiccatiIPMNoAllocation, FixedSizes) {
    expectNoAllocations<4, 2>(20, 4, 12u);
}

TEST(RiccatiIPMNoAllocation, DynamicStateDimension) {
    expectNoAllocations<Eigen::Dynamic, 2>(20, 6, 13u);
}

// n = 12: GNRiccatiSolver takes the AVX-512 small-matrix kernels where the CPU has them.
TEST(RiccatiIPMNoAllocation, DynamicStateDimensionSmallMatrixKernels) {
    expectNoAllocations<Eigen::Dynamic, 2>(20, 12, 14u);
}
