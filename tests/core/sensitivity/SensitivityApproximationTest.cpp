// SensitivityApproximation: each rule's formula, the matrix exponential against integration, and
// no heap allocation per call at dynamic sizes.

// Eigen's run-time malloc check, reported to a counter rather than aborting, so that the tests
// can count the allocations inside a call. Set before Eigen is included; it also turns Eigen's
// other assertions on in this file, which still abort.
#include "../../common/EigenMallocCounter.h"  // first: before Eigen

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
    // Closed form for A = [0 1; -4 -0.4], B = [0; 1]: I - dt/2 A = [1, -dt/2; 2 dt, 1 + 0.2 dt]
    // has determinant d = 1 + 0.2 dt + dt^2, so B_d = (I - dt/2 A)^-1 dt B = dt / d [dt/2; 1],
    // and A_d = (I - dt/2 A)^-1 (I + dt/2 A) = [1 + 0.2 dt - dt^2, dt; -4 dt, 1 - 0.2 dt - dt^2] /
    // d.
    const double d = 1 + 0.2 * kDt + kDt * kDt;
    EXPECT_LT((Bd - StateControlMatrix<2, 1>(kDt * kDt / (2 * d), kDt / d)).norm(), 1e-15);
    StateMatrix<2> tustinA;
    tustinA << 1 + 0.2 * kDt - kDt * kDt, kDt, -4 * kDt, 1 - 0.2 * kDt - kDt * kDt;
    EXPECT_LT((Ad - tustinA / d).norm(), 1e-15);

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

namespace {
// A 4-state system (x = [p; v], two of each) with two inputs, at fixed and at dynamic size.
Eigen::Matrix4d fourStateA() {
    Eigen::Matrix4d A;
    A << 0.1, 0, 1, 0.2,   //
        0, -0.3, 0.1, 1,   //
        -4, 0.5, -0.4, 0,  //
        0.3, -2, 0.1, -0.2;
    return A;
}
Eigen::Matrix<double, 4, 2> fourStateB() {
    Eigen::Matrix<double, 4, 2> B;
    B << 0, 0.1, 0.2, 0, 1, -0.5, 0.3, 1;
    return B;
}
constexpr Approx kAllMethods[] = {Approx::FORWARD_EULER, Approx::BACKWARD_EULER,
                                  Approx::SYMPLECTIC_EULER, Approx::TUSTIN,
                                  Approx::MATRIX_EXPONENTIAL};

// Eigen heap allocations while f runs.
template <typename F>
int eigenAllocationsDuring(F f) {
    ct_test::g_eigenAllocations = 0;
    Eigen::internal::set_is_malloc_allowed(false);
    f();
    Eigen::internal::set_is_malloc_allowed(true);
    return ct_test::g_eigenAllocations.load();
}
}  // namespace

TEST(SensitivityApproximation, DynamicSizesGiveTheFixedSizeNumbers) {
    using DynamicLTI = LTISystem<Eigen::Dynamic, Eigen::Dynamic>;
    auto fixedSystem = std::make_shared<LTISystem<4, 2>>(fourStateA(), fourStateB());
    auto dynamicSystem =
        std::make_shared<DynamicLTI>(Eigen::MatrixXd(fourStateA()), Eigen::MatrixXd(fourStateB()));
    for (Approx method : kAllMethods) {
        const int positions = method == Approx::SYMPLECTIC_EULER ? 2 : -1;
        SensitivityApproximation<4, 2> fixed(kDt, fixedSystem, method, positions);
        SensitivityApproximation<Eigen::Dynamic, Eigen::Dynamic> dynamic(kDt, dynamicSystem, method,
                                                                         positions);
        Eigen::Matrix4d Af;
        Eigen::Matrix<double, 4, 2> Bf;
        Eigen::MatrixXd Ad(4, 4), Bd(4, 2);
        fixed.getAandB(Eigen::Vector4d::Zero(), Eigen::Vector2d::Zero(), 0, Af, Bf);
        dynamic.getAandB(Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(2), 0, Ad, Bd);
        EXPECT_LT((Ad - Af).cwiseAbs().maxCoeff(), 1e-14) << int(method);
        EXPECT_LT((Bd - Bf).cwiseAbs().maxCoeff(), 1e-14) << int(method);
        // Not just zero or the identity: each rule moves A_d away from I by about dt |A|.
        EXPECT_GT((Af - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 0.1) << int(method);
        EXPECT_GT(Bf.cwiseAbs().maxCoeff(), 0.04) << int(method);
    }
}

TEST(SensitivityApproximation, NoHeapAllocationPerCall) {
    // The counter does see Eigen's allocations in this file.
    EXPECT_EQ(eigenAllocationsDuring([] {
                  Eigen::VectorXd probe(7);
                  probe.setZero();
              }),
              1);
    auto dynamicSystem = std::make_shared<LTISystem<Eigen::Dynamic, Eigen::Dynamic>>(
        Eigen::MatrixXd(fourStateA()), Eigen::MatrixXd(fourStateB()));
    const Eigen::VectorXd x = Eigen::VectorXd::Zero(4), u = Eigen::VectorXd::Zero(2);
    for (Approx method : kAllMethods) {
        // Eigen's exp() allocates its own temporaries at dynamic size (see the class comment).
        if (method == Approx::MATRIX_EXPONENTIAL)
            continue;
        SensitivityApproximation<Eigen::Dynamic, Eigen::Dynamic> s(
            kDt, dynamicSystem, method, method == Approx::SYMPLECTIC_EULER ? 2 : -1);
        Eigen::MatrixXd Ad(4, 4), Bd(4, 2);
        EXPECT_EQ(eigenAllocationsDuring([&] {
                      for (int n = 0; n < 3; ++n)
                          s.getAandB(x, u, n, Ad, Bd);
                  }),
                  0)
            << "method " << int(method);
    }
    // At fixed sizes the exponential's block matrix is fixed-size too: nothing on the heap.
    auto fixedSystem = std::make_shared<LTISystem<4, 2>>(fourStateA(), fourStateB());
    SensitivityApproximation<4, 2> exponential(kDt, fixedSystem, Approx::MATRIX_EXPONENTIAL);
    Eigen::Matrix4d Af;
    Eigen::Matrix<double, 4, 2> Bf;
    EXPECT_EQ(eigenAllocationsDuring([&] {
                  exponential.getAandB(Eigen::Vector4d::Zero(), Eigen::Vector2d::Zero(), 0, Af, Bf);
              }),
              0);
}
