// RiccatiIPMSolver against independent solutions: the dense QP's KKT certificate with the active
// set held as equalities (DenseQP.h), the unconstrained Riccati solver, infeasible problems, soft
// constraints, warm starts and a changed initial deviation.
#include <gtest/gtest.h>

#include <ct/optcon/lq/RiccatiIPMSolver.h>
#include <ct/optcon/lq/SmallMatrixKernels.h>

#include "DenseQP.h"
#include "RandomLQ.h"

using namespace ct::optcon;
using ct_test::randomProblem;

namespace {
template <int N>
using StateVectorT = Eigen::Matrix<double, N, 1>;
constexpr double kInf = std::numeric_limits<double>::infinity();

RiccatiIPMSettings tightSettings() {
    RiccatiIPMSettings s;
    s.tolStationarity = 1e-9;
    s.tolEquality = s.tolInequality = 1e-10;
    s.tolComplementarity = 1e-10;
    s.maxIterations = 100;
    return s;
}

template <int N, int M>
Eigen::VectorXd primalOf(const LQOCSolver<N, M>& s, int K) {
    const auto& x = s.getSolutionState();
    const auto& u = s.getSolutionControl();
    const int n = static_cast<int>(x[0].size()), m = K > 0 ? static_cast<int>(u[0].size()) : 0;
    Eigen::VectorXd z((K + 1) * n + K * m);
    for (int k = 0; k <= K; ++k)
        z.segment(k * n, n) = x[k];
    for (int k = 0; k < K; ++k)
        z.segment((K + 1) * n + k * m, m) = u[k];
    return z;
}

//! The dense QP's variables for the IPM's solution: the primal part and, for soft bounds, the
//! optimal violations max(0, bound - value).
Eigen::VectorXd denseVariables(const ct_test::DenseQP& qp, const Eigen::VectorXd& z) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(qp.H.rows());
    w.head(qp.numPrimal) = z;
    for (Eigen::Index i = 0; i < qp.G.rows(); ++i) {
        if (qp.side[static_cast<std::size_t>(i)] >= 2)
            continue;
        // A soft row has its violation variable right after its "violation >= 0" row.
        for (Eigen::Index v = qp.numPrimal; v < qp.G.cols(); ++v)
            if (qp.G(i, v) != 0.0)
                w(v) = std::max(0.0, qp.h(i) - qp.G.row(i).head(qp.numPrimal).dot(z));
    }
    return w;
}

struct CheckResult {
    int active = 0;
    double distance = 0.0;
};

//! Certifies the IPM's solution: the bounds it holds with equality, solved as equalities by the
//! dense KKT, give the same point, non-negative multipliers and no violated inactive bound.
template <int N, int M>
CheckResult expectOptimal(const RiccatiIPMSolver<N, M>& ipm, const LQOCProblem<N, M>& p,
                          double tol = 1e-6) {
    const auto qp = ct_test::buildDenseQP(p);
    const Eigen::VectorXd w = denseVariables(qp, primalOf(ipm, p.getNumberOfStages()));
    std::vector<bool> active(static_cast<std::size_t>(qp.G.rows()));
    CheckResult r;
    for (Eigen::Index i = 0; i < qp.G.rows(); ++i) {
        active[static_cast<std::size_t>(i)] = std::abs(qp.G.row(i).dot(w) - qp.h(i)) < 1e-6;
        r.active += active[static_cast<std::size_t>(i)] ? 1 : 0;
    }
    const auto c = ct_test::certify(qp, active);
    EXPECT_GE(c.minMultiplier, -tol);
    EXPECT_LE(c.maxViolation, tol);
    r.distance = (c.w - w).cwiseAbs().maxCoeff();
    EXPECT_LT(r.distance, tol);
    return r;
}

template <int N, int M>
double maxDifference(const LQOCSolver<N, M>& a, const LQOCSolver<N, M>& b, int K) {
    return (primalOf(a, K) - primalOf(b, K)).cwiseAbs().maxCoeff();
}

template <int N, int M>
std::shared_ptr<LQOCProblem<N, M>> unconstrainedSolution(const LQOCProblem<N, M>& p,
                                                         GNRiccatiSolver<N, M>& riccati) {
    auto free = std::make_shared<LQOCProblem<N, M>>(p);
    free->clearConstraints();
    riccati.setProblem(free);
    riccati.solve();
    riccati.computeStatesAndControls();
    return free;
}

//! Box bounds that some of the unconstrained solution's entries violate, around a feasible
//! trajectory (the rollout with du = 0), so that the problem stays feasible: each entry within
//! fraction * |unconstrained - feasible| + 0.02 of the feasible one, different at every stage.
template <int N, int M>
std::vector<StateVectorT<N>> boxAroundHalf(LQOCProblem<N, M>& p, double fx, double fu) {
    GNRiccatiSolver<N, M> riccati;
    unconstrainedSolution(p, riccati);
    const int K = p.getNumberOfStages();
    p.enableBoxConstraints();
    StateVectorT<N> xf = p.dx0_;
    std::vector<StateVectorT<N>> feasible;
    for (int k = 0; k <= K; ++k) {
        feasible.push_back(xf);
        if (k > 0) {
            const StateVectorT<N> gap = fx * (riccati.getSolutionState()[k] - xf).cwiseAbs() +
                                        StateVectorT<N>::Constant(p.stateDim(), 0.02);
            p.x_lb_[k] = xf - gap;
            p.x_ub_[k] = xf + gap;
        }
        if (k == K)
            break;
        const auto gap = (fu * riccati.getSolutionControl()[k].cwiseAbs()).array() + 0.02;
        p.u_lb_[k] = -gap.matrix();
        p.u_ub_[k] = 0.7 * gap.matrix();
        const StateVectorT<N> next = p.A_[k] * xf + p.b_[k];
        xf = next;
    }
    return feasible;
}
//! ngIntermediate and ngTerminal random rows C dx + D du with bounds around the feasible rollout
//! (du = 0): 0.05 of room below, 0.03 above.
template <int N, int M>
void randomGeneralRows(LQOCProblem<N, M>& p, const std::vector<StateVectorT<N>>& feasible,
                       int ngIntermediate, int ngTerminal, unsigned seed) {
    p.enableGeneralConstraints(ngIntermediate, ngTerminal);
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    const int K = p.getNumberOfStages(), n = p.stateDim(), m = p.controlDim();
    for (int k = 0; k <= K; ++k) {
        const int ng = p.getNumberOfGeneralConstraints(k);
        p.C_[k] = Eigen::MatrixXd::NullaryExpr(ng, n, [&] { return d(gen); });
        if (k < K)
            p.D_[k] = Eigen::MatrixXd::NullaryExpr(ng, m, [&] { return d(gen); });
        const Eigen::VectorXd y = p.C_[k] * feasible[k];
        p.d_lb_[k] = y.array() - 0.05;
        p.d_ub_[k] = y.array() + 0.03;
    }
}
}  // namespace

TEST(RiccatiIPMSolver, UnconstrainedEqualsRiccati) {
    auto p = randomProblem<4, 2>(10, 4, 2, 3u);
    GNRiccatiSolver<4, 2> riccati;
    riccati.setProblem(p);
    riccati.solve();
    riccati.computeStatesAndControls();
    RiccatiIPMSolver<4, 2> ipm;
    ipm.setProblem(p);
    ipm.solve();
    ipm.computeStatesAndControls();
    EXPECT_EQ(ipm.getStatus(), IPMStatus::CONVERGED);
    EXPECT_EQ(ipm.getIterations(), 1);
    EXPECT_LT(maxDifference(ipm, riccati, 10), 1e-10);
    for (int k = 0; k < 10; ++k) {
        EXPECT_LT((ipm.getFeedback()[k] - riccati.getFeedback()[k]).cwiseAbs().maxCoeff(), 1e-10);
        EXPECT_LT((ipm.get_lv()[k] - riccati.get_lv()[k]).cwiseAbs().maxCoeff(), 1e-10);
    }
    // Infinite bounds everywhere are no constraints either.
    p->enableBoxConstraints();
    p->enableGeneralConstraints(3, 2);
    ipm.solve();
    EXPECT_EQ(ipm.getIterations(), 1);
    EXPECT_LT(maxDifference(ipm, riccati, 10), 1e-10);
}

TEST(RiccatiIPMSolver, InactiveBoundsChangeNothing) {
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(12, 5, 3, 8u);
    GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> riccati;
    unconstrainedSolution(*p, riccati);
    p->setBoxConstraints(Eigen::VectorXd::Constant(5, -50), Eigen::VectorXd::Constant(5, 50),
                         Eigen::VectorXd::Constant(3, -50), Eigen::VectorXd::Constant(3, 50));
    p->setGeneralConstraints(Eigen::VectorXd::Constant(2, -80), Eigen::VectorXd::Constant(2, 80),
                             Eigen::MatrixXd::Ones(2, 5), Eigen::MatrixXd::Ones(2, 3));
    RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> ipm(tightSettings());
    ipm.setProblem(p);
    ipm.solve();
    EXPECT_EQ(ipm.getStatus(), IPMStatus::CONVERGED);
    EXPECT_LT(maxDifference(ipm, riccati, 12), 1e-8);
    // The multipliers of far bounds vanish.
    EXPECT_LT(ipm.getLowerBoundMultipliers(5).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RiccatiIPMSolver, ControlBoxMatchesDenseCertificate) {
    for (unsigned seed : {1u, 2u, 3u}) {
        auto p = randomProblem<4, 2>(10, 4, 2, seed);
        GNRiccatiSolver<4, 2> riccati;
        unconstrainedSolution(*p, riccati);
        const double inf = kInf;
        p->setBoxConstraints(Eigen::Vector4d::Constant(-inf), Eigen::Vector4d::Constant(inf),
                             Eigen::Vector2d(-0.3, -0.2), Eigen::Vector2d(0.25, 0.3));
        RiccatiIPMSolver<4, 2> ipm(tightSettings());
        ipm.setProblem(p);
        ipm.solve();
        ASSERT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
        const auto r = expectOptimal(ipm, *p);
        EXPECT_GT(r.active, 2) << "seed " << seed;  // the bounds bind
        EXPECT_GT(maxDifference(ipm, riccati, 10), 1e-2);
        for (const auto& u : ipm.getSolutionControl()) {
            EXPECT_GE(u(0), -0.3 - 1e-9);
            EXPECT_LE(u(1), 0.3 + 1e-9);
        }
    }
}

TEST(RiccatiIPMSolver, StateAndControlBoxesMatchDenseCertificate) {
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(15, 6, 3, 21u);
    boxAroundHalf(*p, 0.5, 0.5);
    RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> ipm(tightSettings());
    ipm.setProblem(p);
    ipm.solve();
    ASSERT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
    const auto r = expectOptimal(ipm, *p);
    EXPECT_GT(r.active, 5);
    // Stage 0's state bounds are not imposed: dx_0 is given, outside them.
    EXPECT_LT((ipm.getSolutionState()[0] - p->dx0_).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RiccatiIPMSolver, GeneralAndTerminalConstraintsMatchDenseCertificate) {
    const int n = 4, m = 2, K = 12;
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(K, n, m, 5u);
    // Around the rollout with du = 0 (feasible by construction), narrower than the free optimum.
    const auto feasible = boxAroundHalf(*p, 1e3, 1e3);
    p->clearConstraints();
    randomGeneralRows(*p, feasible, 2, 3, 9u);
    p->d_lb_[3](1) = -kInf;  // one-sided rows work
    p->d_ub_[4](0) = kInf;
    p->d_lb_[K](2) = p->d_ub_[K](2);  // an equality at the end
    RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> ipm(tightSettings());
    ipm.setProblem(p);
    ipm.solve();
    ASSERT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
    const auto r = expectOptimal(ipm, *p);
    EXPECT_GT(r.active, 3);
    const Eigen::VectorXd yK = p->C_[K] * ipm.getSolutionState()[K];
    EXPECT_NEAR(yK(2), p->d_ub_[K](2), 1e-9);
}

TEST(RiccatiIPMSolver, AllKindsTogetherFixedSize) {
    auto p = randomProblem<4, 2>(20, 4, 2, 12u);
    const auto feasible = boxAroundHalf(*p, 0.6, 0.6);
    Eigen::MatrixXd C(1, 4), D(1, 2);
    C << 1, -1, 0, 0.5;
    D << 0.3, 0.3;
    p->setGeneralConstraints(Eigen::VectorXd::Constant(1, -0.15), Eigen::VectorXd::Constant(1, 0.1),
                             C, D);
    for (int k = 0; k <= 20; ++k) {
        const double y = (C * feasible[k])(0);
        p->d_lb_[k](0) = y - 0.04;
        p->d_ub_[k](0) = y + 0.02;
    }
    RiccatiIPMSolver<4, 2> ipm(tightSettings());
    ipm.setProblem(p);
    ipm.solve();
    ASSERT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
    EXPECT_GT(expectOptimal(ipm, *p).active, 5);
    EXPECT_LT(ipm.getResiduals().complementarity, 1e-10);
    EXPECT_LT(ipm.getIterations(), 40);  // Mehrotra: tens of iterations, not hundreds
}

TEST(RiccatiIPMSolver, SoftConstraintsMatchDenseCertificate) {
    auto p = randomProblem<4, 2>(12, 4, 2, 4u);
    boxAroundHalf(*p, 0.4, 0.4);
    auto hard = std::make_shared<LQOCProblem<4, 2>>(*p);
    // Quadratic and linear penalties on different entries; entry 2 of the state stays hard.
    p->setSoftBoxConstraints(Eigen::Vector4d(10, 0, 0, 3), Eigen::Vector4d(0, 0.5, 0, 1),
                             Eigen::Vector2d(0, 5), Eigen::Vector2d(0.2, 0));
    RiccatiIPMSolver<4, 2> ipm(tightSettings());
    ipm.setProblem(p);
    ipm.solve();
    ASSERT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
    expectOptimal(ipm, *p);
    // Soft bounds with small weights are violated somewhere; the hard entry is not.
    double violation = 0.0;
    for (int k = 1; k <= 12; ++k) {
        const auto& x = ipm.getSolutionState()[k];
        violation = std::max(violation, (x - p->x_ub_[k]).maxCoeff());
        EXPECT_LE(x(2), p->x_ub_[k](2) + 1e-9);
        EXPECT_GE(x(2), p->x_lb_[k](2) - 1e-9);
    }
    EXPECT_GT(violation, 1e-3);

    // An exact (l1) penalty above the multipliers gives the hard solution.
    RiccatiIPMSolver<4, 2> hardIpm(tightSettings());
    hardIpm.setProblem(hard);
    hardIpm.solve();
    auto exact = std::make_shared<LQOCProblem<4, 2>>(*hard);
    exact->setSoftBoxConstraints(Eigen::Vector4d::Zero(), Eigen::Vector4d::Constant(1e3),
                                 Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(1e3));
    RiccatiIPMSolver<4, 2> exactIpm(tightSettings());
    exactIpm.setProblem(exact);
    exactIpm.solve();
    ASSERT_EQ(exactIpm.getStatus(), IPMStatus::CONVERGED) << exactIpm.report();
    EXPECT_LT(maxDifference(exactIpm, hardIpm, 12), 1e-7);
}

TEST(RiccatiIPMSolver, SoftGeneralConstraints) {
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(8, 3, 2, 6u);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 3), D = Eigen::MatrixXd::Zero(2, 2);
    C << 1, 1, 0, 0, 0, 1;
    D << 0, 0, 1, -1;
    p->setGeneralConstraints(Eigen::Vector2d(-0.1, -0.1), Eigen::Vector2d(0.1, 0.1), C, D);
    p->setSoftGeneralConstraints(Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(0.0, 0.3),
                                 Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(0.0, 0.3));
    RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> ipm(tightSettings());
    ipm.setProblem(p);
    ipm.solve();
    ASSERT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
    EXPECT_GT(expectOptimal(ipm, *p).active, 2);
}

TEST(RiccatiIPMSolver, ContradictoryBoundsAreInfeasible) {
    auto p = randomProblem<2, 1>(5, 2, 1, 2u);
    EXPECT_THROW(p->setBoxConstraints(Eigen::Vector2d(1, -1), Eigen::Vector2d(0, 1),
                                      Eigen::Vector2d::Constant(-1).head<1>(),
                                      Eigen::Vector2d::Constant(1).head<1>()),
                 ct::Error);
    // Written stage by stage (as the nonlinear solvers do): found at solve time.
    p->enableBoxConstraints();
    p->u_lb_[3](0) = 0.5;
    p->u_ub_[3](0) = 0.4;
    RiccatiIPMSolver<2, 1> ipm;
    ipm.setProblem(p);
    try {
        ipm.solve();
        ADD_FAILURE() << "no error";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("stage 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("control"), std::string::npos) << e.what();
    }
    EXPECT_EQ(ipm.getStatus(), IPMStatus::INFEASIBLE);
}

TEST(RiccatiIPMSolver, UnreachableStateBoundIsInfeasible) {
    // dx_1 = dx_0 + du_0 with |du| <= 0.1 cannot reach dx_1 >= 1 from dx_0 = 0.
    auto p = std::make_shared<LQOCProblem<1, 1>>(3);
    Eigen::Matrix<double, 1, 1> one, zero, small;
    one << 1.0;
    zero << 0.0;
    small << 0.1;
    p->setFromTimeInvariantLinearQuadraticProblem(one, one, zero, one, zero, one, zero, zero, one,
                                                  zero);
    p->setBoxConstraints(one, one * 2.0, -small, small);
    RiccatiIPMSolver<1, 1> ipm;
    ipm.setProblem(p);
    EXPECT_THROW(ipm.solve(), ct::Error);
    EXPECT_EQ(ipm.getStatus(), IPMStatus::INFEASIBLE) << ipm.report();
    // The same bounds made soft are solved, violating the state bound by the least amount.
    p->setSoftBoxConstraints(one * 10.0, one, zero, zero);
    ipm.solve();
    EXPECT_EQ(ipm.getStatus(), IPMStatus::CONVERGED) << ipm.report();
    EXPECT_NEAR(ipm.getSolutionControl()[0](0), 0.1, 1e-7);
}

TEST(RiccatiIPMSolver, WarmStartTakesFewerIterations) {
    auto p = randomProblem<4, 2>(30, 4, 2, 17u);
    boxAroundHalf(*p, 0.5, 0.5);
    RiccatiIPMSettings cold = tightSettings();
    RiccatiIPMSolver<4, 2> coldIpm(cold), warmIpm(cold);
    coldIpm.setProblem(p);
    coldIpm.solve();
    ASSERT_EQ(coldIpm.getStatus(), IPMStatus::CONVERGED);
    warmIpm.setProblem(p);
    warmIpm.solve();
    RiccatiIPMSettings warm = cold;
    warm.warmStart = true;
    warmIpm.configure(warm);
    // A slightly different problem: warm from the last solution against cold.
    for (auto& q : p->qv_)
        q *= 1.02;
    coldIpm.solve();
    warmIpm.solve();
    ASSERT_EQ(warmIpm.getStatus(), IPMStatus::CONVERGED);
    EXPECT_LT(maxDifference(coldIpm, warmIpm, 30), 1e-8);
    EXPECT_LT(warmIpm.getIterations(), coldIpm.getIterations());
}

TEST(RiccatiIPMSolver, ChangedInitialDeviationIsSolvedAgain) {
    auto p = randomProblem<4, 2>(10, 4, 2, 30u);
    boxAroundHalf(*p, 0.5, 0.5);
    RiccatiIPMSolver<4, 2> ipm(tightSettings());
    ipm.setProblem(p);
    ipm.solve();
    const int before = ipm.getIterations();
    p->dx0_.array() += 0.005;  // small enough to stay feasible (the bounds have 0.02 of room)
    ipm.computeStatesAndControls();
    EXPECT_GT(ipm.getIterations(), 0);
    EXPECT_LT(ipm.getIterations(), before);  // from the last solution
    expectOptimal(ipm, *p);
    EXPECT_LT((ipm.getSolutionState()[0] - p->dx0_).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RiccatiIPMSolver, ChangedInitialDeviationCanTakeThePolicy) {
    // resolveForNewInitialState = false: the feedback of a real-time iteration, du = lv + L dx
    // rolled through the dynamics from the new dx_0, without further iterations.
    auto p = randomProblem<4, 2>(10, 4, 2, 30u);
    boxAroundHalf(*p, 0.5, 0.5);
    RiccatiIPMSettings s = tightSettings();
    s.resolveForNewInitialState = false;
    RiccatiIPMSolver<4, 2> ipm(s);
    ipm.setProblem(p);
    ipm.solve();
    std::vector<Eigen::Vector2d> lv(10);
    std::vector<Eigen::Matrix<double, 2, 4>> L(10);
    for (int k = 0; k < 10; ++k) {
        lv[k] = ipm.get_lv()[k];
        L[k] = ipm.getFeedback()[k];
    }
    const int iterations = ipm.getIterations();
    p->dx0_.array() += 0.005;
    ipm.computeStatesAndControls();
    EXPECT_EQ(ipm.getIterations(), iterations);  // no new iteration
    Eigen::Vector4d x = p->dx0_;
    for (int k = 0; k < 10; ++k) {
        ASSERT_LT((ipm.getSolutionState()[k] - x).cwiseAbs().maxCoeff(), 1e-12) << "stage " << k;
        const Eigen::Vector2d u = lv[k] + L[k] * x;
        EXPECT_LT((ipm.getSolutionControl()[k] - u).cwiseAbs().maxCoeff(), 1e-12) << "stage " << k;
        x = p->A_[k] * x + p->B_[k] * u + p->b_[k];
    }
    // Close to the re-solved QP (a first-order step of its solution), but not equal to it.
    RiccatiIPMSolver<4, 2> exact(tightSettings());
    exact.setProblem(p);
    exact.solve();
    const double d = maxDifference(ipm, exact, 10);
    EXPECT_GT(d, 0.0);
    EXPECT_LT(d, 0.05);
}

TEST(RiccatiIPMSolver, KernelAndEigenProductsAgreeWithGeneralRows) {
    // n = 14 takes the small-matrix kernels where the CPU has them (also for the rank updates
    // of the general rows); Eigen's products give the same solution.
    const int n = 14, m = 5, K = 15;
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(K, n, m, 41u);
    const auto feasible = boxAroundHalf(*p, 0.5, 0.5);
    randomGeneralRows(*p, feasible, 6, 0, 3u);
    RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> eigen(tightSettings()), fast(tightSettings());
    eigen.setMatrixProducts(RiccatiProducts::Eigen);
    eigen.setProblem(p);
    fast.setProblem(p);
    EXPECT_FALSE(eigen.usesSmallMatrixKernels());
    EXPECT_EQ(fast.usesSmallMatrixKernels(), ct::optcon::smallkernels::available());
    eigen.solve();
    fast.solve();
    ASSERT_EQ(eigen.getStatus(), IPMStatus::CONVERGED) << eigen.report();
    ASSERT_EQ(fast.getStatus(), IPMStatus::CONVERGED) << fast.report();
    const auto r = expectOptimal(eigen, *p);
    EXPECT_GT(r.active, 3);
    EXPECT_LT(maxDifference(eigen, fast, K), 1e-8);
    // Each instruction set's kernels, forced, whatever Auto picked.
    namespace sk = ct::optcon::smallkernels;
    const std::pair<RiccatiProducts, sk::KernelIsa> forced[] = {
        {RiccatiProducts::Avx2Kernels, sk::KernelIsa::Avx2},
        {RiccatiProducts::Avx512Kernels, sk::KernelIsa::Avx512}};
    for (const auto& [products, isa] : forced) {
        if (!sk::supported(isa))
            continue;
        RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> onIsa(tightSettings());
        onIsa.setMatrixProducts(products);
        onIsa.setProblem(p);
        onIsa.solve();
        ASSERT_EQ(onIsa.getStatus(), IPMStatus::CONVERGED) << sk::isaName(isa);
        EXPECT_LT(maxDifference(eigen, onIsa, K), 1e-8) << sk::isaName(isa);
    }
}

TEST(RiccatiIPMSolver, StagewisePassEqualsSolve) {
    // beginBackwardPass, backwardStage(K-1 .. 0), endBackwardPass (the shooting solvers'
    // pipeline) against solve(), cold and warm, with every kind of row.
    const int n = 5, m = 2, K = 12;
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(K, n, m, 52u);
    const auto feasible = boxAroundHalf(*p, 0.5, 0.5);
    randomGeneralRows(*p, feasible, 2, 1, 8u);
    p->setSoftGeneralConstraints(Eigen::VectorXd::Constant(2, 3.0), Eigen::VectorXd::Zero(2),
                                 Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
    RiccatiIPMSettings s = tightSettings();
    s.warmStart = true;
    RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> whole(s), staged(s);
    ASSERT_TRUE(staged.supportsStagewiseBackwardPass());
    whole.setProblem(p);
    staged.setProblem(p);
    for (int round = 0; round < 2; ++round) {  // cold, then warm from the last solution
        whole.solve();
        staged.beginBackwardPass();
        for (int k = K - 1; k >= 0; --k)
            staged.backwardStage(k);
        staged.endBackwardPass();
        ASSERT_EQ(staged.getStatus(), IPMStatus::CONVERGED) << staged.report();
        EXPECT_EQ(staged.getIterations(), whole.getIterations()) << "round " << round;
        EXPECT_LT(maxDifference(staged, whole, K), 1e-12) << "round " << round;
        for (int k = 0; k < K; ++k)
            EXPECT_LT((staged.getFeedback()[k] - whole.getFeedback()[k]).cwiseAbs().maxCoeff(),
                      1e-10);
        if (round == 0)
            expectOptimal(staged, *p);
        for (auto& q : p->qv_)  // a new problem for the warm round
            q *= 1.1;
    }
}

TEST(RiccatiIPMSolver, StagewisePassChecksOrderAndData) {
    const int K = 6;
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(K, 3, 2, 61u);
    boxAroundHalf(*p, 0.5, 0.5);
    RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic> ipm(tightSettings());
    ipm.setProblem(p);
    EXPECT_THROW(ipm.backwardStage(K - 1), ct::Error);  // not begun
    ipm.beginBackwardPass();
    EXPECT_THROW(ipm.backwardStage(K - 2), ct::Error);  // a stage skipped
    ipm.backwardStage(K - 1);
    EXPECT_THROW(ipm.endBackwardPass(), ct::Error);  // stages left
    // A stage with a wrong shape or a NaN is named when it comes, before it is used.
    p->R_[2].resize(3, 3);
    ipm.beginBackwardPass();
    for (int k = K - 1; k > 2; --k)
        ipm.backwardStage(k);
    try {
        ipm.backwardStage(2);
        ADD_FAILURE() << "a 3 x 3 R was taken";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("stage 2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("R"), std::string::npos) << e.what();
    }
    p->R_[2] = Eigen::MatrixXd::Identity(2, 2);
    p->dx0_(1) = std::numeric_limits<double>::quiet_NaN();
    ipm.beginBackwardPass();
    for (int k = K - 1; k > 0; --k)
        ipm.backwardStage(k);
    EXPECT_THROW(ipm.backwardStage(0), ct::Error);
    EXPECT_THROW(ipm.computeStatesAndControls(), ct::Error);  // no solution after a failed pass
}

TEST(RiccatiIPMSolver, PolicyReproducesTheSolution) {
    auto p = randomProblem<4, 2>(10, 4, 2, 31u);
    boxAroundHalf(*p, 0.5, 0.5);
    RiccatiIPMSolver<4, 2> ipm;
    ipm.setProblem(p);
    ipm.solve();
    for (int k = 0; k < 10; ++k) {
        const Eigen::Vector2d du =
            ipm.get_lv()[k] + ipm.getFeedback()[k] * ipm.getSolutionState()[k];
        EXPECT_LT((du - ipm.getSolutionControl()[k]).cwiseAbs().maxCoeff(), 1e-12);
    }
    // The feedback is not the unconstrained one where bounds bind.
    GNRiccatiSolver<4, 2> riccati;
    unconstrainedSolution(*p, riccati);
    double d = 0.0;
    for (int k = 0; k < 10; ++k)
        d = std::max(d, (ipm.getFeedback()[k] - riccati.getFeedback()[k]).cwiseAbs().maxCoeff());
    EXPECT_GT(d, 1e-3);
}

TEST(RiccatiIPMSolver, ShiftedWarmStartKeepsTheMultipliers) {
    auto p = randomProblem<4, 2>(10, 4, 2, 33u);
    boxAroundHalf(*p, 0.5, 0.5);
    RiccatiIPMSolver<4, 2> ipm;
    ipm.setProblem(p);
    ipm.solve();
    const Eigen::VectorXd lam3 = ipm.getLowerBoundMultipliers(3);
    const Eigen::VectorXd lam9 = ipm.getLowerBoundMultipliers(9);
    ipm.shiftWarmStart(2);
    EXPECT_EQ(ipm.getLowerBoundMultipliers(1), lam3);
    EXPECT_EQ(ipm.getLowerBoundMultipliers(8), lam9);  // the tail repeats the last stage
    EXPECT_EQ(ipm.getLowerBoundMultipliers(9), lam9);
    EXPECT_EQ(ipm.getSolutionControl()[0], Eigen::Vector2d::Zero());
}

TEST(RiccatiIPMSolver, BadInputIsReported) {
    RiccatiIPMSettings s;
    s.maxIterations = 0;
    EXPECT_THROW((RiccatiIPMSolver<2, 1>{s}), ct::Error);
    s = RiccatiIPMSettings();
    s.fractionToBoundary = 1.0;
    EXPECT_THROW((RiccatiIPMSolver<2, 1>{s}), ct::Error);
    s = RiccatiIPMSettings();
    s.tolComplementarity = -1.0;
    EXPECT_THROW((RiccatiIPMSolver<2, 1>{s}), ct::Error);
    RiccatiIPMSolver<2, 1> ipm;
    EXPECT_THROW(ipm.solve(), ct::Error);                     // no problem
    EXPECT_THROW(ipm.computeStatesAndControls(), ct::Error);  // nothing solved
    auto p = randomProblem<2, 1>(4, 2, 1, 1u);
    p->enableBoxConstraints();
    EXPECT_THROW(p->setSoftBoxConstraints(Eigen::Vector2d(-1, 0), Eigen::Vector2d::Zero(),
                                          Eigen::Matrix<double, 1, 1>::Zero(),
                                          Eigen::Matrix<double, 1, 1>::Zero()),
                 ct::Error);
    p->u_lb_[1](0) = std::numeric_limits<double>::quiet_NaN();
    ipm.setProblem(p);
    EXPECT_THROW(ipm.solve(), ct::Error);
    p->u_lb_[1](0) = -1.0;
    p->enableGeneralConstraints(1, 1);
    p->C_[2](0, 0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(ipm.solve(), ct::Error);
    p->C_[2](0, 0) = 0.0;
    p->d_lb_[2].resize(3);  // a row count that disagrees with C
    EXPECT_THROW(ipm.solve(), ct::Error);
}
