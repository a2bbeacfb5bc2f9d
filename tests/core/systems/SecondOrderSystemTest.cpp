#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

TEST(SecondOrderSystem, DynamicsMatchTheOriginalEquation) {
    // x'' = g_dc u - 2 zeta w_n x' - w_n^2 x with w_n = 2, zeta = 0.25, g_dc = 3.
    SecondOrderSystem osc(2.0, 0.25, 3.0);
    StateVector<2> x(0.5, -1.0), dx;
    ControlVector<1> u;
    u << 0.4;
    osc.computeControlledDynamics(x, 0.0, u, dx);
    EXPECT_DOUBLE_EQ(dx(0), -1.0);
    EXPECT_DOUBLE_EQ(dx(1), 3.0 * 0.4 - 2.0 * 0.25 * 2.0 * (-1.0) - 4.0 * 0.5);
    EXPECT_EQ(osc.getType(), SECOND_ORDER);
}

TEST(SecondOrderSystem, ComputeDynamicsAsksTheController) {
    auto controller = std::make_shared<ConstantController<2, 1>>(ControlVector<1>::Constant(2.0));
    SecondOrderSystem osc(1.0, 0.0, 1.0, controller);
    StateVector<2> x = StateVector<2>::Zero(), dx;
    osc.computeDynamics(x, 0.0, dx);
    EXPECT_DOUBLE_EQ(dx(1), 2.0);
    EXPECT_DOUBLE_EQ(osc.getLastControlAction()(0), 2.0);

    // Without a controller the input is zero.
    SecondOrderSystem free(1.0);
    x << 1.0, 0.0;
    free.computeDynamics(x, 0.0, dx);
    EXPECT_DOUBLE_EQ(dx(1), -1.0);
    EXPECT_DOUBLE_EQ(free.getLastControlAction()(0), 0.0);
}

TEST(SecondOrderSystem, CloneIsDeep) {
    auto controller = std::make_shared<ConstantController<2, 1>>(ControlVector<1>::Constant(2.0));
    SecondOrderSystem osc(1.0, 0.1, 1.0, controller);
    std::unique_ptr<SecondOrderSystem> copy(osc.clone());
    ASSERT_TRUE(copy->getController());
    EXPECT_NE(copy->getController().get(), controller.get());
    controller->setControl(ControlVector<1>::Constant(-5.0));
    StateVector<2> x = StateVector<2>::Zero(), dx;
    copy->computeDynamics(x, 0.0, dx);
    EXPECT_DOUBLE_EQ(dx(1), 2.0);
}

TEST(SecondOrderSystem, RejectsUnphysicalParameters) {
    EXPECT_THROW(SecondOrderSystem(0.0), ct::Error);
    EXPECT_THROW(SecondOrderSystem(-1.0), ct::Error);
    EXPECT_THROW(SecondOrderSystem(1.0, -0.1), ct::Error);
    EXPECT_THROW(SecondOrderSystem(std::nan(""), 0.1), ct::Error);
    EXPECT_THROW(SecondOrderSystem(1.0, 0.1, INFINITY), ct::Error);
}
