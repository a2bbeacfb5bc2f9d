// MPC: horizons of every mode, timing statistics, settings files, warm starts, the LQR closed loop
// it must reproduce on an LQ problem, delay compensation on an LTI system, and failure injection.
#include <gtest/gtest.h>

#include <ct/optcon/mpc/MPC.h>
#include <fstream>

#include "../nloc/TestProblems.h"

using namespace ct::optcon;
using Solver = NLOptConSolver<2, 1>;
using Policy = ct::core::StateFeedbackController<2, 1>;

namespace {
// x'' = u (double integrator) with cost dt sum (x'Qx + u'Ru) + x_K' P x_K, P the DARE solution
// of the exactly discretised problem, so that every finite horizon has the infinite-horizon
// discrete LQR solution u = K_d x.
struct LQSetup {
    explicit LQSetup(double dt = 0.01) {
        A << 0, 1, 0, 0;
        B << 0, 1;
        Ad << 1, dt, 0, 1;
        Bd << dt * dt / 2, dt;
        Q = Eigen::Vector2d(1.0, 0.5).asDiagonal();
        R << 0.1;
        DARE<2, 1> dare;
        P = dare.solveDoubling(Q * dt, R * dt, Ad, Bd, K);
    }
    ContinuousOptConProblem<2, 1> problem(double tf, const Eigen::Vector2d& x0) const {
        auto lti = std::make_shared<ct::core::LTISystem<2, 1>>(A, B);
        auto cost = std::make_shared<CostFunctionAnalytical<2, 1>>();
        const Eigen::Vector2d z = Eigen::Vector2d::Zero();
        const Eigen::Matrix<double, 1, 1> u0 = Eigen::Matrix<double, 1, 1>::Zero();
        cost->addIntermediateTerm(std::make_shared<TermQuadratic<2, 1>>(Q, R, z, u0));
        cost->addFinalTerm(
            std::make_shared<TermQuadratic<2, 1>>(P, Eigen::Matrix<double, 1, 1>::Zero(), z, u0));
        return ContinuousOptConProblem<2, 1>(tf, x0, lti, cost, lti);
    }
    Eigen::Matrix2d A, Ad, Q, P;
    Eigen::Vector2d B, Bd;
    Eigen::Matrix<double, 1, 1> R;
    Eigen::Matrix<double, 1, 2> K;  // u = K x
};

NLOptConSettings rtiSettings(double dt) {
    NLOptConSettings s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, dt);
    s.max_iterations = 1;
    return s;
}

Policy zeroGuess(int K, double dt) {
    return Policy(ct::core::StateVectorArray<2>(K + 1, Eigen::Vector2d::Zero()),
                  ct::core::ControlVectorArray<1>(K, Eigen::Matrix<double, 1, 1>::Zero()),
                  ct::core::FeedbackArray<2, 1>(K, Eigen::Matrix<double, 1, 2>::Zero()), dt);
}

}  // namespace

TEST(MpcTimeHorizon, EveryModeGivesItsHorizon) {
    mpc_settings s;
    s.minimumTimeHorizonMpc_ = 0.4;
    s.mpc_mode = CONSTANT_RECEDING_HORIZON;
    EXPECT_DOUBLE_EQ(mpcTimeHorizon(s, 1.0, 2.0, 2.7), 1.0);
    s.mpc_mode = FIXED_FINAL_TIME;
    EXPECT_DOUBLE_EQ(mpcTimeHorizon(s, 1.0, 2.0, 2.25), 0.75);
    EXPECT_LE(mpcTimeHorizon(s, 1.0, 2.0, 3.0), 0.0);
    s.mpc_mode = FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON;
    EXPECT_DOUBLE_EQ(mpcTimeHorizon(s, 1.0, 2.0, 2.25), 0.75);
    EXPECT_DOUBLE_EQ(mpcTimeHorizon(s, 1.0, 2.0, 2.9), 0.4);
    s.mpc_mode = RECEDING_HORIZON_WITH_FIXED_FINAL_TIME;
    EXPECT_DOUBLE_EQ(mpcTimeHorizon(s, 1.0, 2.0, 2.3), 1.0);
    EXPECT_NEAR(mpcTimeHorizon(s, 1.0, 2.0, 2.9), 0.5, 1e-12);
    EXPECT_LE(mpcTimeHorizon(s, 1.0, 2.0, 3.5), 0.0);
}

TEST(MpcTimings, PercentilesAndDeadlines) {
    MpcTimings t(0.005);
    for (int i = 1; i <= 100; ++i)
        t.record(0.0001 * i, 0.0);  // 0.1 ms .. 10 ms
    EXPECT_EQ(t.numCycles(), 100);
    EXPECT_NEAR(t.percentile(0.5), 0.0050, 1e-12);
    EXPECT_NEAR(t.percentile(0.99), 0.0099, 1e-12);
    EXPECT_NEAR(t.percentile(1.0), 0.0100, 1e-12);
    EXPECT_NEAR(t.percentile(0.0), 0.0001, 1e-12);
    EXPECT_EQ(t.missedDeadlines(), 50);  // 5.1 ms .. 10 ms
    EXPECT_THROW(t.percentile(1.5), ct::Error);
}

TEST(MpcSettings, LoadsAndRejects) {
    const std::string file = ::testing::TempDir() + "/ct_mpc_settings.info";
    std::ofstream(file) << "mpc\n{\n  mpc_mode fixed_final_time_with_min_time_horizon\n"
                           "  stateForwardIntegration_ true\n  fixedDelayUs_ 2500\n"
                           "  minimumTimeHorizonMpc_ 0.3\n  coldStart_ false\n}\n"
                           "bad\n{\n  fixedDelayUs_ -3\n}\nunknown\n{\n  coldstart_ true\n}\n";
    mpc_settings s;
    s.load(file, "mpc");
    EXPECT_EQ(s.mpc_mode, FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON);
    EXPECT_TRUE(s.stateForwardIntegration_);
    EXPECT_EQ(s.fixedDelayUs_, 2500);
    EXPECT_DOUBLE_EQ(s.minimumTimeHorizonMpc_, 0.3);
    EXPECT_THROW(s.load(file, "bad"), ct::Error);
    try {
        s.load(file, "unknown");
        FAIL() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("coldstart_"), std::string::npos) << e.what();
    }
    EXPECT_THROW(s.load(file, "missing"), ct::Error);
    // A rejected file leaves the settings as they were.
    EXPECT_EQ(s.fixedDelayUs_, 2500);
    // The original toolbox's files give the mode's number; earlier ct files wrote mpc_mode_.
    const std::string original = ::testing::TempDir() + "/ct_mpc_settings_original.info";
    std::ofstream(original) << "mpc\n{\n  mpc_mode 3\n}\nold\n{\n  mpc_mode_ 0\n}\n";
    s.load(original, "mpc");
    EXPECT_EQ(s.mpc_mode, RECEDING_HORIZON_WITH_FIXED_FINAL_TIME);
    s.load(original, "old");
    EXPECT_EQ(s.mpc_mode, FIXED_FINAL_TIME);
    mpc_settings forever;
    forever.maxIterationsPerCycle_ = 2000000000;
    try {
        forever.validate();
        ADD_FAILURE() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("maxIterationsPerCycle_ must be in [1, 100000]"),
                  std::string::npos)
            << e.what();
    }
    // A forward-integration step so small that every cycle would take millions of steps.
    mpc_settings tiny;
    tiny.stateForwardIntegration_dt_ = 1e-9;
    try {
        tiny.validate();
        ADD_FAILURE() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("stateForwardIntegration_dt_"), std::string::npos);
    }
}

TEST(MpcPolicyHandler, ShiftedPolicyEqualsThePreviousOnTheOverlap) {
    const int K = 10;
    const double dt = 0.1;
    ct::core::StateVectorArray<2> x(K + 1);
    ct::core::ControlVectorArray<1> u(K);
    ct::core::FeedbackArray<2, 1> L(K);
    for (int k = 0; k <= K; ++k)
        x[k] << k, -2.0 * k;
    for (int k = 0; k < K; ++k) {
        u[k] << 10.0 + k;
        L[k] << k, 1.0;
    }
    const Policy last(x, u, L, dt);
    MpcPolicyHandler<2, 1> handler;
    const Policy shifted = handler.designWarmStartingPolicy(3 * dt, K, dt, last);
    for (int k = 0; k + 3 <= K; ++k)
        EXPECT_EQ(shifted.x_ref()[k], x[k + 3]) << k;
    for (int k = 0; k + 3 < K; ++k) {
        EXPECT_EQ(shifted.uff()[k], u[k + 3]);
        EXPECT_EQ(shifted.K()[k], L[k + 3]);
    }
    // Past the end the last values are held.
    EXPECT_EQ(shifted.x_ref()[K], x[K]);
    EXPECT_EQ(shifted.uff()[K - 1], u[K - 1]);
    // Half a stage: states interpolate, inputs hold.
    const Policy half = handler.designWarmStartingPolicy(0.5 * dt, K, dt, last);
    EXPECT_LT((half.x_ref()[2] - Eigen::Vector2d(2.5, -5.0)).norm(), 1e-12);
    EXPECT_EQ(half.uff()[2], u[2]);
}

TEST(MPC, ReproducesTheInfiniteHorizonLQRClosedLoop) {
    const double dt = 0.01, T = 1.0;
    const LQSetup lq(dt);
    const Eigen::Vector2d x0(1.0, 0.0);
    MPC<Solver> mpc(lq.problem(T, x0), rtiSettings(dt));
    mpc.setInitialGuess(zeroGuess(int(T / dt), dt));
    Eigen::Vector2d x = x0, xLqr = x0;
    for (int k = 0; k < 200; ++k) {
        const double t = k * dt;
        mpc.prepareIteration(t);
        Policy policy;
        double tPolicy = 0;
        ASSERT_TRUE(mpc.finishIteration(x, t, policy, tPolicy));
        EXPECT_DOUBLE_EQ(tPolicy, t);
        // The first gain is the infinite-horizon gain (RK4 of an LTI system is exact to dt^5).
        EXPECT_LT((policy.K()[0] - lq.K).norm(), 1e-8 * lq.K.norm()) << k;
        Eigen::Matrix<double, 1, 1> u;
        policy.computeControl(x, 0.0, u);
        // The plant and the LQR loop, both exactly discretised, input held over the cycle.
        x = lq.Ad * x + lq.Bd * u(0);
        xLqr = (lq.Ad + lq.Bd * lq.K) * xLqr;
        EXPECT_LT((x - xLqr).norm(), 1e-6) << k;
    }
    EXPECT_LT(x.norm(), 0.25);  // and it converges, as the LQR loop does
    EXPECT_EQ(mpc.timings().numCycles(), 200);
    EXPECT_EQ(mpc.numShiftedWarmStarts(), 199);  // every cycle after the first, in place
    EXPECT_EQ(mpc.numFailures(), 0);
    EXPECT_FALSE(mpc.timeHorizonReached());
}

namespace {
// A handler of its own: a derived class is not assumed to warm start by the stage shift unless
// it says so.
class CountingHandler : public MpcPolicyHandler<2, 1> {
public:
    explicit CountingHandler(bool stageShift) : stageShift_(stageShift) {}
    bool warmStartIsStageShift() const override { return stageShift_; }

private:
    bool stageShift_;
};
class PlainDerivedHandler : public MpcPolicyHandler<2, 1> {};
}  // namespace

TEST(MPC, TheHandlerSaysWhetherItsWarmStartIsTheStageShift) {
    const double dt = 0.01, T = 0.3;
    const LQSetup lq(dt);
    EXPECT_TRUE((MpcPolicyHandler<2, 1>().warmStartIsStageShift()));
    EXPECT_FALSE(PlainDerivedHandler().warmStartIsStageShift());
    for (const bool stageShift : {true, false}) {
        MPC<Solver> mpc(lq.problem(T, Eigen::Vector2d(1.0, 0.0)), rtiSettings(dt), mpc_settings(),
                        std::make_shared<CountingHandler>(stageShift));
        mpc.setInitialGuess(zeroGuess(int(T / dt), dt));
        Eigen::Vector2d x(1.0, 0.0);
        Policy policy;
        double tPolicy = 0;
        for (int k = 0; k < 10; ++k) {
            mpc.prepareIteration(k * dt);
            ASSERT_TRUE(mpc.finishIteration(x, k * dt, policy, tPolicy));
        }
        EXPECT_EQ(mpc.numShiftedWarmStarts(), stageShift ? 9 : 0);
    }
}

TEST(MPC, TracksATimeVaryingReferenceOnItsOwnClock) {
    // The reference position steps from 0 to 1 at MPC time 1 s (100 samples of 10 ms, held
    // after). The MPC's first cycle is at t = 10 s, so its clock reads t - 10.
    const double dt = 0.01, T = 0.5, tFirst = 10.0;
    const LQSetup lq(dt);
    ct::core::StateVectorArray<2> xs;
    for (int i = 0; i <= 300; ++i)
        xs.push_back(Eigen::Vector2d(i >= 100 ? 1.0 : 0.0, 0.0));
    const ct::core::ControlVectorArray<1> us(1, Eigen::Matrix<double, 1, 1>::Zero());
    const ct::core::StateTrajectory<2> xRef(xs, dt, 0.0, ct::core::LIN);
    const ct::core::ControlTrajectory<1> uRef(us, dt, 0.0, ct::core::LIN);
    const Eigen::Matrix2d Q = Eigen::Vector2d(100.0, 1.0).asDiagonal();
    auto cost = std::make_shared<CostFunctionAnalytical<2, 1>>();
    cost->addIntermediateTerm(std::make_shared<TermQuadTracking<2, 1>>(Q, lq.R, xRef, uRef));
    cost->addFinalTerm(std::make_shared<TermQuadTracking<2, 1>>(
        10.0 * Q, Eigen::Matrix<double, 1, 1>::Zero(), xRef, uRef));
    auto lti = std::make_shared<ct::core::LTISystem<2, 1>>(lq.A, lq.B);
    MPC<Solver> mpc(ContinuousOptConProblem<2, 1>(T, Eigen::Vector2d::Zero(), lti, cost, lti),
                    rtiSettings(dt));
    mpc.setInitialGuess(zeroGuess(int(T / dt), dt));
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    std::vector<double> position;
    for (int k = 0; k <= 300; ++k) {
        const double t = tFirst + k * dt;
        mpc.prepareIteration(t);
        EXPECT_NEAR(mpc.getSolver().getCostTimeOffset(), k * dt, 1e-12);
        Policy policy;
        double tPolicy = 0;
        ASSERT_TRUE(mpc.finishIteration(x, t, policy, tPolicy));
        Eigen::Matrix<double, 1, 1> u;
        policy.computeControl(x, 0.0, u);
        x = lq.Ad * x + lq.Bd * u(0);
        position.push_back(x(0));
    }
    // Until the step enters the 0.5 s horizon (MPC time 0.5) nothing moves: the problem is zero.
    for (int k = 0; k < 49; ++k)
        EXPECT_EQ(position[static_cast<std::size_t>(k)], 0.0) << k;
    // Then the MPC previews it and starts early; a second after the step it is there.
    EXPECT_GT(position[90], 0.05);
    EXPECT_LT(position[90], 0.9);
    EXPECT_NEAR(position[300], 1.0, 0.02);
}

TEST(MPC, FixedFinalTimeShrinksTheHorizonUntilItIsUsedUp) {
    const LQSetup lq;
    const double dt = 0.01;
    mpc_settings s;
    s.mpc_mode = FIXED_FINAL_TIME;
    MPC<Solver> mpc(lq.problem(0.2, Eigen::Vector2d(1, 0)), rtiSettings(dt), s);
    mpc.setInitialGuess(zeroGuess(20, dt));
    Eigen::Vector2d x(1, 0);
    int cycles = 0;
    for (double t = 0.0; t < 1.0; t += 0.05) {
        mpc.prepareIteration(t);
        if (mpc.timeHorizonReached())
            break;
        EXPECT_NEAR(mpc.currentTimeHorizon(), 0.2 - t, 1e-9);
        EXPECT_EQ(mpc.getSolver().getNumStages(), int(std::lround((0.2 - t) / dt)));
        Policy policy;
        double tp;
        ASSERT_TRUE(mpc.finishIteration(x, t, policy, tp));
        ++cycles;
    }
    EXPECT_EQ(cycles, 4);  // t = 0, 0.05, 0.1, 0.15
    EXPECT_TRUE(mpc.timeHorizonReached());
    Policy policy;
    double tp;
    EXPECT_THROW(mpc.finishIteration(x, 0.2, policy, tp), ct::Error);
}

TEST(MPC, DelayCompensationPredictsTheStateOnAnLTISystem) {
    const LQSetup lq;
    const double dt = 0.01;
    mpc_settings s;
    s.stateForwardIntegration_ = true;
    s.useExternalTiming_ = true;
    s.fixedDelayUs_ = 30000;  // 30 ms
    s.stateForwardIntegration_dt_ = 1e-4;
    MPC<Solver> mpc(lq.problem(1.0, Eigen::Vector2d(1, 0)), rtiSettings(dt), s);
    mpc.setInitialGuess(zeroGuess(100, dt));
    Eigen::Vector2d x(1.0, 0.0);
    Policy policy;
    double tp = 0;
    mpc.prepareIteration(0.0);
    ASSERT_TRUE(mpc.finishIteration(x, 0.0, policy, tp));
    // Without a running policy yet nothing is predicted; the policy starts at 0 + 30 ms anyway.
    EXPECT_EQ(mpc.lastPredictedState(), x);
    EXPECT_NEAR(tp, 0.03, 1e-12);
    // Second cycle at t = 0.05 with the state measured then: the MPC integrates it over 30 ms
    // under the running policy. The same integration by hand (fine RK4 with the policy's
    // piecewise-constant feedforward and its feedback) must agree.
    const Policy running = policy;
    const double tRunning = tp;
    x << 0.9, -0.4;
    mpc.prepareIteration(0.05);
    ASSERT_TRUE(mpc.finishIteration(x, 0.05, policy, tp));
    // x' = A x + B pi(x, t - t_policy): the closed loop under the running policy, by RK4 with
    // the policy evaluated at every stage.
    Policy copy = running;
    const auto f = [&](const Eigen::Vector2d& y, double t) {
        Eigen::Matrix<double, 1, 1> u;
        copy.computeControl(y, t - tRunning, u);
        return Eigen::Vector2d(lq.A * y + lq.B * u(0));
    };
    Eigen::Vector2d expected = x;
    const int n = 300;
    const double h = 0.03 / n;
    for (int i = 0; i < n; ++i) {
        const double t = 0.05 + i * h;
        const Eigen::Vector2d k1 = f(expected, t), k2 = f(expected + h / 2 * k1, t + h / 2),
                              k3 = f(expected + h / 2 * k2, t + h / 2),
                              k4 = f(expected + h * k3, t + h);
        expected += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_LT((mpc.lastPredictedState() - expected).norm(), 1e-9);
    EXPECT_GT((mpc.lastPredictedState() - x).norm(), 1e-3);  // it did move
    EXPECT_NEAR(tp, 0.08, 1e-12);
    EXPECT_NEAR(mpc.lastDelay(), 0.03, 1e-15);
}

namespace {
// The double integrator that fails (NaN) while `broken` is set: a stand-in for a model that
// blows up or a solver that diverges.
class Breakable : public ct::core::LTISystem<2, 1> {
public:
    explicit Breakable(std::shared_ptr<bool> broken)
        : LTISystem<2, 1>((Eigen::Matrix2d() << 0, 1, 0, 0).finished(), Eigen::Vector2d(0, 1)),
          broken_(std::move(broken)) {}
    Breakable* clone() const override { return new Breakable(*this); }
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        LTISystem<2, 1>::computeControlledDynamics(x, t, u, dx);
        if (*broken_)
            dx(1) = std::nan("");
    }

private:
    std::shared_ptr<bool> broken_;
};
}  // namespace

TEST(MPC, KeepsTheLastGoodPolicyWhenTheSolverFails) {
    const LQSetup lq;
    const double dt = 0.01;
    auto broken = std::make_shared<bool>(false);
    auto system = std::make_shared<Breakable>(broken);
    auto problem = lq.problem(0.5, Eigen::Vector2d(1, 0));
    problem.setNonlinearSystem(system);
    MPC<Solver> mpc(problem, rtiSettings(dt));
    mpc.setInitialGuess(zeroGuess(50, dt));
    Eigen::Vector2d x(1, 0);
    Policy good, policy;
    double tGood = 0, tp = 0;
    for (int k = 0; k < 10; ++k) {
        const double t = 0.01 * k;
        if (k == 4)
            *broken = true;  // cycles 4, 5, 6 fail
        if (k == 7)
            *broken = false;
        mpc.prepareIteration(t);
        const bool ok = mpc.finishIteration(x, t, policy, tp);
        if (k >= 4 && k < 7) {
            EXPECT_FALSE(ok) << k;
            // The last good policy, with its own time origin.
            EXPECT_EQ(policy.uff()[0], good.uff()[0]);
            EXPECT_DOUBLE_EQ(tp, tGood);
        } else {
            EXPECT_TRUE(ok) << k;
            good = policy;
            tGood = tp;
        }
        for (const auto& u : policy.uff())
            ASSERT_TRUE(std::isfinite(u(0)));
    }
    EXPECT_EQ(mpc.numFailures(), 3);
    // In place: cycles 1-3 and 8-9. Cycle 4's shift fails in the tail's rollout; after a failure
    // the solver no longer holds the last good policy, so cycles 5-7 roll it out again.
    EXPECT_EQ(mpc.numShiftedWarmStarts(), 5);
    EXPECT_FALSE(mpc.lastFailure().empty());
    EXPECT_NE(mpc.mpcSummary().find("solver failures 3"), std::string::npos) << mpc.mpcSummary();
}

namespace {
//! The double integrator whose dynamics throw a std::runtime_error (not a ct::Error) while
//! `broken` is set: a user's model that fails in its own way.
class Throwing : public ct::core::LTISystem<2, 1> {
public:
    explicit Throwing(std::shared_ptr<bool> broken)
        : LTISystem<2, 1>((Eigen::Matrix2d() << 0, 1, 0, 0).finished(), Eigen::Vector2d(0, 1)),
          broken_(std::move(broken)) {}
    Throwing* clone() const override { return new Throwing(*this); }
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        if (*broken_)
            throw std::runtime_error("the user's model failed");
        LTISystem<2, 1>::computeControlledDynamics(x, t, u, dx);
    }

private:
    std::shared_ptr<bool> broken_;
};
}  // namespace

TEST(MPC, AnyExceptionOfTheModelGivesTheLastGoodPolicy) {
    const LQSetup lq;
    const double dt = 0.01;
    auto broken = std::make_shared<bool>(false);
    auto problem = lq.problem(0.5, Eigen::Vector2d(1, 0));
    problem.setNonlinearSystem(std::make_shared<Throwing>(broken));
    MPC<Solver> mpc(problem, rtiSettings(dt));
    mpc.setInitialGuess(zeroGuess(50, dt));
    Policy policy, good;
    double tp = 0, tGood = 0;
    for (int k = 0; k < 6; ++k) {
        const double t = dt * k;
        *broken = (k == 2 || k == 3);
        bool ok = false;
        EXPECT_NO_THROW({
            mpc.prepareIteration(t);
            ok = mpc.finishIteration(Eigen::Vector2d(1, 0), t, policy, tp);
        }) << k;
        if (*broken) {
            EXPECT_FALSE(ok) << k;
            EXPECT_EQ(policy.uff()[0], good.uff()[0]) << k;
            EXPECT_DOUBLE_EQ(tp, tGood);
            EXPECT_NE(mpc.lastFailure().find("the user's model failed"), std::string::npos);
        } else {
            EXPECT_TRUE(ok) << k;
            good = policy;
            tGood = tp;
        }
    }
    EXPECT_EQ(mpc.numFailures(), 2);
}

TEST(MPC, AJumpInTimeOfAnySizeIsACycleLikeAnyOther) {
    // From t = 0.02 to t = 1e12 s (1e14 stages of dt): the warm start holds the last values, the
    // stage index never overflows, and the solve from the measured state goes on.
    const LQSetup lq;
    const double dt = 0.01;
    MPC<Solver> mpc(lq.problem(0.5, Eigen::Vector2d(1, 0)), rtiSettings(dt));
    mpc.setInitialGuess(zeroGuess(50, dt));
    Policy policy;
    double tp = 0;
    for (double t : {0.0, 0.01, 0.02, 1e12, 1e12 + 0.01}) {
        mpc.prepareIteration(t);
        ASSERT_TRUE(mpc.finishIteration(Eigen::Vector2d(1, 0), t, policy, tp)) << t;
        EXPECT_DOUBLE_EQ(tp, t);
        for (const auto& u : policy.uff())
            ASSERT_TRUE(std::isfinite(u(0)));
    }
    // The LQR feedback at x = (1, 0): the first control of the last cycle's plan.
    EXPECT_NEAR(policy.uff()[0](0), (lq.K * Eigen::Vector2d(1, 0))(0), 1e-6);
}

TEST(MPC, RejectsBadUse) {
    const LQSetup lq;
    MPC<Solver> mpc(lq.problem(0.5, Eigen::Vector2d(1, 0)), rtiSettings(0.01));
    EXPECT_THROW(mpc.prepareIteration(0.0), ct::Error);  // no initial guess
    mpc.setInitialGuess(zeroGuess(50, 0.01));
    Policy policy;
    double tp;
    EXPECT_THROW(mpc.finishIteration(Eigen::Vector2d(1, 0), 0.0, policy, tp), ct::Error);
    mpc.prepareIteration(0.0);
    EXPECT_THROW(mpc.finishIteration(Eigen::Vector2d(NAN, 0), 0.0, policy, tp), ct::Error);
    mpc_settings bad;
    bad.maxIterationsPerCycle_ = 0;
    EXPECT_THROW(MPC<Solver>(lq.problem(0.5, Eigen::Vector2d(1, 0)), rtiSettings(0.01), bad),
                 ct::Error);
}

// A constrained problem in the loop: the double integrator from 1 m with |u| <= 0.5 (the LQR gain
// asks for several times that), one interior-point solve per cycle whose multipliers are shifted
// with the horizon. The applied input never exceeds the limit, the limit binds early, and the
// state comes to rest.
TEST(MPC, KeepsAnInputLimitInClosedLoop) {
    const double dt = 0.01, T = 1.0, limit = 0.5;
    const LQSetup lq(dt);
    const Eigen::Vector2d x0(1.0, 0.0);
    auto problem = lq.problem(T, x0);
    auto box = std::make_shared<ConstraintContainerAnalytical<2, 1>>();
    box->addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<2, 1>>(Eigen::Matrix<double, 1, 1>(-limit),
                                                       Eigen::Matrix<double, 1, 1>(limit)),
        false);
    problem.setInputBoxConstraints(box);
    MPC<Solver> mpc(problem, rtiSettings(dt));
    mpc.setInitialGuess(zeroGuess(int(T / dt), dt));
    Eigen::Vector2d x = x0;
    double largest = 0.0;
    for (int k = 0; k < 600; ++k) {
        const double t = k * dt;
        mpc.prepareIteration(t);
        Policy policy;
        double tPolicy = 0;
        ASSERT_TRUE(mpc.finishIteration(x, t, policy, tPolicy)) << k;
        Eigen::Matrix<double, 1, 1> u;
        policy.computeControl(x, 0.0, u);
        EXPECT_LE(std::abs(u(0)), limit + 1e-6) << k;
        largest = std::max(largest, std::abs(u(0)));
        x = lq.Ad * x + lq.Bd * u(0);
    }
    EXPECT_GT(largest, limit - 1e-6);  // the limit bound the input
    EXPECT_LT(x.norm(), 0.05);
    EXPECT_EQ(mpc.numFailures(), 0);
    EXPECT_EQ(mpc.numShiftedWarmStarts(), 599);
}
