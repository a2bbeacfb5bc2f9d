// Cost terms and containers: analytic derivatives against central differences of the values,
// the code-generated CostFunctionAD against CostFunctionAnalytical, activations, bad input.
#include <gtest/gtest.h>

#include <ct/core/types/ArrayTypes.h>
#include <ct/optcon/costfunction/CostFunctionAD.h>
#include <ct/optcon/costfunction/CostFunctionAnalytical.h>
#include <ct/optcon/costfunction/activation/BarrierActivation.h>
#include <ct/optcon/costfunction/activation/LinearActivation.h>
#include <ct/optcon/costfunction/activation/PeriodicActivation.h>
#include <ct/optcon/costfunction/activation/RBFGaussActivation.h>
#include <ct/optcon/costfunction/activation/SingleActivation.h>
#include <ct/optcon/costfunction/term/TermLinear.h>
#include <ct/optcon/costfunction/term/TermMixed.h>
#include <ct/optcon/costfunction/term/TermQuadMult.h>
#include <ct/optcon/costfunction/term/TermQuadTracking.h>
#include <ct/optcon/costfunction/term/TermQuadratic.h>
#include <ct/optcon/costfunction/term/TermSmoothAbs.h>
#include <ct/optcon/costfunction/term/TermStateBarrier.h>
#include <unistd.h>
#include <cstdlib>

using namespace ct::optcon;
using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
using Approx = QuadraticApproximation<3, 2>;

namespace {

std::vector<std::shared_ptr<TermBase<3, 2>>> allTerms() {
    Eigen::Matrix3d Q;
    Q << 2, 0.5, 0, 0.5, 1, 0.2, 0, 0.2, 3;
    Eigen::Matrix2d R;
    R << 1, 0.1, 0.1, 0.5;
    Eigen::Matrix<double, 2, 3> P;
    P << 0.3, -0.2, 0.1, 0.0, 0.4, -0.5;
    std::vector<std::shared_ptr<TermBase<3, 2>>> terms;
    terms.push_back(
        std::make_shared<TermQuadratic<3, 2>>(Q, R, Vec3(0.1, -0.2, 0.3), Vec2(0.5, -0.5)));
    terms.push_back(std::make_shared<TermMixed<3, 2>>(P));
    terms.push_back(
        std::make_shared<TermQuadMult<3, 2>>(Q, R, Vec3(0.2, 0.1, 0.0), Vec2(0.1, 0.3)));
    terms.push_back(std::make_shared<TermLinear<3, 2>>(Vec3(1, -2, 0.5), Vec2(0.3, 0.7), 1.5));
    ct::core::StateVectorArray<3> xs = {Vec3(0, 0, 0), Vec3(1, 2, 3)};
    ct::core::ControlVectorArray<2> us = {Vec2(0, 0), Vec2(-1, 1)};
    ct::core::StateTrajectory<3> xTraj(xs, 1.0, 0.0, ct::core::LIN);
    ct::core::ControlTrajectory<2> uTraj(us, 1.0, 0.0, ct::core::LIN);
    terms.push_back(std::make_shared<TermQuadTracking<3, 2>>(Q, R, xTraj, uTraj));
    const double inf = std::numeric_limits<double>::infinity();
    terms.push_back(std::make_shared<TermStateBarrier<3, 2>>(Vec3(-0.5, -inf, 0.0),
                                                             Vec3(0.5, 0.2, inf), 50.0, 0.1));
    terms.push_back(std::make_shared<TermSmoothAbs<3, 2>>(Vec3(1, 2, 0), Vec2(0.5, 1),
                                                          Vec3(0.2, 0, 0), Vec2(0, 0.1), 0.05));
    return terms;
}

// Gradient and Hessian of l by central differences of evaluateLocal.
Approx numericalApproximation(TermBase<3, 2>& term, const Vec3& x, const Vec2& u, double t) {
    Eigen::Matrix<double, 5, 1> z;
    z << x, u;
    auto f = [&](const Eigen::Matrix<double, 5, 1>& zz) {
        return term.evaluateLocal(zz.head<3>(), zz.tail<2>(), t);
    };
    const double h = 1e-4;
    Eigen::Matrix<double, 5, 1> g;
    Eigen::Matrix<double, 5, 5> H;
    for (int i = 0; i < 5; ++i) {
        Eigen::Matrix<double, 5, 1> e = Eigen::Matrix<double, 5, 1>::Zero();
        e(i) = h;
        g(i) = (f(z + e) - f(z - e)) / (2 * h);
        for (int j = 0; j < 5; ++j) {
            Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();
            d(j) = h;
            H(i, j) = (f(z + e + d) - f(z + e - d) - f(z - e + d) + f(z - e - d)) / (4 * h * h);
        }
    }
    Approx a;
    a.setZero(3, 2);
    a.value = f(z);
    a.lx = g.head<3>();
    a.lu = g.tail<2>();
    a.lxx = H.topLeftCorner<3, 3>();
    a.luu = H.bottomRightCorner<2, 2>();
    a.lux = H.bottomLeftCorner<2, 3>();
    return a;
}

double maxDifference(const Approx& a, const Approx& b) {
    double d = std::abs(a.value - b.value);
    d = std::max(d, (a.lx - b.lx).cwiseAbs().maxCoeff());
    d = std::max(d, (a.lu - b.lu).cwiseAbs().maxCoeff());
    d = std::max(d, (a.lxx - b.lxx).cwiseAbs().maxCoeff());
    d = std::max(d, (a.luu - b.luu).cwiseAbs().maxCoeff());
    return std::max(d, (a.lux - b.lux).cwiseAbs().maxCoeff());
}

const Vec3 kX(0.7, 0.4, -0.3);  // outside two barrier bounds
const Vec2 kU(-0.2, 0.9);

}  // namespace

TEST(CostTerms, AnalyticDerivativesMatchCentralDifferences) {
    for (const auto& term : allTerms()) {
        Approx analytic;
        analytic.setZero(3, 2);
        term->addQuadraticApproximation(kX, kU, 0.4, 1.0, analytic);
        const Approx numeric = numericalApproximation(*term, kX, kU, 0.4);
        EXPECT_LT(maxDifference(analytic, numeric), 1e-5) << term->name();
        EXPECT_NEAR(analytic.value, term->evaluateLocal(kX, kU, 0.4), 1e-14) << term->name();
    }
}

TEST(CostTerms, QuadraticTermHasTheOriginalConventionWithoutOneHalf) {
    const Eigen::Matrix3d Q = Vec3(1, 2, 3).asDiagonal();
    const Eigen::Matrix2d R = Vec2(4, 5).asDiagonal();
    TermQuadratic<3, 2> term(Q, R, Vec3(1, 0, 0), Vec2(0, 1));
    // (0.7-1)^2*1 + 0.4^2*2 + 0.3^2*3 + 0.2^2*4 + 0.1^2*5
    EXPECT_NEAR(term.evaluate(kX, kU, 0.0), 0.09 + 0.32 + 0.27 + 0.16 + 0.05, 1e-14);
}

TEST(CostTerms, BarrierIsQuadraticOutsideAndVanishesInside) {
    const double inf = std::numeric_limits<double>::infinity();
    TermStateBarrier<3, 2> barrier(Vec3(-1, -inf, -inf), Vec3(1, inf, inf), 10.0, 0.001);
    EXPECT_NEAR(barrier.evaluate(Vec3(1.5, 0, 0), kU, 0.0), 10.0 * 0.25, 1e-6);
    EXPECT_LT(barrier.evaluate(Vec3(0.5, 100, -100), kU, 0.0), 1e-12);
}

TEST(CostFunction, ADEqualsAnalyticalInterpretedAndCompiled) {
    char tmpl[] = "/tmp/ct-cost-test-XXXXXX";
    ct::core::codegen::JitSettings jit;
    jit.cacheDir = ::mkdtemp(tmpl);
    CostFunctionAnalytical<3, 2> analytical;
    CostFunctionAD<3, 2> ad;
    for (const auto& term : allTerms()) {
        analytical.addIntermediateTerm(term);
        ad.addIntermediateTerm(std::shared_ptr<TermBase<3, 2>>(term->clone()));
    }
    auto final =
        std::make_shared<TermQuadratic<3, 2>>(Eigen::Matrix3d::Identity(), Eigen::Matrix2d::Zero());
    final->setTimeActivation(std::make_shared<RBFGaussActivation>(1.0, 0.5));
    analytical.addFinalTerm(final);
    ad.addFinalTerm(std::shared_ptr<TermBase<3, 2>>(final->clone()));
    auto compare = [&](double t) {
        analytical.setCurrentStateAndControl(kX, kU, t);
        ad.setCurrentStateAndControl(kX, kU, t);
        EXPECT_LT(maxDifference(analytical.intermediate(), ad.intermediate()), 1e-12) << t;
        EXPECT_LT(maxDifference(analytical.terminal(), ad.terminal()), 1e-12) << t;
        EXPECT_NEAR(analytical.evaluateIntermediate(), ad.intermediate().value, 1e-12);
    };
    compare(0.3);  // interpreted graph
    ad.compileJIT("ct_cost_test", jit);
    ASSERT_TRUE(ad.isCompiled());
    compare(0.3);
    compare(0.8);  // another reference point of the tracking term, same compiled code
    std::unique_ptr<CostFunctionQuadratic<3, 2>> clone(ad.clone());
    clone->setCurrentStateAndControl(kX, kU, 0.8);
    EXPECT_LT(maxDifference(clone->intermediate(), analytical.intermediate()), 1e-12);
}

TEST(CostFunction, ActivationsScaleTerms) {
    EXPECT_EQ(SingleActivation(0.5, 1.0).computeActivation(0.7), 1.0);
    EXPECT_EQ(SingleActivation(0.5, 1.0).computeActivation(1.1), 0.0);
    const PeriodicActivation periodic(0.5, 0.4, 0.0, 0.1);  // on 0.2 s of every 0.4 s from 0.1 s
    EXPECT_EQ(periodic.computeActivation(0.05), 0.0);
    EXPECT_EQ(periodic.computeActivation(0.2), 1.0);
    EXPECT_EQ(periodic.computeActivation(0.45), 0.0);
    EXPECT_EQ(periodic.computeActivation(0.55), 1.0);
    EXPECT_NEAR(RBFGaussActivation(1.0, 0.5).computeActivation(1.5), std::exp(-0.5), 1e-15);
    EXPECT_NEAR(BarrierActivation(0.0, 1.0, 1e3).computeActivation(0.5), 1.0, 1e-12);
    EXPECT_LT(BarrierActivation(0.0, 1.0, 1e3).computeActivation(1.1), 1e-40);
    EXPECT_NEAR(LinearActivation(0.0, 1.0, 2.0, 0.5).computeActivation(0.25), 1.0, 1e-15);

    CostFunctionAnalytical<3, 2> cost;
    auto term = std::make_shared<TermLinear<3, 2>>(Vec3(1, 0, 0), Vec2(0, 0), 0.0);
    term->setTimeActivation(std::make_shared<LinearActivation>(0.0, 1.0, 2.0, 0.5));
    cost.addIntermediateTerm(term);
    cost.setCurrentStateAndControl(kX, kU, 0.25);
    EXPECT_NEAR(cost.evaluateIntermediate(), 0.7, 1e-15);
    EXPECT_NEAR(cost.stateDerivativeIntermediate()(0), 1.0, 1e-15);
}

TEST(CostFunction, RejectsBadInput) {
    Eigen::Matrix3d notPsd = Vec3(1, -1, 1).asDiagonal();
    EXPECT_THROW((TermQuadratic<3, 2>(notPsd, Eigen::Matrix2d::Identity())), ct::Error);
    Eigen::Matrix3d notSymmetric = Eigen::Matrix3d::Identity();
    notSymmetric(0, 2) = 0.5;
    EXPECT_THROW((TermQuadratic<3, 2>(notSymmetric, Eigen::Matrix2d::Identity())), ct::Error);
    EXPECT_THROW((TermStateBarrier<3, 2>(Vec3(1, 0, 0), Vec3(0, 1, 1), 1.0)), ct::Error);
    EXPECT_THROW(SingleActivation(1.0, 0.5), ct::Error);
    EXPECT_THROW(PeriodicActivation(1.5, 1.0, 0.0, 0.0), ct::Error);

    CostFunctionAnalytical<Eigen::Dynamic, Eigen::Dynamic> cost(3, 2);
    auto wrongSize = std::make_shared<TermQuadratic<Eigen::Dynamic, Eigen::Dynamic>>(
        Eigen::MatrixXd::Identity(4, 4), Eigen::MatrixXd::Identity(2, 2));
    EXPECT_THROW(cost.addIntermediateTerm(wrongSize), ct::Error);
    EXPECT_THROW(cost.addIntermediateTerm(nullptr), ct::Error);
    EXPECT_THROW(cost.setCurrentStateAndControl(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)),
                 ct::Error);
    EXPECT_THROW(cost.setCurrentStateAndControl(Eigen::VectorXd::Constant(3, std::nan("")),
                                                Eigen::VectorXd::Zero(2)),
                 ct::Error);
}
