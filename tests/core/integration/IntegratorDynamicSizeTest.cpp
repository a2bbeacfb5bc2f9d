// The fixed-size and the Eigen::Dynamic instantiation of the same system give identical results.
#include <gtest/gtest.h>

#include "../TestSystems.h"

using namespace ct::core;

class DynamicSize : public ::testing::TestWithParam<IntegrationType> {};

TEST_P(DynamicSize, FixedAndDynamicInstantiationsAgree) {
    const IntegrationType type = GetParam();
    auto fixedSys = std::make_shared<test::NonlinearTestSystem<3>>();
    auto dynSys = std::make_shared<test::NonlinearTestSystem<Eigen::Dynamic>>();
    Integrator<3> fixed(fixedSys, type);
    Integrator<Eigen::Dynamic> dynamic(dynSys, type);
    StateVector<3> xf(0.5, -0.2, 1.0);
    Eigen::VectorXd xd = xf;
    StateVectorArray<3> xsf;
    StateVectorArray<Eigen::Dynamic> xsd;
    TimeArray tsf, tsd;
    fixed.integrate_adaptive(xf, 0.0, 2.0, xsf, tsf, 0.01);
    dynamic.integrate_adaptive(xd, 0.0, 2.0, xsd, tsd, 0.01);
    ASSERT_EQ(tsf.size(), tsd.size()) << toString(type);
    for (std::size_t k = 0; k < tsf.size(); ++k) {
        EXPECT_DOUBLE_EQ(tsf[k], tsd[k]);
        EXPECT_TRUE(xsf[k] == xsd[k]) << toString(type) << " k = " << k;
    }
    EXPECT_TRUE(xf == xd);
}

INSTANTIATE_TEST_SUITE_P(Core, DynamicSize,
                         ::testing::Values(EULER, RK4, MODIFIED_MIDPOINT, ODE45, RK5VARIABLE, RK78,
                                           BULIRSCHSTOER, EULERCT, RK4CT),
                         [](const auto& p) { return toString(p.param); });
