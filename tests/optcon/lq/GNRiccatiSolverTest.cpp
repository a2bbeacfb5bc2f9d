// GNRiccatiSolver equals a dense KKT solve of the same LQ problem (DenseKKT.h) to 1e-9.
#include <gtest/gtest.h>

#include <ct/optcon/lq/GNRiccatiSolver.h>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "DenseKKT.h"
#include "RandomLQ.h"

using namespace ct::optcon;

namespace {
using ct_test::randomProblem;

template <int N, int M>
double maxDifferenceToKKT(GNRiccatiSolver<N, M>& solver, const LQOCProblem<N, M>& p) {
    const Eigen::VectorXd z = ct_test::denseKKT(p);
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    double diff = 0.0;
    for (int k = 0; k <= K; ++k)
        diff = std::max(diff,
                        (solver.getSolutionState()[k] - z.segment(k * n, n)).cwiseAbs().maxCoeff());
    for (int k = 0; k < K; ++k)
        diff = std::max(diff, (solver.getSolutionControl()[k] - z.segment((K + 1) * n + k * m, m))
                                  .cwiseAbs()
                                  .maxCoeff());
    return diff;
}
}  // namespace

TEST(GNRiccatiSolver, EqualsDenseKKTSolve) {
    auto p = randomProblem<4, 2>(8, 4, 2, 1u);
    GNRiccatiSolver<4, 2> solver;
    solver.setProblem(p);
    solver.solve();
    solver.computeStatesAndControls();
    EXPECT_LT(maxDifferenceToKKT(solver, *p), 1e-9);
    // The policy reproduces the controls: du_k = lv_k + L_k dx_k.
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector2d du =
            solver.get_lv()[k] + solver.getFeedback()[k] * solver.getSolutionState()[k];
        EXPECT_LT((du - solver.getSolutionControl()[k]).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(GNRiccatiSolver, DynamicSizeAndResolveAfterDataChange) {
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(12, 5, 3, 7u);
    GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> solver;
    solver.setProblem(p);
    solver.solve();
    solver.computeStatesAndControls();
    EXPECT_LT(maxDifferenceToKKT(solver, *p), 1e-9);
    p->qv_[3] *= -2.0;  // same sizes, new data: no new setProblem needed
    solver.solve();
    solver.computeStatesAndControls();
    EXPECT_LT(maxDifferenceToKKT(solver, *p), 1e-9);
}

TEST(GNRiccatiSolver, RegularisesIndefiniteHessiansOrReportsThem) {
    auto p = randomProblem<2, 1>(5, 2, 1, 3u);
    for (auto& R : p->R_)
        R(0, 0) = -5.0;  // indefinite control weight
    GNRiccatiSolver<2, 1> plain;
    plain.setProblem(p);
    try {
        plain.solve();
        FAIL() << "expected a ct::Error";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos);
    }
    RiccatiRegularization reg;
    reg.fixedHessianCorrection = false;
    reg.epsilon = 1e-3;
    GNRiccatiSolver<2, 1> floored(reg);
    floored.setProblem(p);
    floored.solve();
    floored.computeStatesAndControls();
    for (const auto& du : floored.getSolutionControl())
        EXPECT_TRUE(du.allFinite());
    EXPECT_LT(floored.getSmallestEigenvalue(), 0.0);  // it saw the indefinite Hessian
    RiccatiRegularization bad;
    bad.epsilon = -1.0;
    EXPECT_THROW((GNRiccatiSolver<2, 1>{bad}), ct::Error);
}

namespace {
// The textbook recursion with every term written out: H = R + B'SB, G = P + B'SA, L = -Hr^-1 G,
// S = Q + A'SA + L'HL + L'G + G'L, with Hr the regularised H (shift or eigenvalue floor).
template <int N, int M>
void expectTextbookRecursion(const LQOCProblem<N, M>& p, const RiccatiRegularization& reg,
                             const GNRiccatiSolver<N, M>& solver) {
    using Mat = Eigen::MatrixXd;
    using Vec = Eigen::VectorXd;
    const int K = p.getNumberOfStages(), m = p.controlDim();
    Mat S = p.Q_[K];
    Vec sv = p.qv_[K];
    for (int k = K - 1; k >= 0; --k) {
        const Mat A = p.A_[k], B = p.B_[k];
        const Vec Sb = sv + S * p.b_[k];
        const Mat H = p.R_[k] + B.transpose() * S * B;
        const Mat G = p.P_[k] + B.transpose() * S * A;
        const Vec g = p.rv_[k] + B.transpose() * Sb;
        Mat Hr = H + reg.epsilon * Mat::Identity(m, m);
        if (!reg.fixedHessianCorrection) {
            Eigen::SelfAdjointEigenSolver<Mat> eig(H);
            Hr = eig.eigenvectors() * eig.eigenvalues().cwiseMax(reg.epsilon).asDiagonal() *
                 eig.eigenvectors().transpose();
        }
        const Mat L = -Hr.inverse() * G;
        const Vec lv = -Hr.inverse() * g;
        S = p.Q_[k] + A.transpose() * S * A + L.transpose() * H * L + L.transpose() * G +
            G.transpose() * L;
        sv = p.qv_[k] + A.transpose() * Sb + G.transpose() * lv + L.transpose() * (g + H * lv);
        const Mat Sk = solver.getCostToGoHessians()[k];
        EXPECT_LT((Sk - S).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + S.cwiseAbs().maxCoeff())) << k;
        EXPECT_EQ((Sk - Sk.transpose()).cwiseAbs().maxCoeff(), 0.0) << k;  // exactly symmetric
        EXPECT_LT((Mat(solver.getFeedback()[k]) - L).cwiseAbs().maxCoeff(),
                  1e-9 * (1.0 + L.cwiseAbs().maxCoeff()))
            << k;
        EXPECT_LT((Vec(solver.get_lv()[k]) - lv).cwiseAbs().maxCoeff(),
                  1e-9 * (1.0 + lv.cwiseAbs().maxCoeff()))
            << k;
        EXPECT_LT((Vec(solver.getCostToGoGradients()[k]) - sv).cwiseAbs().maxCoeff(),
                  1e-9 * (1.0 + sv.cwiseAbs().maxCoeff()))
            << k;
    }
}

// The stage products this CPU runs: Eigen's, and the kernels of every instruction set it has
// (forced one by one, whatever Auto or CT_SMALL_KERNELS would pick).
std::vector<RiccatiProducts> everyProductPath() {
    std::vector<RiccatiProducts> paths{RiccatiProducts::Eigen};
    if (smallkernels::supported(smallkernels::KernelIsa::Avx2))
        paths.push_back(RiccatiProducts::Avx2Kernels);
    if (smallkernels::supported(smallkernels::KernelIsa::Avx512))
        paths.push_back(RiccatiProducts::Avx512Kernels);
    return paths;
}

const char* pathName(RiccatiProducts products) {
    return products == RiccatiProducts::Eigen         ? "eigen"
           : products == RiccatiProducts::Avx2Kernels ? "avx2"
                                                      : "avx512";
}

// The four regularisation cases: none, a fixed shift (L'HL no longer cancels against L'G), an
// eigenvalue floor below every eigenvalue (the Cholesky test passes, H is kept), and a floor on a
// problem with a direction of negative curvature for it to lift.
template <int N, int M>
void expectRegularisedBranchesFollowTheRecursion(int n, int m, RiccatiProducts products) {
    RiccatiRegularization none, shift, floor, lowFloor;
    shift.epsilon = 0.7;
    floor.fixedHessianCorrection = false;
    floor.epsilon = 0.5;
    lowFloor.fixedHessianCorrection = false;
    lowFloor.epsilon = 1e-8;
    auto definite = randomProblem<N, M>(10, n, m, 11u);
    auto indefinite = randomProblem<N, M>(3, n, m, 11u);
    {
        // H = R + B'Q_K B at the last stage gets the diagonal entry -1: indefinite there.
        auto& R = indefinite->R_[2];
        const auto& B = indefinite->B_[2];
        R(1, 1) -= (R + B.transpose() * indefinite->Q_[3] * B)(1, 1) + 1.0;
    }
    const std::pair<std::shared_ptr<LQOCProblem<N, M>>, RiccatiRegularization> cases[] = {
        {definite, none}, {definite, shift}, {definite, lowFloor}, {indefinite, floor}};
    for (const auto& [problem, reg] : cases) {
        SCOPED_TRACE(std::string(pathName(products)) + " at n = " + std::to_string(n) +
                     ", epsilon = " + std::to_string(reg.epsilon));
        GNRiccatiSolver<N, M> solver(reg);
        solver.setMatrixProducts(products);
        solver.setProblem(problem);
        EXPECT_EQ(solver.usesSmallMatrixKernels(), products != RiccatiProducts::Eigen);
        if (products == RiccatiProducts::Avx2Kernels) {
            EXPECT_EQ(solver.smallMatrixKernels().isa(), smallkernels::KernelIsa::Avx2);
        } else if (products == RiccatiProducts::Avx512Kernels) {
            EXPECT_EQ(solver.smallMatrixKernels().isa(), smallkernels::KernelIsa::Avx512);
        }
        solver.solve();
        expectTextbookRecursion(*problem, reg, solver);
        if (!reg.fixedHessianCorrection && problem == indefinite) {
            EXPECT_LT(solver.getSmallestEigenvalue(), 0.0);  // the floor had work to do
        } else if (!reg.fixedHessianCorrection) {
            // Every H passed the Cholesky test: none was decomposed.
            EXPECT_EQ(solver.getSmallestEigenvalue(), std::numeric_limits<double>::infinity());
        }
    }
}
}  // namespace

TEST(GNRiccatiSolver, RegularisedBranchesFollowTheTextbookRecursion) {
    expectRegularisedBranchesFollowTheRecursion<5, 2>(5, 2, RiccatiProducts::Eigen);
    expectRegularisedBranchesFollowTheRecursion<Eigen::Dynamic, Eigen::Dynamic>(
        13, 5, RiccatiProducts::Eigen);
}

// The small-matrix kernels of every instruction set this CPU runs (AVX2 and AVX-512 on an AVX-512
// machine): the same recursion at the quadruped's sizes (n = 36, m = 12: full panels plus a tail
// for both vector widths), at sizes that are not multiples of 4 or 8, and above 40 rows (more
// than one row panel for both).
TEST(GNRiccatiSolver, SmallMatrixKernelsFollowTheTextbookRecursion) {
    const auto paths = everyProductPath();
    if (paths.size() == 1)
        GTEST_SKIP() << "neither AVX2 nor AVX-512 on this CPU";
    for (RiccatiProducts products : paths) {
        if (products == RiccatiProducts::Eigen)
            continue;
        expectRegularisedBranchesFollowTheRecursion<5, 2>(5, 2, products);
        for (const auto& [n, m] : {std::pair<int, int>{13, 5}, {36, 12}, {45, 9}})
            expectRegularisedBranchesFollowTheRecursion<Eigen::Dynamic, Eigen::Dynamic>(n, m,
                                                                                        products);
    }
}

TEST(GNRiccatiSolver, RecordingTheSmallestEigenvalueMakesItExact) {
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(6, 7, 3, 21u);
    RiccatiRegularization reg;
    reg.fixedHessianCorrection = false;
    reg.epsilon = 1e-8;
    reg.recordSmallestEigenvalue = true;
    GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> solver(reg);
    solver.setProblem(p);
    solver.solve();
    // The smallest eigenvalue of every stage's H = R + B'S_{k+1}B, from the solver's own S.
    double smallest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 6; ++k) {
        const Eigen::MatrixXd H =
            p->R_[k] + p->B_[k].transpose() * solver.getCostToGoHessians()[k + 1] * p->B_[k];
        smallest = std::min(
            smallest, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff());
    }
    EXPECT_GT(smallest, 1e-8);
    EXPECT_NEAR(solver.getSmallestEigenvalue(), smallest, 1e-12 * (1.0 + smallest));
}

TEST(GNRiccatiSolver, SmallMatrixKernelsEqualEigenAndDenseKKT) {
    if (!smallkernels::available())
        GTEST_SKIP() << "neither AVX2 nor AVX-512 on this CPU (or CT_SMALL_KERNELS=off)";
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(6, 14, 3, 5u);
    GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> kernels, eigen;
    kernels.setProblem(p);  // Auto: kernels from n = 12 on
    eigen.setMatrixProducts(RiccatiProducts::Eigen);
    eigen.setProblem(p);
    EXPECT_TRUE(kernels.usesSmallMatrixKernels());
    EXPECT_FALSE(eigen.usesSmallMatrixKernels());
    // Auto at n = 14: AVX2 where the CPU has it (also next to AVX-512, faster below n = 24).
    EXPECT_EQ(kernels.smallMatrixKernels().isa(),
              smallkernels::supported(smallkernels::KernelIsa::Avx2) ? smallkernels::KernelIsa::Avx2
                                                                     : smallkernels::defaultIsa());
    for (auto* solver : {&kernels, &eigen}) {
        solver->solve();
        solver->computeStatesAndControls();
        EXPECT_LT(maxDifferenceToKKT(*solver, *p), 1e-9);
    }
    for (int k = 0; k <= 6; ++k) {
        const auto& Sk = kernels.getCostToGoHessians()[k];
        EXPECT_LT((Sk - eigen.getCostToGoHessians()[k]).cwiseAbs().maxCoeff(),
                  1e-12 * (1.0 + Sk.cwiseAbs().maxCoeff()))
            << k;
    }
    EXPECT_NEAR(kernels.getPredictedCostChange(), eigen.getPredictedCostChange(),
                1e-10 * std::abs(eigen.getPredictedCostChange()));
    // Switching after setProblem takes effect at once.
    kernels.setMatrixProducts(RiccatiProducts::Eigen);
    EXPECT_FALSE(kernels.usesSmallMatrixKernels());
}

TEST(GNRiccatiSolver, EveryPathReportsIndefiniteHessians) {
    auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(4, 12, 4, 9u);
    p->R_[2](3, 3) = -1e3;  // indefinite at stage 2 only
    for (RiccatiProducts products : everyProductPath()) {
        GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> solver;
        solver.setMatrixProducts(products);
        solver.setProblem(p);
        try {
            solver.solve();
            ADD_FAILURE() << pathName(products) << ": expected a ct::Error";
        } catch (const ct::Error& e) {
            EXPECT_NE(std::string(e.what()).find("at stage 2 is not positive definite"),
                      std::string::npos)
                << pathName(products) << ": " << e.what();
        }
    }
}

TEST(GNRiccatiSolver, KernelsTheCpuLacksAreRefusedByName) {
    GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> solver;
    const std::pair<RiccatiProducts, smallkernels::KernelIsa> forced[] = {
        {RiccatiProducts::Avx2Kernels, smallkernels::KernelIsa::Avx2},
        {RiccatiProducts::Avx512Kernels, smallkernels::KernelIsa::Avx512}};
    for (const auto& [products, isa] : forced) {
        if (smallkernels::supported(isa)) {
            EXPECT_NO_THROW(solver.setMatrixProducts(products));
            continue;
        }
        try {
            solver.setMatrixProducts(products);
            ADD_FAILURE() << pathName(products) << " was accepted on a CPU without it";
        } catch (const ct::Error& e) {
            EXPECT_NE(std::string(e.what()).find(
                          pathName(products) == std::string("avx2") ? "AVX2" : "AVX-512"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(GNRiccatiSolver, RejectsConstrainedAndResizedProblems) {
    auto p = randomProblem<2, 1>(5, 2, 1, 4u);
    GNRiccatiSolver<2, 1> solver;
    solver.setProblem(p);
    p->setBoxConstraints(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1),
                         Eigen::Matrix<double, 1, 1>::Constant(-1),
                         Eigen::Matrix<double, 1, 1>::Constant(1));
    EXPECT_THROW(solver.solve(), ct::Error);
    p->clearConstraints();
    p->changeNumStages(7);
    EXPECT_THROW(solver.solve(), ct::Error);
    EXPECT_THROW(p->setBoxConstraints(Eigen::Vector2d(1, -1), Eigen::Vector2d(0, 1),
                                      Eigen::Matrix<double, 1, 1>::Constant(-1),
                                      Eigen::Matrix<double, 1, 1>::Constant(1)),
                 ct::Error);  // lower bound above upper bound
}

// The vector half of the backward pass with the last factorisation equals a full solve with the
// new vectors, on both product paths and with a shifted Hessian.
template <int N, int M>
void expectVectorPassEqualsSolve(int n, int m, RiccatiProducts products, double epsilon,
                                 bool stabilized = false) {
    auto p = randomProblem<N, M>(9, n, m, 41u);
    RiccatiRegularization reg;
    reg.epsilon = epsilon;
    GNRiccatiSolver<N, M> partial(reg), full(reg);
    partial.setMatrixProducts(products);
    full.setMatrixProducts(products);
    partial.setStabilizedRecursion(stabilized);
    full.setStabilizedRecursion(stabilized);
    partial.setProblem(p);
    partial.solve();
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    for (int k = 0; k <= 9; ++k) {
        p->qv_[k] = p->qv_[k].NullaryExpr(n, [&] { return d(gen); });
        if (k < 9) {
            p->rv_[k] = p->rv_[k].NullaryExpr(m, [&] { return d(gen); });
            p->b_[k] = p->b_[k].NullaryExpr(n, [&] { return d(gen); });
        }
    }
    partial.backwardVectorPass();
    partial.computeStatesAndControls();
    full.setProblem(p);
    full.solve();
    full.computeStatesAndControls();
    for (int k = 0; k < 9; ++k) {
        EXPECT_LT((partial.get_lv()[k] - full.get_lv()[k]).cwiseAbs().maxCoeff(), 1e-11) << k;
        EXPECT_LT(
            (partial.getSolutionControl()[k] - full.getSolutionControl()[k]).cwiseAbs().maxCoeff(),
            1e-10);
    }
    EXPECT_NEAR(partial.getPredictedCostChange(), full.getPredictedCostChange(),
                1e-10 * std::max(1.0, std::abs(full.getPredictedCostChange())));
}

TEST(GNRiccatiSolver, VectorPassEqualsFullSolve) {
    expectVectorPassEqualsSolve<4, 2>(4, 2, RiccatiProducts::Eigen, 0.0);
    expectVectorPassEqualsSolve<4, 2>(4, 2, RiccatiProducts::Eigen, 0.3);
    expectVectorPassEqualsSolve<Eigen::Dynamic, Eigen::Dynamic>(13, 4, RiccatiProducts::Eigen, 0.2);
    expectVectorPassEqualsSolve<4, 2>(4, 2, RiccatiProducts::Eigen, 0.0, true);
    expectVectorPassEqualsSolve<Eigen::Dynamic, Eigen::Dynamic>(13, 4, RiccatiProducts::Eigen, 0.2,
                                                                true);
    for (RiccatiProducts products : everyProductPath()) {
        if (products == RiccatiProducts::Eigen)
            continue;
        SCOPED_TRACE(pathName(products));
        for (bool stabilized : {false, true})
            for (double epsilon : {0.0, 0.2})
                expectVectorPassEqualsSolve<Eigen::Dynamic, Eigen::Dynamic>(13, 4, products,
                                                                            epsilon, stabilized);
    }
}

// The stabilised (Joseph-form) recursion gives the standard recursion's solution, also with a
// shifted Hessian, and keeps S positive semidefinite where the standard form's cancellation does
// not: a state weight of 1e10 on the controllable direction of a two-state chain.
TEST(GNRiccatiSolver, StabilizedRecursionEqualsStandard) {
    for (RiccatiProducts product : everyProductPath()) {
        for (double epsilon : {0.0, 0.4}) {
            auto p = randomProblem<Eigen::Dynamic, Eigen::Dynamic>(10, 14, 5, 77u);
            RiccatiRegularization reg;
            reg.epsilon = epsilon;
            GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> standard(reg), stabilized(reg);
            stabilized.setMatrixProducts(product);
            stabilized.setStabilizedRecursion(true);
            for (auto* s : {&standard, &stabilized}) {
                s->setProblem(p);
                s->solve();
                s->computeStatesAndControls();
            }
            for (int k = 0; k <= 10; ++k) {
                EXPECT_LT((standard.getCostToGoHessians()[k] - stabilized.getCostToGoHessians()[k])
                              .cwiseAbs()
                              .maxCoeff(),
                          1e-9);
                EXPECT_LT(
                    (standard.getCostToGoGradients()[k] - stabilized.getCostToGoGradients()[k])
                        .cwiseAbs()
                        .maxCoeff(),
                    1e-9);
            }
            for (int k = 0; k < 10; ++k)
                EXPECT_LT((standard.getSolutionControl()[k] - stabilized.getSolutionControl()[k])
                              .cwiseAbs()
                              .maxCoeff(),
                          1e-10);
            EXPECT_NEAR(standard.getPredictedCostChange(), stabilized.getPredictedCostChange(),
                        1e-9);
            if (epsilon == 0.0) {
                EXPECT_LT(maxDifferenceToKKT(stabilized, *p), 1e-9);
            }
        }
    }
}

TEST(GNRiccatiSolver, StabilizedRecursionKeepsSPositive) {
    // x1' = x1 + u, x2' = x2 + 0.5 x1: the huge weight on x1 is cancelled by u in one step.
    auto p = std::make_shared<LQOCProblem<2, 1>>(6);
    Eigen::Matrix2d A;
    A << 1, 0, 0.5, 1;
    const Eigen::Vector2d B(1, 0);
    p->setFromTimeInvariantLinearQuadraticProblem(
        A, B, Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), Eigen::RowVector2d::Zero(),
        Eigen::Matrix<double, 1, 1>::Identity(), Eigen::Vector2d::Zero(),
        Eigen::Matrix<double, 1, 1>::Zero(), Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero());
    for (int k = 1; k <= 6; ++k)
        p->Q_[k](0, 0) = 1e10;
    GNRiccatiSolver<2, 1> stabilized;
    stabilized.setStabilizedRecursion(true);
    stabilized.setProblem(p);
    stabilized.solve();
    for (const auto& S : stabilized.getCostToGoHessians()) {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
        EXPECT_GE(es.eigenvalues().minCoeff(), 0.0);
    }
}
