// CARE, DARE and LQR against independent references: the double integrator's closed-form CARE
// solution, and SciPy 1.10.1's scipy.linalg.solve_continuous_are / solve_discrete_are (Debian
// python3-scipy) for the other systems, plus Riccati residuals and closed-loop stability.
#include <gtest/gtest.h>

#include <ct/optcon/lqr/CARE.h>
#include <ct/optcon/lqr/DARE.h>
#include <ct/optcon/lqr/LQR.h>
#include <Eigen/Eigenvalues>

using namespace ct::optcon;

namespace {
struct ContinuousCase {
    Eigen::Matrix4d A, Q, P;
    Eigen::Matrix<double, 4, 2> B;
    Eigen::Matrix2d R;
    ContinuousCase() {
        A << 0.2, 1.0, 0, 0, 0, -0.1, 1, 0, 0, 0, 0.05, 1, -0.5, -1, -1.5, -2;
        B << 0, 0, 1, 0, 0, 0, 0, 1;
        Q = Eigen::Vector4d(1, 2, 3, 4).asDiagonal();
        R << 1.0, 0.1, 0.1, 2.0;
        // scipy.linalg.solve_continuous_are(A, B, Q, R), SciPy 1.10.1.
        P << 3.037611880889424, 1.4914492258176018, 0.3692040463103058, -0.02453401790597409,
            1.4914492258176018, 2.169362644802578, 0.7349260727210255, -0.1045170544202359,
            0.3692040463103058, 0.7349260727210255, 5.373947777280811, 1.2551536218360972,
            -0.02453401790597409, -0.1045170544202359, 1.2551536218360972, 1.3814537850746762;
    }
};
}  // namespace

TEST(CARE, DoubleIntegratorHasTheClosedFormSolution) {
    // x'' = u, Q = I, R = 1: P = [sqrt(3) 1; 1 sqrt(3)], K = [1 sqrt(3)].
    Eigen::Matrix2d A, Q = Eigen::Matrix2d::Identity(), P;
    A << 0, 1, 0, 0;
    Eigen::Vector2d B(0, 1);
    Eigen::Matrix<double, 1, 1> R;
    R << 1;
    Eigen::Matrix2d Pexact;
    Pexact << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
    CARE<2, 1> care;
    for (bool iterative : {false, true}) {
        P = care.computeSteadyStateRiccatiMatrix(Q, R, A, B, false, iterative);
        EXPECT_LT((P - Pexact).cwiseAbs().maxCoeff(), 1e-12) << "iterative " << iterative;
    }
    // Every path through LQR::compute: the diagonal-R shortcut and the iterative CARE too.
    LQR<2, 1> lqr;
    for (bool RisDiagonal : {false, true})
        for (bool iterative : {false, true}) {
            Eigen::Matrix<double, 1, 2> K;
            ASSERT_TRUE(lqr.compute(Q, R, A, B, K, RisDiagonal, iterative));
            EXPECT_NEAR(K(0), 1.0, 1e-12) << RisDiagonal << iterative;
            EXPECT_NEAR(K(1), std::sqrt(3.0), 1e-12) << RisDiagonal << iterative;
        }
}

TEST(CARE, MatchesScipyWithSmallResidualAndStableClosedLoop) {
    ContinuousCase c;
    CARE<4, 2> care;
    for (bool iterative : {false, true}) {
        const Eigen::Matrix4d P =
            care.computeSteadyStateRiccatiMatrix(c.Q, c.R, c.A, c.B, false, iterative);
        EXPECT_LT((P - c.P).cwiseAbs().maxCoeff(), 1e-10) << "iterative " << iterative;
        EXPECT_LT((CARE<4, 2>::residual(c.Q, c.R, c.A, c.B, P)), 1e-9);
    }
    LQR<4, 2> lqr;
    Eigen::Matrix<double, 2, 4> K;
    lqr.compute(c.Q, c.R, c.A, c.B, K);
    const Eigen::Matrix4d Acl = c.A - c.B * K;
    EXPECT_LT(Acl.eigenvalues().real().maxCoeff(), 0.0);
}

TEST(CARE, DynamicSizeEqualsFixedSize) {
    ContinuousCase c;
    CARE<Eigen::Dynamic, Eigen::Dynamic> care;
    const Eigen::MatrixXd P = care.computeSteadyStateRiccatiMatrix(c.Q, c.R, c.A, c.B);
    EXPECT_LT((P - c.P).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(CARE, RejectsBadInputAndUnstabilisableSystems) {
    ContinuousCase c;
    CARE<4, 2> care;
    Eigen::Matrix2d badR = c.R;
    badR(1, 1) = -1.0;
    EXPECT_THROW(care.computeSteadyStateRiccatiMatrix(c.Q, badR, c.A, c.B), ct::Error);
    Eigen::Matrix4d badQ = c.Q;
    badQ(0, 1) = 5.0;  // not symmetric
    EXPECT_THROW(care.computeSteadyStateRiccatiMatrix(badQ, c.R, c.A, c.B), ct::Error);
    Eigen::Matrix4d nanA = c.A;
    nanA(2, 2) = std::nan("");
    EXPECT_THROW(care.computeSteadyStateRiccatiMatrix(c.Q, c.R, nanA, c.B), ct::Error);
    // An unstable mode that no input reaches.
    Eigen::Matrix2d A = Eigen::Vector2d(1.0, -1.0).asDiagonal();
    Eigen::Vector2d B(0, 1);
    Eigen::Matrix<double, 1, 1> R;
    R << 1;
    CARE<2, 1> care2;
    try {
        care2.computeSteadyStateRiccatiMatrix(Eigen::Matrix2d::Identity(), R, A, B);
        FAIL() << "expected a ct::Error";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("stabilis"), std::string::npos) << e.what();
    }
}

TEST(DARE, IterativeAndDoublingMatchScipy) {
    Eigen::Matrix3d A, Q = Eigen::Matrix3d::Identity(), Pref;
    A << 1.0, 0.1, 0, 0, 1, 0.1, 0.05, 0, 1.02;
    Eigen::Vector3d B(0, 0, 0.1);
    Eigen::Matrix<double, 1, 1> R;
    R << 0.5;
    // scipy.linalg.solve_discrete_are(A, B, Q, R), SciPy 1.10.1.
    Pref << 26.050551346983656, 23.858860231843202, 11.248278562836312, 23.858860231843202,
        42.77132334496828, 19.132725912505727, 11.248278562836312, 19.132725912505727,
        18.028780278203325;
    DARE<3, 1> dare;
    Eigen::Matrix<double, 1, 3> K1, K2;
    const Eigen::Matrix3d P1 =
        dare.computeSteadyStateRiccatiMatrix(Q, R, A, B, K1, false, 1e-13, 100000);
    const Eigen::Matrix3d P2 = dare.solveDoubling(Q, R, A, B, K2);
    EXPECT_LT((P1 - Pref).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((P2 - Pref).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((DARE<3, 1>::residual(Q, R, A, B, P1)), 1e-9);
    EXPECT_LT((DARE<3, 1>::residual(Q, R, A, B, P2)), 1e-9);
    EXPECT_LT((K1 - K2).cwiseAbs().maxCoeff(), 1e-9);
    // u = K x stabilises: spectral radius below 1 (the open loop has one above 1).
    const Eigen::Matrix3d Acl = A + B * K2;
    EXPECT_LT(Acl.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
    EXPECT_GT(A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

TEST(DARE, ReportsNonConvergenceInsteadOfReturningGarbage) {
    Eigen::Matrix2d A = Eigen::Vector2d(1.5, 0.5).asDiagonal();
    Eigen::Vector2d B(0, 1);  // the unstable mode 1.5 is unreachable
    Eigen::Matrix<double, 1, 1> R;
    R << 1;
    DARE<2, 1> dare;
    Eigen::Matrix<double, 1, 2> K;
    EXPECT_THROW(dare.computeSteadyStateRiccatiMatrix(Eigen::Matrix2d::Identity(), R, A, B, K,
                                                      false, 1e-9, 200),
                 ct::Error);
    EXPECT_THROW(dare.solveDoubling(Eigen::Matrix2d::Identity(), R, A, B, K), ct::Error);
}
