#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

TEST(ConstantController, ReturnsItsInputInContinuousAndDiscreteTime) {
    ControlVector<2> u0(1.5, -2.0);
    ConstantController<3, 2> c(u0);
    StateVector<3> x = StateVector<3>::Random();
    ControlVector<2> u;
    c.computeControl(x, 0.7, u);
    EXPECT_EQ(u, u0);
    c.computeControl(x, 4, u);
    EXPECT_EQ(u, u0);
    std::unique_ptr<ConstantController<3, 2>> copy(c.clone());
    c.setControl(ControlVector<2>::Zero());
    copy->computeControl(x, 0.0, u);
    EXPECT_EQ(u, u0);
    EXPECT_THROW(c.setControl(ControlVector<2>(std::nan(""), 0.0)), ct::Error);
}
