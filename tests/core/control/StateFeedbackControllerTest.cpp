#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

namespace {
// Policy on t_k = 0, 0.1, 0.2 (K = 2): x_ref(t_k) = [k, 0], u_ff = 10 k, K = [k+1, 1].
struct Policy {
    StateVectorArray<2> xRef;
    ControlVectorArray<1> uff;
    FeedbackArray<2, 1> K;
    Policy() {
        for (int k = 0; k < 3; ++k)
            xRef.push_back(StateVector<2>(k, 0.0));
        for (int k = 0; k < 2; ++k) {
            uff.push_back(ControlVector<1>::Constant(10.0 * k));
            FeedbackMatrix<2, 1> Kk;
            Kk << k + 1.0, 1.0;
            K.push_back(Kk);
        }
    }
};
}  // namespace

TEST(StateFeedbackController, ZeroOrderHold) {
    Policy p;
    StateFeedbackController<2, 1> pi(p.xRef, p.uff, p.K, 0.1);
    StateVector<2> x(0.5, 2.0);
    ControlVector<1> u;
    // t = 0.05: stage 0, u = 0 + [1 1] ([0.5 2] - [0 0]) = 2.5
    pi.computeControl(x, 0.05, u);
    EXPECT_DOUBLE_EQ(u(0), 2.5);
    // t = 0.15: stage 1, u = 10 + [2 1] ([0.5 2] - [1 0]) = 11
    pi.computeControl(x, 0.15, u);
    EXPECT_DOUBLE_EQ(u(0), 11.0);
    // Discrete time: stage n directly.
    pi.computeControl(x, 1, u);
    EXPECT_DOUBLE_EQ(u(0), 11.0);
}

TEST(StateFeedbackController, LinearInterpolation) {
    Policy p;
    StateFeedbackController<2, 1> pi(p.xRef, p.uff, p.K, 0.1, 0.0, LIN);
    StateVector<2> x(0.5, 2.0);
    ControlVector<1> u;
    // t = 0.05: u_ff = 5, K = [1.5 1], x_ref = [0.5 0] -> u = 5 + 2 = 7
    pi.computeControl(x, 0.05, u);
    EXPECT_NEAR(u(0), 7.0, 1e-12);
}

TEST(StateFeedbackController, HoldsTheLastValuesPastTheHorizonAndHonoursT0) {
    Policy p;
    StateFeedbackController<2, 1> pi(p.xRef, p.uff, p.K, 0.1, 1.0);
    StateVector<2> x(2.0, 0.0);
    ControlVector<1> u;
    // t = 5 is past t_K = 1.2: u_ff = 10, K = [2 1], x_ref = [2 0] -> u = 10
    pi.computeControl(x, 5.0, u);
    EXPECT_DOUBLE_EQ(u(0), 10.0);
    // t = 1.05 is stage 0 of a policy that starts at t0 = 1.
    pi.computeControl(x, 1.05, u);
    EXPECT_DOUBLE_EQ(u(0), 2.0);
}

TEST(StateFeedbackController, RejectsInconsistentArrays) {
    Policy p;
    StateVectorArray<2> shortRef(p.xRef.begin(), p.xRef.end() - 1);
    EXPECT_THROW((StateFeedbackController<2, 1>(shortRef, p.uff, p.K, 0.1)), ct::Error);
    EXPECT_THROW((StateFeedbackController<2, 1>(p.xRef, p.uff, p.K, 0.0)), ct::Error);
    auto badUff = p.uff;
    badUff[1](0) = std::nan("");
    EXPECT_THROW((StateFeedbackController<2, 1>(p.xRef, badUff, p.K, 0.1)), ct::Error);
    StateFeedbackController<2, 1> empty;
    ControlVector<1> u;
    EXPECT_THROW(empty.computeControl(StateVector<2>::Zero(), 0.0, u), ct::Error);
    StateFeedbackController<2, 1> pi(p.xRef, p.uff, p.K, 0.1);
    EXPECT_THROW(pi.computeControl(StateVector<2>::Zero(), 2, u), ct::Error);
}

TEST(StateFeedbackController, DynamicSizeMatchesFixedAndChecksDimensions) {
    Policy p;
    StateVectorArray<Eigen::Dynamic> xRef(p.xRef.begin(), p.xRef.end());
    ControlVectorArray<Eigen::Dynamic> uff(p.uff.begin(), p.uff.end());
    FeedbackArray<Eigen::Dynamic, Eigen::Dynamic> K(p.K.begin(), p.K.end());
    StateFeedbackController<Eigen::Dynamic, Eigen::Dynamic> dyn(xRef, uff, K, 0.1, 0.0, LIN);
    StateFeedbackController<2, 1> fixed(p.xRef, p.uff, p.K, 0.1, 0.0, LIN);
    Eigen::VectorXd x(2), u;
    x << 0.3, -0.7;
    ControlVector<1> uFixed;
    for (double t : {0.0, 0.033, 0.1, 0.17, 0.2, 0.4}) {
        dyn.computeControl(x, t, u);
        fixed.computeControl(StateVector<2>(x), t, uFixed);
        EXPECT_EQ(u(0), uFixed(0)) << "t = " << t;
    }
    Eigen::VectorXd wrong(3);
    wrong.setZero();
    EXPECT_THROW(dyn.computeControl(wrong, 0.0, u), ct::Error);
    auto badK = K;
    badK[0] = Eigen::MatrixXd::Zero(2, 2);
    EXPECT_THROW((StateFeedbackController<Eigen::Dynamic, Eigen::Dynamic>(xRef, uff, badK, 0.1)),
                 ct::Error);
}
