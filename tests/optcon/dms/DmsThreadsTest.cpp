// DMS on several threads (shots and the Hessian's blocks integrated in parallel) gives what one
// thread gives; also run under ThreadSanitizer (.ci/run).
#include <gtest/gtest.h>

#include "DmsTestProblems.h"

using namespace ct::optcon;
using namespace ct_test;

TEST(DmsThreadsTest, ThreadsGiveTheSameSolution) {
    const auto problem = pendulumProblem(3.0);
    DmsSettings s = dmsSettings(30, 3.0, 0.01);
    DmsSolver<2, 1> one(problem, s);
    s.nThreads_ = 3;
    DmsSolver<2, 1> three(problem, s);
    one.setInitialGuess(pendulumGuess(30, 0.1, true));
    three.setInitialGuess(pendulumGuess(30, 0.1, true));
    ASSERT_TRUE(one.solve());
    ASSERT_TRUE(three.solve());
    // The shots are integrated independently: the same arithmetic on any thread.
    EXPECT_EQ(one.getIterationCount(), three.getIterationCount());
    for (size_t i = 0; i < one.getStates().size(); ++i)
        EXPECT_EQ(one.getStates()[i], three.getStates()[i]) << i;
    for (size_t i = 0; i < one.getControls().size(); ++i)
        EXPECT_EQ(one.getControls()[i], three.getControls()[i]) << i;
}
