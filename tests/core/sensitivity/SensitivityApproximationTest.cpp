// SensitivityApproximation: each rule's formula, and the matrix exponential against integration.
#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;
using Approx = SensitivityApproximationSettings::APPROXIMATION;

namespace {
StateMatrix<2> testA() {
    StateMatrix<2> A;
    A << 0, 1, -4, -0.4;
    return A;
}
const StateControlMatrix<2, 1> kB(0, 1);
const double kDt = 0.05;

void discretize(Approx method, StateMatrix<2>& Ad, StateControlMatrix<2, 1>& Bd) {
    auto lti = std::make_shared<LTISystem<2, 1>>(testA(), kB);
    SensitivityApproximation<2, 1> s(kDt, lti, method, method == Approx::SYMPLECTIC_EULER ? 1 : -1);
    s.getAandB(StateVector<2>::Zero(), ControlVector<1>::Zero(), 0, Ad, Bd);
}
}  // namespace

TEST(SensitivityApproximation, LowOrderRules) {
    const StateMatrix<2> A = testA(), I = StateMatrix<2>::Identity();
    StateMatrix<2> Ad;
    StateControlMatrix<2, 1> Bd;
    discretize(Approx::FORWARD_EULER, Ad, Bd);
    EXPECT_LT((Ad - (I + kDt * A)).norm(), 1e-15);
    EXPECT_LT((Bd - kDt * kB).norm(), 1e-15);

    discretize(Approx::BACKWARD_EULER, Ad, Bd);
    EXPECT_LT(((I - kDt * A) * Ad - I).norm(), 1e-14);
    EXPECT_LT(((I - kDt * A) * Bd - kDt * kB).norm(), 1e-14);

    discretize(Approx::TUSTIN, Ad, Bd);
    EXPECT_LT(((I - 0.5 * kDt * A) * Ad - (I + 0.5 * kDt * A)).norm(), 1e-14);

    // Symplectic Euler by hand: v+ = v + dt (-4 p - 0.4 v + u), p+ = p + dt v+.
    discretize(Approx::SYMPLECTIC_EULER, Ad, Bd);
    StateMatrix<2> expected;
    const double v_p = -4 * kDt, v_v = 1 - 0.4 * kDt;
    expected << 1 + kDt * v_p, kDt * v_v, v_p, v_v;
    EXPECT_LT((Ad - expected).norm(), 1e-15);
    EXPECT_LT((Bd - StateControlMatrix<2, 1>(kDt * kDt, kDt)).norm(), 1e-15);
}

TEST(SensitivityApproximation, MatrixExponentialMatchesFineIntegrationOfTheLTISystem) {
    StateMatrix<2> Ad;
    StateControlMatrix<2, 1> Bd;
    discretize(Approx::MATRIX_EXPONENTIAL, Ad, Bd);
    // The same step by RK4 with 200 substeps (error ~1e-14 here) through SystemDiscretizer.
    auto lti = std::make_shared<LTISystem<2, 1>>(testA(), kB);
    SystemDiscretizer<2, 1> discretizer(lti, kDt, RK4, 200);
    for (int column = 0; column < 3; ++column) {
        StateVector<2> x = StateVector<2>::Zero(), xNext;
        ControlVector<1> u = ControlVector<1>::Zero();
        if (column < 2)
            x(column) = 1.0;
        else
            u(0) = 1.0;
        discretizer.propagateControlledDynamics(x, 0, u, xNext);
        const StateVector<2> expected =
            column < 2 ? StateVector<2>(Ad.col(column)) : StateVector<2>(Bd);
        EXPECT_LT((xNext - expected).norm(), 1e-12) << "column " << column;
    }
}

TEST(SensitivityApproximation, RejectsBadSettings) {
    auto lti = std::make_shared<LTISystem<2, 1>>(testA(), kB);
    EXPECT_THROW((SensitivityApproximation<2, 1>(0.0, lti)), ct::Error);
    EXPECT_THROW((SensitivityApproximation<2, 1>(0.1, nullptr)), ct::Error);
    EXPECT_THROW((SensitivityApproximation<2, 1>(0.1, lti, Approx::SYMPLECTIC_EULER)), ct::Error);
}
