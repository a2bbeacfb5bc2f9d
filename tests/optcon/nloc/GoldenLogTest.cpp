// Golden iteration log: the cost sequence of iLQR, GNMS and GNMS(5) on a fixed pendulum swing-up,
// stored from a reviewed run (this file's first version, g++ 12.2, x86-64) and compared within a
// relative 1e-8, so that any change of the algorithm's numbers is noticed.
#include <gtest/gtest.h>

#include <sstream>

#include "TestProblems.h"

using namespace ct::optcon;

namespace {
std::vector<double> costSequence(NLOptConSettings::NLOCP_ALGORITHM algorithm, int K_shot = 1) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    const auto problem = ct_test::pendulumProblem(K * dt);
    auto settings = ct_test::tightSettings(algorithm, K_shot, dt);
    settings.max_iterations = 8;
    NLOptConSolver<2, 1> solver(problem, settings);
    solver.setInitialGuess(ct_test::pendulumGuess(K, dt, true));
    std::vector<double> costs{solver.getCost()};
    solver.solve();
    for (const auto& r : solver.getIterationRecords())
        costs.push_back(r.cost);
    return costs;
}

void expectSequence(const std::vector<double>& actual, const std::vector<double>& golden) {
    std::ostringstream os;  // printed on failure, to review and update the golden values
    os.precision(17);
    for (double c : actual)
        os << c << ", ";
    SCOPED_TRACE("actual sequence: " + os.str());
    ASSERT_EQ(actual.size(), golden.size());
    for (std::size_t i = 0; i < golden.size(); ++i)
        EXPECT_NEAR(actual[i], golden[i], 1e-8 * std::abs(golden[i])) << "iteration " << i;
}
}  // namespace

TEST(GoldenLog, ILQRPendulum) {
    expectSequence(costSequence(NLOptConSettings::ILQR),
                   {1983.790484618961, 84.672112336410422, 8.9535304346973366, 5.2989322605366889,
                    4.3633639921530216, 4.3245611959967896, 4.3231040456614833, 4.3230268321551168,
                    4.3230226315492333});
}

TEST(GoldenLog, GNMSPendulum) {
    // GNMS starts lower: its gapped initial states are not a rollout.
    expectSequence(costSequence(NLOptConSettings::GNMS),
                   {4.7081024283363515, 4.9103322304989367, 4.3494013327309169, 4.3243831020347452,
                    4.3230953783130621, 4.323026357452723, 4.3230226055626506, 4.3230224009250744,
                    4.3230223897548132});
}

TEST(GoldenLog, GNMS5Pendulum) {
    // Shots of five stages: the first cost is that of eight rollouts from the gapped states; it
    // ends at the optimum the other two reach (4.32302239).
    expectSequence(costSequence(NLOptConSettings::GNMS, 5),
                   {77.731166603668072, 5.2500036557276761, 4.3896913051858855, 4.3262505972140026,
                    4.3231927507740862, 4.323031617194224, 4.3230228920117453, 4.3230224165555615,
                    4.3230223906081005});
}
