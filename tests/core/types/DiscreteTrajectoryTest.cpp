#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

namespace {
StateTrajectory<2> makeRamp(InterpolationType type) {
    // x(t_k) = [t_k, 2 t_k] at t_k = 0, 0.5, 1.0
    StateVectorArray<2> xs;
    for (double t : {0.0, 0.5, 1.0})
        xs.push_back(StateVector<2>(t, 2.0 * t));
    return StateTrajectory<2>(xs, 0.5, 0.0, type);
}
}  // namespace

TEST(DiscreteTrajectory, LinearInterpolationIsExactOnARamp) {
    auto traj = makeRamp(LIN);
    const StateVector<2> x = traj.eval(0.3);
    EXPECT_NEAR(x(0), 0.3, 1e-15);
    EXPECT_NEAR(x(1), 0.6, 1e-15);
    EXPECT_NEAR(traj.eval(1.0)(1), 2.0, 1e-15);
}

TEST(DiscreteTrajectory, ZeroOrderHoldKeepsTheLeftSample) {
    auto traj = makeRamp(ZOH);
    EXPECT_DOUBLE_EQ(traj.eval(0.49)(0), 0.0);
    EXPECT_DOUBLE_EQ(traj.eval(0.5)(0), 0.5);
    EXPECT_DOUBLE_EQ(traj.eval(0.99)(1), 1.0);
    EXPECT_DOUBLE_EQ(traj.eval(1.0)(1), 2.0);
}

TEST(DiscreteTrajectory, EvalIntoPreallocatedDynamicVector) {
    DiscreteArray<Eigen::VectorXd> data{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3)};
    DiscreteTrajectoryBase<Eigen::VectorXd> traj(data, 1.0, 0.0, LIN);
    Eigen::VectorXd out(3);
    traj.eval(0.25, out);
    EXPECT_NEAR(out(2), 0.25, 1e-15);
}

TEST(DiscreteTrajectory, EmptyTrajectoryThrows) {
    StateTrajectory<2> empty;
    EXPECT_THROW(empty.eval(0.0), ct::Error);
}

TEST(DiscreteTrajectory, OutsideRangeThrowsUnlessExtrapolating) {
    auto traj = makeRamp(LIN);
    EXPECT_THROW(traj.eval(-0.1), ct::Error);
    EXPECT_THROW(traj.eval(1.1), ct::Error);
    try {
        traj.eval(1.5);
        FAIL() << "expected ct::Error";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("outside the trajectory's range"), std::string::npos);
    }
    traj.setExtrapolation(true);
    EXPECT_DOUBLE_EQ(traj.eval(1.5)(1), 2.0);
    EXPECT_DOUBLE_EQ(traj.eval(-3.0)(0), 0.0);
}

TEST(DiscreteTrajectory, PushBackAndShift) {
    ControlTrajectory<1> us;
    us.push_back(ControlVector<1>::Constant(1.0), 0.0);
    us.push_back(ControlVector<1>::Constant(3.0), 0.5, false);
    EXPECT_DOUBLE_EQ(us.finalTime(), 0.5);
    EXPECT_THROW(us.push_back(ControlVector<1>::Constant(3.0), 0.2), ct::Error);
    us.setInterpolationType(LIN);
    EXPECT_DOUBLE_EQ(us.eval(0.25)(0), 2.0);
    us.shiftTime(1.0);
    EXPECT_DOUBLE_EQ(us.startTime(), 1.0);
    EXPECT_DOUBLE_EQ(us.eval(1.25)(0), 2.0);
}

TEST(DiscreteTrajectory, MismatchedArraysThrow) {
    tpl::TimeArray<double> ts{0.0, 1.0};
    StateVectorArray<2> xs(3, StateVector<2>::Zero());
    EXPECT_THROW((StateTrajectory<2>(ts, xs)), ct::Error);
}
