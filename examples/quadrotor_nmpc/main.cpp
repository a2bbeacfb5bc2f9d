// Point-to-point NMPC of a quadrotor closed in the ControlSimulator: the plant flies in a
// simulation thread (RK4, 1 ms) while the control thread runs one GNMS iteration per 20 ms cycle
// (real-time iteration, 1 s horizon, generated Jacobians) with delay compensation, from rest at
// the origin to p = (1, 0.5, 0.3). A gust the controller does not know about (a 1.5 N sideways
// force from 1.5 s to 1.8 s) pushes it off; it comes back. The solver and MPC are the
// dynamic-size ones compiled into libct_optcon (DynamicSizeSystem wraps the fixed-size model),
// so this file compiles in seconds.
//   example_quadrotor_nmpc <output dir>
// Writes quadrotor_nmpc.csv; exits non-zero unless the quadrotor ends within 3 cm of the target.
#include <ct/core/core.h>
#include <ct/models/Quadrotor.h>
#include <ct/optcon/optcon.h>

#include <cmath>
#include <filesystem>
#include <iostream>

using namespace ct;
constexpr int Dyn = Eigen::Dynamic;
using Mpc = optcon::MPC<optcon::NLOptConSolver<Dyn, Dyn>>;
using Policy = core::StateFeedbackController<Dyn, Dyn>;

namespace {
const Eigen::Vector3d kTarget(1.0, 0.5, 0.3);
constexpr double kGustStart = 1.5, kGustEnd = 1.8, kGustAcceleration = 3.0;  // 1.5 N / 0.5 kg
// The rotors' thrust range, as multiples of the hover thrust: the MPC plans within it (a hard
// input bound, solved by the interior point), the plant's actuators saturate at it.
constexpr double kThrustMin = 0.6, kThrustMax = 1.25;

//! The plant: the quadrotor and a gust along y that the controller's model does not have.
class GustyQuadrotor : public models::Quadrotor {
public:
    GustyQuadrotor* clone() const override { return new GustyQuadrotor(*this); }
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        models::Quadrotor::computeControlledDynamics(x, t, u, dx);
        if (t >= kGustStart && t < kGustEnd)
            dx(7) += kGustAcceleration;
    }
};

//! The MPC's policy (time axis from t_policy, dynamic size) as the plant's controller.
//! The thrust saturates at the rotors' range (the feedback part of the policy may ask for more).
class MpcPolicyController : public core::Controller<12, 4> {
public:
    MpcPolicyController(const Policy& policy, double tPolicy, std::shared_ptr<int> saturated)
        : policy_(policy), t0_(tPolicy), x_(12), u_(4), saturated_(std::move(saturated)) {}
    MpcPolicyController* clone() const override { return new MpcPolicyController(*this); }
    void computeControl(const StateVectorT& x, const double& t, ControlVectorT& u) override {
        x_ = x;
        policy_.computeControl(x_, t - t0_, u_);
        u = u_;
        const double hover = models::Quadrotor::hoverThrust();
        const double thrust = std::min(std::max(u(0), kThrustMin * hover), kThrustMax * hover);
        if (thrust != u(0))
            ++*saturated_;
        u(0) = thrust;
    }

private:
    Policy policy_;
    double t0_;
    Eigen::VectorXd x_, u_;
    std::shared_ptr<int> saturated_;
};

//! Every control cycle: prepare (warm start, linearise, backward pass), then the feedback from
//! the measured state, and hand the new policy to the plant.
class NmpcSimulator : public core::ControlSimulator<12, 4> {
public:
    NmpcSimulator(Mpc& mpc, std::shared_ptr<core::ControlledSystem<12, 4>> plant)
        : core::ControlSimulator<12, 4>(1e-3, 0.02, core::StateVector<12>::Zero(), plant),
          mpc_(mpc) {}
    ~NmpcSimulator() override { stop(); }
    int failures() const { return failures_; }
    //! The largest thrust any policy planned (its feed-forward), and the saturated plant calls.
    double largestPlannedThrust() const { return largestPlanned_; }
    int saturatedCalls() const { return *saturated_; }

protected:
    void prepareControllerIteration(const StateVectorT& /*x*/, double t) override {
        mpc_.prepareIteration(t);
    }
    void finishControllerIteration(const StateVectorT& x, double t) override {
        x_ = x;
        if (!mpc_.finishIteration(x_, t, policy_, tPolicy_))
            ++failures_;
        for (const auto& u : policy_.uff())
            largestPlanned_ = std::max(largestPlanned_, u(0));
        setController(std::make_shared<MpcPolicyController>(policy_, tPolicy_, saturated_));
    }

private:
    Mpc& mpc_;
    Eigen::VectorXd x_ = Eigen::VectorXd::Zero(12);
    Policy policy_;
    double tPolicy_ = 0.0;
    int failures_ = 0;
    double largestPlanned_ = 0.0;
    std::shared_ptr<int> saturated_ = std::make_shared<int>(0);
};

optcon::ContinuousOptConProblem<Dyn, Dyn> quadrotorProblem(double horizon) {
    auto codegen = std::make_shared<core::ADCodegenLinearizer<12, 4>>(
        std::make_shared<models::QuadrotorT<core::ADCGScalar>>());
    codegen->compileJIT("ct_example_quadrotor_nmpc");
    Eigen::VectorXd q(12);
    q << 10, 10, 10, 1, 1, 1, 1, 1, 1, 0.1, 0.1, 0.1;
    const Eigen::MatrixXd Q = (0.1 * q).asDiagonal(), Qf = (10.0 * q).asDiagonal();
    const Eigen::MatrixXd R = Eigen::Vector4d(0.1, 10, 10, 10).asDiagonal();
    Eigen::VectorXd xT = Eigen::VectorXd::Zero(12);
    xT.head<3>() = kTarget;
    const Eigen::VectorXd uHover = Eigen::Vector4d(models::Quadrotor::hoverThrust(), 0, 0, 0);
    auto cost = std::make_shared<optcon::CostFunctionAnalytical<Dyn, Dyn>>(12, 4);
    using Term = optcon::TermQuadratic<Dyn, Dyn>;
    cost->addIntermediateTerm(std::make_shared<Term>(Q, R, xT, uHover, "tracking"));
    cost->addFinalTerm(
        std::make_shared<Term>(Qf, Eigen::MatrixXd::Zero(4, 4), xT, uHover, "final"));
    optcon::ContinuousOptConProblem<Dyn, Dyn> problem(
        horizon, Eigen::VectorXd::Zero(12),
        std::make_shared<core::DynamicSizeSystem<12, 4>>(std::make_shared<models::Quadrotor>()),
        cost, std::make_shared<core::DynamicSizeLinearizer<12, 4>>(codegen));
    // Thrust limits on the first input only (the sparsity vector selects it).
    const double hover = models::Quadrotor::hoverThrust();
    auto thrust = std::make_shared<optcon::ConstraintContainerAnalytical<Dyn, Dyn>>(12, 4);
    thrust->addIntermediateConstraint(
        std::make_shared<optcon::ControlInputConstraint<Dyn, Dyn>>(
            Eigen::VectorXd::Constant(1, kThrustMin * hover),
            Eigen::VectorXd::Constant(1, kThrustMax * hover), Eigen::Vector4i(1, 0, 0, 0), 12),
        false);
    problem.setInputBoxConstraints(thrust);
    return problem;
}
}  // namespace

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    try {
        std::filesystem::create_directories(outDir);
        const double dt = 0.02, horizon = 1.0;
        const int K = static_cast<int>(std::lround(horizon / dt));
        optcon::NLOptConSettings solver;
        solver.nlocp_algorithm = optcon::NLOptConSettings::GNMS;
        solver.dt = dt;
        solver.integrator = core::RK4;
        solver.useSensitivityIntegrator = true;
        solver.max_iterations = 1;
        solver.lineSearchSettings.type = optcon::LineSearchSettings::TYPE::NONE;
        solver.printSummary = false;
        optcon::mpc_settings settings;
        settings.mpc_mode = optcon::CONSTANT_RECEDING_HORIZON;
        settings.useExternalTiming_ = true;  // the simulator's clock
        settings.stateForwardIntegration_ = true;
        settings.fixedDelayUs_ = 1000;  // the policy reaches the plant about 1 ms after the state
        settings.deadlineUs_ = 20000.0;
        Mpc mpc(quadrotorProblem(horizon), solver, settings);
        core::StateVectorArray<Dyn> x(K + 1, Eigen::VectorXd::Zero(12));
        core::ControlVectorArray<Dyn> u(K,
                                        Eigen::Vector4d(models::Quadrotor::hoverThrust(), 0, 0, 0));
        core::FeedbackArray<Dyn, Dyn> L(K, Eigen::MatrixXd::Zero(4, 12));
        mpc.setInitialGuess(Policy(x, u, L, dt));

        NmpcSimulator sim(mpc, std::make_shared<GustyQuadrotor>());
        sim.simulate(4.0);
        sim.finish();

        const auto& xs = sim.getStateTrajectory();
        core::TrajectoryCsvWriter csv(sim.getTimeTrajectory());
        csv.add("quadrotor", xs,
                {"x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "wx", "wy", "wz"});
        csv.write(outDir + "/quadrotor_nmpc.csv");
        double errorBeforeGust = 0.0, worstAfterGust = 0.0;
        const auto& ts = sim.getTimeTrajectory();
        for (std::size_t i = 0; i < ts.size(); ++i) {
            const double e = (xs[i].head<3>() - kTarget).norm();
            if (ts[i] <= kGustStart)
                errorBeforeGust = e;
            else
                worstAfterGust = std::max(worstAfterGust, e);
        }
        const double finalError = (sim.getState().head<3>() - kTarget).norm();
        std::cout << "quadrotor NMPC in the ControlSimulator: " << sim.numControlIterations()
                  << " control cycles, " << sim.numControllerUpdates()
                  << " policies applied, failures " << sim.failures() << "\n"
                  << "distance to the target: " << errorBeforeGust << " m before the gust, "
                  << worstAfterGust << " m at worst after it, " << finalError << " m at the end\n"
                  << "thrust: planned at most " << sim.largestPlannedThrust() << " N (limit "
                  << kThrustMax * models::Quadrotor::hoverThrust() << " N), the plant saturated "
                  << sim.saturatedCalls() << " times\n"
                  << mpc.mpcSummary() << "\nwrote " << outDir << "/quadrotor_nmpc.csv\n";
        const bool ok =
            sim.failures() == 0 && errorBeforeGust < 0.05 && finalError < 0.03 &&
            worstAfterGust > errorBeforeGust &&
            sim.largestPlannedThrust() <= kThrustMax * models::Quadrotor::hoverThrust() + 1e-6;
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "example_quadrotor_nmpc: " << e.what() << "\n";
        return 1;
    }
}
