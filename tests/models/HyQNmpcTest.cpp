// HyQ's whole-body NMPC: the equilibria it regulates to, and the closed loop against the templated
// model on a finer step (stand through a sideways push; squat and rise; squat jump).
#include <gtest/gtest.h>

#include <vector>

#include <ct/models/HyQ.h>
#include <ct/models/HyQClosedLoop.h>
#include <ct/models/HyQGenerated.h>
#include <ct/rbd/algorithm/Kinematics.h>

using namespace ct::models;

namespace {
//! The templated model's (not the generated code's) accelerations at (x, u).
Eigen::Matrix<double, 18, 1> accelerations(const HyQNmpc::Equilibrium& e) {
    auto hyq = HyQ::system();
    Eigen::Matrix<double, 36, 1> dx;
    hyq->computeControlledDynamics(Eigen::Matrix<double, 36, 1>(e.x), 0.0,
                                   Eigen::Matrix<double, 12, 1>(e.u), dx);
    return dx.tail<18>();
}

std::vector<Eigen::Vector3d> feet(const Eigen::VectorXd& x) {
    auto hyq = HyQ::system();
    const auto& model = hyq->model();
    ct::rbd::RigidBodyData<double> data(model);
    ct::rbd::forwardKinematics(model, data, hyq->basePose(Eigen::Matrix<double, 36, 1>(x)),
                               Eigen::VectorXd(x.segment<12>(6)));
    std::vector<Eigen::Vector3d> p;
    for (const char* f : HyQ::footFrames())
        p.push_back(ct::rbd::framePose(model, data, model.frameId(f)).translation());
    return p;
}
}  // namespace

TEST(HyQNmpc, StandingEquilibriumIsAtRestOnBothModels) {
    const auto eq = HyQNmpc::standingEquilibrium();
    // Solved on the generated code to 1e-9; the templated model agrees to rounding.
    EXPECT_LT(accelerations(eq).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_TRUE(eq.x.tail<18>().isZero(0.0));
    EXPECT_NEAR(eq.x(5), 0.547, 0.01);  // the stance height with ~1.4 cm of contact compression
    // Left-right symmetry of the torques (HAA and the sagittal joints of mirrored legs).
    EXPECT_NEAR(eq.u(0), -eq.u(6), 1e-9);
    EXPECT_NEAR(eq.u(1), eq.u(7), 1e-9);
    EXPECT_NEAR(eq.u(2), eq.u(8), 1e-9);
    // The four feet carry the weight.
    auto hyq = HyQ::system();
    Eigen::Matrix<double, 36, 1> dx;
    hyq->computeControlledDynamics(Eigen::Matrix<double, 36, 1>(eq.x), 0.0,
                                   Eigen::Matrix<double, 12, 1>(eq.u), dx);
    double total = 0.0;
    for (const auto& f : hyq->contactForces())
        total += f(2);
    EXPECT_NEAR(total, HyQ::model().totalMass() * 9.81, 1e-6);
}

TEST(HyQNmpc, SquatKeepsTheFeetWhereTheyStand) {
    const auto stand = HyQNmpc::standingEquilibrium();
    const auto squat = HyQNmpc::squatEquilibrium(stand, 0.08);
    EXPECT_LT(accelerations(squat).cwiseAbs().maxCoeff(), 1e-7);
    // The same weight compresses the same springs: the trunk is 8 cm lower (to the tiny change
    // of the pitch), and the knees bend further.
    EXPECT_NEAR(squat.x(5), stand.x(5) - 0.08, 1e-3);
    EXPECT_LT(std::abs(squat.x(8)), std::abs(stand.x(8)) + 0.5);
    EXPECT_GT(std::abs(squat.x(8)), std::abs(stand.x(8)) + 0.1);
    const auto a = feet(stand.x), b = feet(squat.x);
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_LT((a[i] - b[i]).norm(), 2e-3) << "foot " << i;  // the springs' compression shifts
}

TEST(HyQNmpc, RiccatiProductsSettingReachesTheSolver) {
    using ct::optcon::RiccatiProducts;
    namespace sk = ct::optcon::smallkernels;
    std::vector<RiccatiProducts> paths{RiccatiProducts::Auto, RiccatiProducts::Eigen};
    if (sk::supported(sk::KernelIsa::Avx2))
        paths.push_back(RiccatiProducts::Avx2Kernels);
    if (sk::supported(sk::KernelIsa::Avx512))
        paths.push_back(RiccatiProducts::Avx512Kernels);
    for (auto products : paths) {
        HyQNmpcSettings settings;
        settings.riccatiProducts = products;
        const HyQNmpc nmpc(settings);
        const auto mpc = nmpc.makeMpc(nmpc.equilibrium().x);
        const auto* riccati =
            dynamic_cast<const ct::optcon::GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>*>(
                mpc->getSolver().getLQSolver().get());
        ASSERT_NE(riccati, nullptr);
        EXPECT_EQ(riccati->usesSmallMatrixKernels(), products == RiccatiProducts::Auto
                                                         ? sk::available()
                                                         : products != RiccatiProducts::Eigen);
        if (products == RiccatiProducts::Auto && sk::available()) {
            // n = 36: the widest kernels the CPU has.
            EXPECT_EQ(riccati->smallMatrixKernels().isa(), sk::defaultIsa());
        } else if (products == RiccatiProducts::Avx2Kernels) {
            EXPECT_EQ(riccati->smallMatrixKernels().isa(), sk::KernelIsa::Avx2);
        } else if (products == RiccatiProducts::Avx512Kernels) {
            EXPECT_EQ(riccati->smallMatrixKernels().isa(), sk::KernelIsa::Avx512);
        }
    }
}

TEST(HyQNmpc, StandsThroughASidewaysPush) {
    for (auto integrator : {ct::core::EULER, ct::core::RK4}) {  // the MPC's stage model
        HyQNmpcSettings settings;
        settings.integrator = integrator;
        HyQNmpc nmpc(settings);
        HyQScenario scenario;
        scenario.duration = 1.2;
        scenario.pushTime = 0.2;
        scenario.pushVelocity = Eigen::Vector3d(0.0, 0.3, 0.0);  // 26 N s on 86 kg
        scenario.squatEnd = scenario.squatStart;
        HyQClosedLoop loop(nmpc, scenario);
        const auto r = loop.run();
        EXPECT_EQ(r.failures, 0);
        EXPECT_EQ(r.cycles, 240);
        EXPECT_GT(r.maxBaseError, 0.01);  // the push moved it
        EXPECT_LT(r.maxBaseError, 0.05);
        EXPECT_LT(r.finalBaseError, 0.01);
        EXPECT_LT(r.maxTiltRad, 0.05);
        // All four feet stay on the ground at the end, carrying the weight.
        double total = 0.0;
        for (const auto& f : loop.log().back().contactForces) {
            EXPECT_GT(f(2), 100.0);
            total += f(2);
        }
        EXPECT_NEAR(total, HyQ::model().totalMass() * 9.81, 50.0);
        EXPECT_EQ(loop.mpc().timings().numCycles(), 240);
        EXPECT_EQ(loop.mpc().numShiftedWarmStarts(), 239);  // every cycle after the first
    }
}

TEST(HyQNmpc, SquatsAndRises) {
    HyQNmpc nmpc;
    HyQScenario scenario;
    scenario.duration = 1.6;
    scenario.pushTime = -1.0;
    scenario.squatStart = 0.1;
    scenario.squatEnd = 1.0;
    scenario.squatDepth = 0.08;
    HyQClosedLoop loop(nmpc, scenario);
    const auto r = loop.run();
    EXPECT_EQ(r.failures, 0);
    const double stand = nmpc.equilibrium().x(5);
    // The MPC sees the reference steps half a second ahead and moves early: halfway through the
    // squat it is down, at its end on its way up.
    EXPECT_LT(loop.log()[10].x(5), stand - 1e-3);  // t = 0.05 s, before the step at 0.1 s
    const auto& atBottom = loop.log()[100];        // t = 0.5 s
    EXPECT_NEAR(atBottom.referenceHeight, stand - 0.08, 2e-3);
    EXPECT_NEAR(atBottom.x(5), atBottom.referenceHeight, 0.01);
    EXPECT_GT(loop.log()[199].x(5), atBottom.x(5) + 0.01);  // t = 0.995 s
    EXPECT_NEAR(loop.log().back().x(5), stand, 0.01);
    EXPECT_LT(r.maxTiltRad, 0.05);
}

TEST(HyQNmpc, JumpReferenceIsABallisticArcFromTheSquat) {
    HyQNmpc nmpc;
    HyQScenario sc;
    sc.pushTime = -1.0;
    sc.squatStart = 0.2;
    sc.squatEnd = sc.jumpTime = 1.0;
    sc.squatDepth = 0.1;
    sc.jumpHeight = 0.08;
    HyQClosedLoop loop(nmpc, sc);
    const double stand = nmpc.equilibrium().x(5), g = 9.81;
    const double v0 = std::sqrt(2 * g * 0.08), pushoff = 2 * 0.1 / v0, flight = 2 * v0 / g;
    EXPECT_NEAR(loop.referenceAt(0.999).x(5), stand - 0.1, 2e-3);  // the squat (IK) height
    const auto takeoff = loop.referenceAt(1.0 + pushoff);
    EXPECT_NEAR(takeoff.x(5), stand, 1e-9);
    EXPECT_NEAR(takeoff.x(23), v0, 1e-9);
    EXPECT_LT((takeoff.x.segment<12>(6) - nmpc.equilibrium().x.segment<12>(6)).norm(), 1e-9);
    const auto apex = loop.referenceAt(1.0 + pushoff + flight / 2);
    EXPECT_NEAR(apex.x(5), stand + 0.08, 1e-9);
    EXPECT_NEAR(apex.x(23), 0.0, 1e-9);
    EXPECT_EQ(apex.u.norm(), 0.0);
    EXPECT_NEAR(loop.referenceAt(1.0 + 2 * pushoff + flight - 1e-9).x(5), stand - 0.1, 1e-6);
    EXPECT_NEAR(loop.referenceAt(3.0).x(5), stand, 1e-12);
    // The height and vertical speed are continuous where the phases meet (take-off, touchdown;
    // the joint speeds jump there: the legs stop extending in the air); after the landing the
    // reference steps up to the stance, like the squat's end.
    for (const double tb : {1.0 + pushoff, 1.0 + pushoff + flight}) {
        const auto before = loop.referenceAt(tb - 1e-9), after = loop.referenceAt(tb + 1e-9);
        EXPECT_NEAR(before.x(5), after.x(5), 1e-7) << tb;
        EXPECT_NEAR(before.x(23), after.x(23), 1e-7) << tb;
    }
    // The push-off starts from the squat's joints at rest, 10 cm below the stance (the squat
    // equilibrium's own height differs by its springs' compression, under 2 mm).
    const auto squat = loop.referenceAt(1.0 - 1e-9), start = loop.referenceAt(1.0 + 1e-9);
    EXPECT_LT((squat.x.segment<12>(6) - start.x.segment<12>(6)).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_NEAR(squat.x(5), start.x(5), 2e-3);
    EXPECT_NEAR(start.x(23), 0.0, 1e-7);
    // Inside the phases the velocities are the derivatives of the positions (central
    // differences).
    const double h = 1e-6;
    for (double t = 1.0 + 1e-3; t < 1.0 + 2 * pushoff + flight; t += 0.01) {
        const auto a = loop.referenceAt(t - h), b = loop.referenceAt(t + h),
                   m = loop.referenceAt(t);
        EXPECT_NEAR((b.x(5) - a.x(5)) / (2 * h), m.x(23), 1e-5) << t;
        EXPECT_LT(((b.x.segment<12>(6) - a.x.segment<12>(6)) / (2 * h) - m.x.segment<12>(24))
                      .cwiseAbs()
                      .maxCoeff(),
                  1e-5)
            << t;
    }
}

TEST(HyQNmpc, SquatJumps) {
    HyQNmpc nmpc;
    HyQScenario sc;
    sc.duration = 2.0;
    sc.pushTime = -1.0;
    sc.squatStart = 0.1;
    sc.squatEnd = sc.jumpTime = 0.8;
    sc.squatDepth = 0.1;
    sc.jumpHeight = 0.08;  // the reference flies 2 v0 / g = 0.255 s
    HyQClosedLoop loop(nmpc, sc);
    const auto r = loop.run();
    EXPECT_EQ(r.failures, 0);
    EXPECT_GT(r.longestFlight, 0.15);  // all four feet off the ground
    EXPECT_NEAR(r.apexHeight, 0.08, 0.03);
    EXPECT_LT(r.maxBaseError, 0.1);
    EXPECT_LT(r.maxTiltRad, 0.05);
    // Landed and standing again, on all four feet.
    EXPECT_LT(r.finalBaseError, 0.01);
    for (const auto& f : loop.log().back().contactForces)
        EXPECT_GT(f(2), 100.0);
}

TEST(HyQNmpc, RejectsBadInput) {
    HyQNmpcSettings s;
    s.dt = 0.0;
    EXPECT_THROW(s.validate(), ct::Error);
    s = HyQNmpcSettings();
    s.horizon = 0.5013;  // not a whole number of 5 ms stages
    EXPECT_THROW(HyQNmpc{s}, ct::Error);
    s = HyQNmpcSettings();
    s.wTorques = -1.0;
    EXPECT_THROW(HyQNmpc{s}, ct::Error);
    s = HyQNmpcSettings();
    s.nThreads = 0;
    EXPECT_THROW(s.validate(), ct::Error);
    s = HyQNmpcSettings();
    s.integrator = ct::core::ODE45;  // adaptive: not a fixed stage map
    EXPECT_THROW(s.validate(), ct::Error);
    EXPECT_THROW(HyQNmpc::standingEquilibrium(1.5), ct::Error);
    const auto stand = HyQNmpc::standingEquilibrium();
    EXPECT_THROW(HyQNmpc::squatEquilibrium(stand, 0.5), ct::Error);
    EXPECT_THROW(HyQNmpc::equilibrium(Eigen::VectorXd::Zero(11), 0.55), ct::Error);

    HyQNmpc nmpc;
    HyQNmpc::Equilibrium bad{Eigen::VectorXd::Zero(35), Eigen::VectorXd::Zero(12)};
    EXPECT_THROW(nmpc.cost(bad), ct::Error);
    bad.x = stand.x;
    bad.x(3) = std::nan("");
    EXPECT_THROW(nmpc.cost(bad), ct::Error);
    HyQScenario scenario;
    scenario.plantSubsteps = 0;
    EXPECT_THROW(HyQClosedLoop(nmpc, scenario), ct::Error);
    scenario = HyQScenario();
    scenario.duration = -1.0;
    EXPECT_THROW(HyQClosedLoop(nmpc, scenario), ct::Error);
    scenario = HyQScenario();
    scenario.pushVelocity(1) = std::nan("");
    EXPECT_THROW(HyQClosedLoop(nmpc, scenario), ct::Error);
    scenario = HyQScenario();
    scenario.jumpTime = 0.5;  // before the squat starts: there is nothing to jump from
    EXPECT_THROW(HyQClosedLoop(nmpc, scenario), ct::Error);
    scenario.jumpTime = 2.0;
    scenario.jumpHeight = 0.0;
    EXPECT_THROW(HyQClosedLoop(nmpc, scenario), ct::Error);
    EXPECT_THROW(HyQClosedLoop(nmpc, HyQScenario()).mpc(), ct::Error);  // before run()

    // The generated system checks its (run-time) sizes.
    HyQGeneratedSystem<Eigen::Dynamic, Eigen::Dynamic> f;
    Eigen::VectorXd x = stand.x, u = Eigen::VectorXd::Zero(11), dx;
    EXPECT_THROW(f.computeControlledDynamics(x, 0.0, u, dx), ct::Error);
}

TEST(HyQNmpc, DynamicSizeCodeEqualsTheFixedSizeLinearizer) {
    const auto eq = HyQNmpc::standingEquilibrium();
    Eigen::Matrix<double, 36, 1> x = eq.x;
    x(20) = 0.3;
    x(30) = -1.0;
    const Eigen::Matrix<double, 12, 1> u = eq.u;
    HyQLinearizer fixed;
    HyQLinearizerT<Eigen::Dynamic, Eigen::Dynamic> dynamic;
    HyQGeneratedSystem<Eigen::Dynamic, Eigen::Dynamic> system;
    const Eigen::VectorXd xd = x, ud = u;
    Eigen::VectorXd dxd;
    Eigen::Matrix<double, 36, 1> dx;
    fixed.computeControlledDynamics(x, 0.0, u, dx);
    system.computeControlledDynamics(xd, 0.0, ud, dxd);
    EXPECT_EQ((dx - dxd).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(
        (fixed.getDerivativeState(x, u) - dynamic.getDerivativeState(xd, ud)).cwiseAbs().maxCoeff(),
        0.0);
    EXPECT_EQ((fixed.getDerivativeControl(x, u) - dynamic.getDerivativeControl(xd, ud))
                  .cwiseAbs()
                  .maxCoeff(),
              0.0);
    // And the generated f is the templated model's.
    auto hyq = HyQ::system();
    Eigen::Matrix<double, 36, 1> dxT;
    hyq->computeControlledDynamics(x, 0.0, u, dxT);
    EXPECT_LT((dx - dxT).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + dxT.cwiseAbs().maxCoeff()));
}
