#include <ct/models/HyQ.h>
#include <ct/models/HyQFrictionCone.h>
#include <ct/models/HyQGenerated.h>
#include <ct/models/HyQNmpc.h>
#include <ct/optcon/constraint/term/ControlInputConstraint.h>
#include <ct/optcon/constraint/term/StateConstraint.h>
#include <ct/optcon/costfunction/term/TermQuadTracking.h>
#include <ct/optcon/costfunction/term/TermQuadratic.h>
#include <ct/rbd/algorithm/Kinematics.h>

#include <Eigen/QR>
#include <cmath>
#include <sstream>

namespace ct {
namespace models {

namespace {
void requirePositive(double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value))
        throw ct::Error(std::string("HyQNmpcSettings: ") + name +
                        " must be positive and finite, got " + std::to_string(value));
}
}  // namespace

void HyQNmpcSettings::validate() const {
    requirePositive(horizon, "horizon");
    requirePositive(dt, "dt");
    requirePositive(wOrientation, "wOrientation");
    requirePositive(wPosition, "wPosition");
    requirePositive(wJoints, "wJoints");
    requirePositive(wAngularVelocity, "wAngularVelocity");
    requirePositive(wLinearVelocity, "wLinearVelocity");
    requirePositive(wJointVelocities, "wJointVelocities");
    requirePositive(wTorques, "wTorques");
    requirePositive(finalWeightFactor, "finalWeightFactor");
    if (integrator != core::EULER && integrator != core::RK4)
        throw ct::Error("HyQNmpcSettings: the integrator must be EULER or RK4, got " +
                        core::toString(integrator));
    if (nThreads < 1)
        throw ct::Error("HyQNmpcSettings: nThreads must be at least 1, got " +
                        std::to_string(nThreads));
    if (!(torqueLimit >= 0.0) || !std::isfinite(torqueLimit))
        throw ct::Error(
            "HyQNmpcSettings: torqueLimit must be >= 0 (0: the URDF's) and finite, got " +
            std::to_string(torqueLimit));
    requirePositive(frictionCoefficient, "frictionCoefficient");
    if (!(frictionConeLinearPenalty >= 0.0 && frictionConeQuadraticPenalty >= 0.0) ||
        !std::isfinite(frictionConeLinearPenalty) || !std::isfinite(frictionConeQuadraticPenalty) ||
        frictionConeLinearPenalty + frictionConeQuadraticPenalty == 0.0)
        throw ct::Error(
            "HyQNmpcSettings: the friction cone's penalties must be finite, >= 0 and not both 0 "
            "(the cone is soft), got " +
            std::to_string(frictionConeLinearPenalty) + " and " +
            std::to_string(frictionConeQuadraticPenalty));
    if (ipmIterations < 1)
        throw ct::Error("HyQNmpcSettings: ipmIterations must be at least 1, got " +
                        std::to_string(ipmIterations));
    const double stages = horizon / dt;
    if (std::abs(stages - std::round(stages)) > 1e-9 * stages || std::round(stages) < 1)
        throw ct::Error("HyQNmpcSettings: horizon / dt must be a positive integer, got " +
                        std::to_string(stages));
}

HyQNmpc::Equilibrium HyQNmpc::standingEquilibrium(double heightGuess) {
    return equilibrium(HyQ::standingJoints(), heightGuess);
}

HyQNmpc::Equilibrium HyQNmpc::equilibrium(const Eigen::VectorXd& joints, double heightGuess) {
    if (!(heightGuess > 0.3 && heightGuess < 0.7))
        throw ct::Error("HyQNmpc::equilibrium: heightGuess must be in (0.3, 0.7) m, got " +
                        std::to_string(heightGuess));
    core::checkSize(joints, 12, "HyQNmpc::equilibrium", "joints");
    core::checkFinite(joints, "HyQNmpc::equilibrium", "joints");
    HyQLinearizer f;
    Eigen::Matrix<double, 36, 1> x = HyQ::standingState(heightGuess), dx;
    x.segment<12>(6) = joints;
    Eigen::Matrix<double, 12, 1> u = Eigen::Matrix<double, 12, 1>::Zero();
    // Unknowns: roll, pitch, height and the torques; residual: the 18 accelerations. At rest the
    // contact forces are vertical, so the horizontal and yaw accelerations vanish on their own and
    // the 15 unknowns meet 15 non-trivial equations.
    const int free[3] = {0, 1, 5};
    Eigen::Matrix<double, 18, 15> J;
    Eigen::Matrix<double, 36, 36> A;
    Eigen::Matrix<double, 36, 12> B;
    double residual = 0.0;
    for (int it = 0; it < 50; ++it) {
        f.computeControlledDynamics(x, 0.0, u, dx);
        residual = dx.tail<18>().cwiseAbs().maxCoeff();
        if (residual < 1e-9)
            return {Eigen::VectorXd(x), Eigen::VectorXd(u)};
        f.getDerivatives(A, B, x, u);  // one Jacobian evaluation for both
        for (int j = 0; j < 3; ++j)
            J.col(j) = A.block<18, 1>(18, free[j]);
        J.rightCols<12>() = B.bottomRows<18>();
        const Eigen::Matrix<double, 15, 1> step = J.colPivHouseholderQr().solve(-dx.tail<18>());
        for (int j = 0; j < 3; ++j)
            x(free[j]) += step(j);
        u += step.tail<12>();
    }
    std::ostringstream os;
    os << "HyQNmpc::equilibrium: no equilibrium found from a height of " << heightGuess
       << " m (largest acceleration left " << residual << ")";
    throw ct::Error(os.str());
}

HyQNmpc::Equilibrium HyQNmpc::squatEquilibrium(const Equilibrium& stance, double depth) {
    if (!(depth >= 0.0 && depth <= 0.2))
        throw ct::Error("HyQNmpc::squatEquilibrium: depth must be in [0, 0.2] m, got " +
                        std::to_string(depth));
    core::checkSize(stance.x, 36, "HyQNmpc::squatEquilibrium", "stance state");
    const rbd::RigidBodyModel<double> model = HyQ::model();
    rbd::RigidBodyData<double> data(model);
    std::vector<int> feet;
    for (const char* name : HyQ::footFrames())
        feet.push_back(model.frameId(name));
    // The feet where they stand, and the trunk lowered (same orientation).
    Eigen::VectorXd q = stance.x.segment<12>(6);
    Eigen::Isometry3d base = HyQ::system()->basePose(Eigen::Matrix<double, 36, 1>(stance.x));
    rbd::forwardKinematics(model, data, base, q);
    std::vector<Eigen::Vector3d> targets;
    for (int id : feet)
        targets.push_back(rbd::framePose(model, data, id).translation());
    base.translation().z() -= depth;
    Eigen::Matrix<double, 12, 12> J;
    Eigen::Matrix<double, 12, 1> e;
    bool converged = false;
    for (int it = 0; it < 50 && !converged && q.allFinite(); ++it) {
        for (std::size_t i = 0; i < feet.size(); ++i) {
            const int r = 3 * static_cast<int>(i);
            const Eigen::MatrixXd& Jf = rbd::frameJacobian(model, data, base, q, feet[i]);
            J.middleRows<3>(r) = Jf.block(3, 6, 3, 12);
            e.segment<3>(r) = targets[i] - rbd::framePose(model, data, feet[i]).translation();
        }
        converged = e.cwiseAbs().maxCoeff() < 1e-12;
        if (!converged)
            q += J.colPivHouseholderQr().solve(e);
    }
    if (!converged)
        throw ct::Error("HyQNmpc::squatEquilibrium: the feet cannot stay put " +
                        std::to_string(depth) + " m lower (inverse kinematics failed)");
    return equilibrium(q, stance.x(5) - depth);
}

HyQNmpc::HyQNmpc(const HyQNmpcSettings& settings)
    : settings_(settings), equilibrium_(standingEquilibrium()) {
    settings_.validate();
    K_ = static_cast<int>(std::lround(settings_.horizon / settings_.dt));
}

void HyQNmpc::weights(Eigen::MatrixXd& Q, Eigen::MatrixXd& R) const {
    const HyQNmpcSettings& s = settings_;
    Eigen::VectorXd q(36);
    q << Eigen::VectorXd::Constant(3, s.wOrientation), Eigen::VectorXd::Constant(3, s.wPosition),
        Eigen::VectorXd::Constant(12, s.wJoints), Eigen::VectorXd::Constant(3, s.wAngularVelocity),
        Eigen::VectorXd::Constant(3, s.wLinearVelocity),
        Eigen::VectorXd::Constant(12, s.wJointVelocities);
    Q = q.asDiagonal();
    R = Eigen::VectorXd::Constant(12, s.wTorques).asDiagonal();
}

std::shared_ptr<HyQNmpc::Cost> HyQNmpc::cost(const Equilibrium& reference) const {
    const Eigen::VectorXd& xRef = reference.x;
    core::checkSize(xRef, 36, "HyQNmpc::cost", "reference state");
    core::checkFinite(xRef, "HyQNmpc::cost", "reference state");
    core::checkSize(reference.u, 12, "HyQNmpc::cost", "reference torques");
    core::checkFinite(reference.u, "HyQNmpc::cost", "reference torques");
    Eigen::MatrixXd Q, R;
    weights(Q, R);
    auto cost = std::make_shared<Cost>(36, 12);
    using Term = optcon::TermQuadratic<Dyn, Dyn>;
    cost->addIntermediateTerm(std::make_shared<Term>(Q, R, xRef, reference.u, "tracking"));
    cost->addFinalTerm(std::make_shared<Term>(settings_.finalWeightFactor * Q,
                                              Eigen::MatrixXd::Zero(12, 12), xRef, reference.u,
                                              "final"));
    return cost;
}

std::shared_ptr<HyQNmpc::Cost> HyQNmpc::trackingCost(
    const core::StateTrajectory<Dyn>& xRef, const core::ControlTrajectory<Dyn>& uRef) const {
    Eigen::MatrixXd Q, R;
    weights(Q, R);
    auto cost = std::make_shared<Cost>(36, 12);
    using Term = optcon::TermQuadTracking<Dyn, Dyn>;  // checks sizes and finiteness
    cost->addIntermediateTerm(std::make_shared<Term>(Q, R, xRef, uRef, "tracking"));
    cost->addFinalTerm(std::make_shared<Term>(settings_.finalWeightFactor * Q,
                                              Eigen::MatrixXd::Zero(12, 12), xRef, uRef, "final"));
    return cost;
}

HyQNmpc::Problem HyQNmpc::problem(const Eigen::VectorXd& x0) const {
    return problem(x0, cost(equilibrium_));
}

HyQNmpc::Problem HyQNmpc::problem(const Eigen::VectorXd& x0,
                                  const std::shared_ptr<Cost>& cost) const {
    if (!cost)
        throw ct::Error("HyQNmpc::problem: the cost is null");
    Problem p(settings_.horizon, x0, std::make_shared<HyQGeneratedSystem<Dyn, Dyn>>(), cost,
              std::make_shared<HyQLinearizerT<Dyn, Dyn>>());
    p.setInputBoxConstraints(inputBoxConstraints());
    p.setStateBoxConstraints(stateBoxConstraints());
    if (const auto general = generalConstraints()) {
        p.setGeneralConstraints(general);
        const int rows = HyQFrictionCone::kRows;
        p.setSoftGeneralConstraints(
            Eigen::VectorXd::Constant(rows, settings_.frictionConeQuadraticPenalty),
            Eigen::VectorXd::Constant(rows, settings_.frictionConeLinearPenalty),
            Eigen::VectorXd(0), Eigen::VectorXd(0));
    }
    return p;
}

bool HyQNmpc::constrained() const {
    return settings_.torqueLimits || settings_.jointLimits || settings_.frictionCone;
}

Eigen::VectorXd HyQNmpc::jointTorqueLimits() const {
    if (settings_.torqueLimit > 0.0)
        return Eigen::VectorXd::Constant(12, settings_.torqueLimit);
    const Eigen::VectorXd effort = HyQ::model().jointEffortLimits();
    if (!effort.allFinite())
        throw ct::Error("HyQNmpc: the URDF gives no effort limit for some joint; set torqueLimit");
    return effort;
}

void HyQNmpc::jointPositionLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
    const rbd::RigidBodyModel<double> model = HyQ::model();
    lower = model.jointLowerLimits();
    upper = model.jointUpperLimits();
}

std::shared_ptr<HyQNmpc::Constraints> HyQNmpc::inputBoxConstraints() const {
    if (!settings_.torqueLimits)
        return nullptr;
    const Eigen::VectorXd limit = jointTorqueLimits();
    auto c = std::make_shared<Constraints>(36, 12);
    c->addIntermediateConstraint(std::make_shared<optcon::ControlInputConstraint<Dyn, Dyn>>(
                                     -limit, limit, Eigen::VectorXi::Ones(12), 36),
                                 false);
    return c;
}

std::shared_ptr<HyQNmpc::Constraints> HyQNmpc::stateBoxConstraints() const {
    if (!settings_.jointLimits)
        return nullptr;
    Eigen::VectorXd lower, upper;
    jointPositionLimits(lower, upper);
    Eigen::VectorXi joints = Eigen::VectorXi::Zero(36);
    joints.segment<12>(6).setOnes();  // the joint angles are states 6 - 17
    auto c = std::make_shared<Constraints>(36, 12);
    auto term = std::make_shared<optcon::StateConstraint<Dyn, Dyn>>(lower, upper, joints, 12);
    c->addIntermediateConstraint(term, false);
    c->addTerminalConstraint(std::shared_ptr<optcon::StateConstraint<Dyn, Dyn>>(term->clone()),
                             false);
    return c;
}

std::shared_ptr<HyQNmpc::Constraints> HyQNmpc::generalConstraints() const {
    if (!settings_.frictionCone)
        return nullptr;
    auto c = std::make_shared<Constraints>(36, 12);
    c->addIntermediateConstraint(std::make_shared<HyQFrictionCone>(settings_.frictionCoefficient),
                                 false);
    return c;
}

optcon::NLOptConSettings HyQNmpc::solverSettings() const {
    optcon::NLOptConSettings s;
    s.nlocp_algorithm = optcon::NLOptConSettings::GNMS;
    s.integrator = settings_.integrator;
    s.discretization = settings_.discretization;
    s.useSensitivityIntegrator = settings_.useSensitivityIntegrator;
    s.dt = settings_.dt;
    s.K_sim = 1;
    s.K_shot = 1;
    s.max_iterations = 1;
    // R > 0 keeps R + B'SB positive definite: no regularisation is needed, and the eigenvalue
    // floor (an eigendecomposition per stage) is skipped.
    s.epsilon = 0.0;
    s.fixedHessianCorrection = true;
    s.nThreads = settings_.nThreads;
    s.pipelineBackwardPass = settings_.pipelineBackwardPass;
    s.lineSearchSettings.type = settings_.lineSearch ? optcon::LineSearchSettings::TYPE::SIMPLE
                                                     : optcon::LineSearchSettings::TYPE::NONE;
    s.printSummary = false;
    if (constrained()) {
        s.lqocp_solver = optcon::NLOptConSettings::IPM_SOLVER;
        s.lqoc_solver_settings.num_lqoc_iterations = settings_.ipmIterations;
        s.lqoc_solver_settings.ipm.resolveForNewInitialState =
            settings_.ipmResolveForNewInitialState;
    }
    return s;
}

optcon::mpc_settings HyQNmpc::mpcSettings() const {
    optcon::mpc_settings s;
    s.mpc_mode = optcon::CONSTANT_RECEDING_HORIZON;
    s.useExternalTiming_ = true;
    s.maxIterationsPerCycle_ = 1;
    s.deadlineUs_ = 1e6 * settings_.dt;
    return s;
}

std::unique_ptr<HyQNmpc::Mpc> HyQNmpc::makeMpc(const Eigen::VectorXd& x0) const {
    return makeMpc(x0, cost(equilibrium_));
}

std::unique_ptr<HyQNmpc::Mpc> HyQNmpc::makeMpc(const Eigen::VectorXd& x0,
                                               const std::shared_ptr<Cost>& cost) const {
    auto mpc = std::make_unique<Mpc>(problem(x0, cost), solverSettings(), mpcSettings());
    if (settings_.riccatiProducts != optcon::RiccatiProducts::Auto && constrained()) {
        optcon::RiccatiIPMSettings ipm = solverSettings().lqoc_solver_settings.ipmSettings();
        ipm.warmStart = true;
        auto solver = std::make_shared<optcon::RiccatiIPMSolver<Dyn, Dyn>>(ipm);
        solver->setMatrixProducts(settings_.riccatiProducts);
        mpc->getSolver().setLQSolver(solver);
    } else if (settings_.riccatiProducts != optcon::RiccatiProducts::Auto) {
        auto riccati = std::make_shared<optcon::GNRiccatiSolver<Dyn, Dyn>>();
        riccati->setMatrixProducts(settings_.riccatiProducts);
        mpc->getSolver().setLQSolver(riccati);
    }
    return mpc;
}

HyQNmpc::Policy HyQNmpc::standingGuess() const {
    core::StateVectorArray<Dyn> x(static_cast<std::size_t>(K_ + 1), equilibrium_.x);
    core::ControlVectorArray<Dyn> u(static_cast<std::size_t>(K_), equilibrium_.u);
    core::FeedbackArray<Dyn, Dyn> L(static_cast<std::size_t>(K_), Eigen::MatrixXd::Zero(12, 36));
    return Policy(x, u, L, settings_.dt);
}

}  // namespace models
}  // namespace ct
