// NLOptConSolver takes its LQ solver through the LQOCSolver interface: a solver written here,
// which factorises the whole LQ problem at once (a dense KKT solve, as a condensing or
// interior-point solver would) and has no stage-wise backward pass, slots in and gives GNMS the
// same iterates as the default Riccati solver, also with two threads (no pipelining then).
#include <gtest/gtest.h>

#include "../lq/DenseKKT.h"
#include "TestProblems.h"

using namespace ct::optcon;

namespace {

constexpr double kDt = 0.05;
constexpr int kK = 40;

// No feedback: L = 0 and lv = du. With one stage per shot GNMS moves every stage by
// alpha (lv + L dx) = alpha du, so its steps equal the Riccati solver's.
class DenseKKTSolver : public LQOCSolver<2, 1> {
public:
    int solves = 0, forwardPasses = 0;
    void solve() override { ++solves; }  // the KKT solve needs dx_0, so it runs in the forward pass
    void computeStatesAndControls() override {
        ++forwardPasses;
        const auto& p = *problem_;
        const int K = p.getNumberOfStages();
        const Eigen::VectorXd z = ct_test::denseKKT(p);
        for (int k = 0; k <= K; ++k)
            x_sol_[k] = z.segment<2>(2 * k);
        for (int k = 0; k < K; ++k) {
            u_sol_[k] = z.segment<1>(2 * (K + 1) + k);
            lv_[k] = u_sol_[k];
            L_[k].setZero();
        }
    }
    void computeFeedbackMatrices() override {}
    void compute_lv() override {}

protected:
    void allocateWorkspace() override {}
};

std::vector<double> iterationCosts(NLOptConSolver<2, 1>& solver) {
    solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
    std::vector<double> costs;
    for (const auto& r : solver.getIterationRecords())
        costs.push_back(r.cost);
    return costs;
}

}  // namespace

TEST(LQSolverInterface, ADenseKKTSolverGivesGNMSTheRiccatiIterates) {
    const auto settings = ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt);
    NLOptConSolver<2, 1> riccati(ct_test::pendulumProblem(kK * kDt), settings);
    EXPECT_TRUE(riccati.getLQSolver()->supportsStagewiseBackwardPass());  // the default
    const std::vector<double> reference = iterationCosts(riccati);
    ASSERT_GT(reference.size(), 5u);

    for (int threads : {1, 2}) {
        SCOPED_TRACE("threads " + std::to_string(threads));
        auto s = settings;
        s.nThreads = threads;  // pipelineBackwardPass stays on: it must fall back, not fail
        NLOptConSolver<2, 1> solver(ct_test::pendulumProblem(kK * kDt), s);
        auto dense = std::make_shared<DenseKKTSolver>();
        solver.setLQSolver(dense);
        EXPECT_EQ(solver.getLQSolver(), dense);
        const std::vector<double> costs = iterationCosts(solver);
        ASSERT_EQ(costs.size(), reference.size());
        for (std::size_t i = 0; i < costs.size(); ++i)
            EXPECT_NEAR(costs[i], reference[i], 1e-8 * reference[0]) << "iteration " << i;
        // Every iteration went through the dense solver.
        EXPECT_EQ(dense->solves, static_cast<int>(costs.size()));  // one record per iteration
        EXPECT_EQ(dense->forwardPasses, dense->solves);
        double du = 0.0;
        for (int k = 0; k < kK; ++k)
            du = std::max(du, std::abs(solver.getControls()[k](0) - riccati.getControls()[k](0)));
        EXPECT_LT(du, 1e-7);
    }
}

TEST(LQSolverInterface, RejectsANullSolverAndStagewiseCallsItCannotServe) {
    NLOptConSolver<2, 1> solver(ct_test::pendulumProblem(kK * kDt),
                                ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt));
    EXPECT_THROW(solver.setLQSolver(nullptr), ct::Error);
    DenseKKTSolver dense;
    EXPECT_FALSE(dense.supportsStagewiseBackwardPass());
    EXPECT_THROW(dense.beginBackwardPass(), ct::Error);
    EXPECT_THROW(dense.backwardStage(0), ct::Error);
    RiccatiRegularization bad;
    bad.epsilon = -1.0;
    EXPECT_THROW(dense.setRegularization(bad), ct::Error);
    // The solver hands its regularisation on to a new LQ solver.
    auto s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt);
    s.epsilon = 1e-3;
    NLOptConSolver<2, 1> regularised(ct_test::pendulumProblem(kK * kDt), s);
    auto other = std::make_shared<GNRiccatiSolver<2, 1>>();
    regularised.setLQSolver(other);
    EXPECT_EQ(other->getRegularization().epsilon, 1e-3);
}

// recordSmallestEigenvalue (the original's setting) reaches the LQ solver: with it the smallest
// eigenvalue of the control Hessians is recorded; without it the eigenvalue floor decomposes
// only a Hessian that failed its Cholesky test (none here, or one below the floor).
TEST(LQSolverInterface, TheSmallestEigenvalueIsRecordedWhenAsked) {
    for (bool record : {false, true}) {
        SCOPED_TRACE(record ? "recorded" : "not recorded");
        auto s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt);
        s.fixedHessianCorrection = false;
        s.recordSmallestEigenvalue = record;
        NLOptConSolver<2, 1> solver(ct_test::pendulumProblem(kK * kDt), s);
        solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
        solver.runIteration();
        const auto& lq = *solver.getLQSolver();
        EXPECT_EQ(lq.getRegularization().recordSmallestEigenvalue, record);
        const double smallest = lq.getSmallestEigenvalue();
        if (record) {
            EXPECT_TRUE(std::isfinite(smallest));
            EXPECT_GT(smallest, 0.0);  // R + B'SB with R positive definite
        } else {
            EXPECT_TRUE(std::isinf(smallest) || smallest < s.epsilon) << smallest;
        }
    }
}
