#include <ct/models/HyQ.h>
#include <ct/models/HyQClosedLoop.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace ct {
namespace models {

void HyQScenario::validate() const {
    if (!(duration > 0.0) || !std::isfinite(duration))
        throw ct::Error("HyQScenario: duration must be positive, got " + std::to_string(duration));
    if (plantSubsteps < 1)
        throw ct::Error("HyQScenario: plantSubsteps must be at least 1, got " +
                        std::to_string(plantSubsteps));
    if (!pushVelocity.allFinite() || !std::isfinite(pushTime))
        throw ct::Error("HyQScenario: the push must be finite");
    if (!std::isfinite(squatStart) || !std::isfinite(squatEnd) || !(squatDepth >= 0.0) ||
        squatDepth > 0.2)
        throw ct::Error(
            "HyQScenario: squatDepth must be in [0, 0.2] m and the squat times finite, "
            "got a depth of " +
            std::to_string(squatDepth));
    if (!std::isfinite(jumpTime) || !(jumpHeight > 0.0 && jumpHeight <= 0.3))
        throw ct::Error("HyQScenario: jumpHeight must be in (0, 0.3] m and jumpTime finite, got " +
                        std::to_string(jumpHeight) + " m");
    if (jumpTime >= 0.0 && !(squatStart < jumpTime && jumpTime <= squatEnd && squatDepth > 0.0))
        throw ct::Error(
            "HyQScenario: the jump starts from the squat, so squatStart < jumpTime <= squatEnd "
            "and squatDepth > 0 are needed; got jumpTime " +
            std::to_string(jumpTime) + " s, squat from " + std::to_string(squatStart) + " to " +
            std::to_string(squatEnd) + " s, " + std::to_string(squatDepth) + " m deep");
}

std::string HyQClosedLoop::Result::summaryLine() const {
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << "nmpc: rate_hz_median=" << rateHzMedian
       << " rate_hz_p99=" << rateHzP99 << std::setprecision(4)
       << " max_base_error_m=" << maxBaseError << " missed_deadlines=" << missedDeadlines
       << std::setprecision(3) << " max_torque_violation_nm=" << maxTorqueViolation;
    return os.str();
}

HyQClosedLoop::HyQClosedLoop(const HyQNmpc& nmpc, const HyQScenario& scenario)
    : nmpc_(nmpc), scenario_(scenario) {
    scenario_.validate();
    squat_ = HyQNmpc::squatEquilibrium(nmpc_.equilibrium(), scenario_.squatDepth);
    // Push-off over the squat depth d with a constant acceleration a to the take-off speed v0 of
    // an arc with apex h: v0 = sqrt(2 g h), time 2 d / v0, a = v0^2 / (2 d).
    constexpr double g = 9.81;
    takeoffSpeed_ = std::sqrt(2.0 * g * scenario_.jumpHeight);
    if (scenario_.squatDepth > 0.0) {
        pushoffTime_ = 2.0 * scenario_.squatDepth / takeoffSpeed_;
        pushoffAcceleration_ = takeoffSpeed_ / pushoffTime_;
    }
    flightTime_ = 2.0 * takeoffSpeed_ / g;
}

const HyQNmpc::Mpc& HyQClosedLoop::mpc() const {
    if (!mpc_)
        throw ct::Error("HyQClosedLoop::mpc: call run() first");
    return *mpc_;
}

void HyQClosedLoop::crouch(double depth, double verticalVelocity, double torqueScale,
                           HyQNmpc::Equilibrium& out) const {
    const HyQNmpc::Equilibrium& stand = nmpc_.equilibrium();
    const double d = scenario_.squatDepth, s = depth / d;  // 0 standing, 1 in the squat
    out = stand;
    out.x(5) -= depth;
    out.x.segment<12>(6) += s * (squat_.x.segment<12>(6) - stand.x.segment<12>(6));
    out.x(23) = verticalVelocity;  // level trunk: the body-frame z is the world's
    out.x.segment<12>(24) =
        (-verticalVelocity / d) * (squat_.x.segment<12>(6) - stand.x.segment<12>(6));
    out.u = torqueScale * (stand.u + s * (squat_.u - stand.u));
}

HyQNmpc::Equilibrium HyQClosedLoop::referenceAt(double t) const {
    const HyQScenario& sc = scenario_;
    constexpr double g = 9.81;
    HyQNmpc::Equilibrium ref;
    if (sc.jumpTime >= 0.0 && t >= sc.jumpTime) {
        const double d = sc.squatDepth, v0 = takeoffSpeed_, a = pushoffAcceleration_;
        const double scale = (g + a) / g;  // the legs carry the weight and the acceleration
        double tau = t - sc.jumpTime;
        if (tau < pushoffTime_) {
            crouch(d - 0.5 * a * tau * tau, a * tau, scale, ref);
            return ref;
        }
        tau -= pushoffTime_;
        if (tau < flightTime_) {
            ref = nmpc_.equilibrium();
            ref.x(5) += v0 * tau - 0.5 * g * tau * tau;
            ref.x(23) = v0 - g * tau;
            ref.u.setZero();  // nothing to carry in the air
            return ref;
        }
        tau -= flightTime_;
        if (tau < pushoffTime_) {
            crouch(v0 * tau - 0.5 * a * tau * tau, -v0 + a * tau, scale, ref);
            return ref;
        }
        return nmpc_.equilibrium();
    }
    const bool squatting = sc.squatEnd > sc.squatStart && t >= sc.squatStart && t < sc.squatEnd;
    return squatting ? squat_ : nmpc_.equilibrium();
}

HyQClosedLoop::Result HyQClosedLoop::run() {
    const double dt = nmpc_.settings().dt;
    const int cycles = static_cast<int>(std::lround(scenario_.duration / dt));
    const Eigen::VectorXd x0 = nmpc_.equilibrium().x;
    // The whole scenario's reference, one sample per stage, past the end by a horizon: the MPC
    // scores each stage at its own time, so it sees the squat and the jump coming.
    core::StateVectorArray<Eigen::Dynamic> xs;
    core::ControlVectorArray<Eigen::Dynamic> us;
    const int samples = cycles + nmpc_.numStages() + 2;
    for (int i = 0; i < samples; ++i) {
        const HyQNmpc::Equilibrium r = referenceAt(i * dt);
        xs.push_back(r.x);
        us.push_back(r.u);
    }
    mpc_ = nmpc_.makeMpc(
        x0, nmpc_.trackingCost(core::StateTrajectory<Eigen::Dynamic>(xs, dt, 0.0, core::LIN),
                               core::ControlTrajectory<Eigen::Dynamic>(us, dt, 0.0, core::LIN)));
    mpc_->setInitialGuess(nmpc_.standingGuess());
    auto plant = HyQ::system();

    Eigen::Matrix<double, 36, 1> x = x0;
    Eigen::VectorXd xDyn(36), uDyn(12);
    Eigen::Matrix<double, 12, 1> u;
    HyQNmpc::Policy policy;
    double tPolicy = 0.0;
    bool pushed = false;
    Result result;
    double flight = 0.0;
    const double standingHeight = x0(5);
    log_.clear();
    log_.reserve(static_cast<std::size_t>(cycles));

    auto f = [&](const Eigen::Matrix<double, 36, 1>& y, Eigen::Matrix<double, 36, 1>& dy) {
        plant->computeControlledDynamics(y, 0.0, u, dy);
    };
    Eigen::Matrix<double, 36, 1> k1, k2, k3, k4;
    const Eigen::VectorXd limit = nmpc_.settings().torqueLimits
                                      ? nmpc_.jointTorqueLimits()
                                      : Eigen::VectorXd(HyQ::model().jointEffortLimits());
    for (int c = 0; c < cycles; ++c) {
        const double t = c * dt;
        if (!pushed && scenario_.pushTime >= 0.0 && t >= scenario_.pushTime) {
            const Eigen::Matrix3d R = plant->basePose(x).linear();
            x.segment<3>(21) += R.transpose() * scenario_.pushVelocity;  // v_B, body frame
            pushed = true;
        }
        const HyQNmpc::Equilibrium ref = referenceAt(t);
        const double zRef = ref.x(5);
        const auto t0 = std::chrono::steady_clock::now();
        mpc_->prepareIteration(t);
        xDyn = x;
        if (!mpc_->finishIteration(xDyn, t, policy, tPolicy))
            ++result.failures;
        const double solve =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        Sample s;
        s.t = t;
        s.solveSeconds = solve;
        s.referenceHeight = zRef;
        s.x = x;
        const auto& records = mpc_->getSolver().getIterationRecords();
        const optcon::IterationRecord last =
            records.empty() ? optcon::IterationRecord() : records.back();
        s.rollout = last.timeRollout;
        s.linearization = last.timeLinearization;
        s.lqSolve = last.timeLQSolve;
        s.lineSearch = last.timeLineSearch;
        // The plant over one cycle, under the policy with its feedback.
        const double h = dt / scenario_.plantSubsteps;
        for (int i = 0; i < scenario_.plantSubsteps; ++i) {
            xDyn = x;
            policy.computeControl(xDyn, t + i * h - tPolicy, uDyn);
            result.maxTorque = std::max(result.maxTorque, uDyn.cwiseAbs().maxCoeff());
            result.maxTorqueViolation = std::max(
                result.maxTorqueViolation, (uDyn.cwiseAbs() - limit).cwiseMax(0.0).maxCoeff());
            u = uDyn.cwiseMax(-limit).cwiseMin(limit);  // the actuators saturate
            if (i == 0) {
                s.u = u;
                f(x, k1);
                for (int e = 0; e < 4; ++e)
                    s.contactForces[e] = plant->contactForces()[e];
            } else {
                f(x, k1);
            }
            f(x + h / 2 * k1, k2);
            f(x + h / 2 * k2, k3);
            f(x + h * k3, k4);
            x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        if (!x.allFinite())
            throw ct::Error("HyQClosedLoop: the simulated state is not finite at t = " +
                            std::to_string(t + dt) + " s");
        const Eigen::Vector3d pRef = referenceAt(t + dt).x.segment<3>(3);
        result.maxBaseError = std::max(result.maxBaseError, (x.segment<3>(3) - pRef).norm());
        result.maxTiltRad = std::max(result.maxTiltRad, x.head<2>().cwiseAbs().maxCoeff());
        result.finalBaseError = (x.segment<3>(3) - pRef).norm();
        result.apexHeight = std::max(result.apexHeight, x(5) - standingHeight);
        bool airborne = true;
        for (const Eigen::Vector3d& fc : s.contactForces)
            airborne = airborne && fc.norm() < 1.0;
        flight = airborne ? flight + dt : 0.0;
        result.longestFlight = std::max(result.longestFlight, flight);
        log_.push_back(s);
    }
    const auto& timings = mpc_->timings();
    result.rateHzMedian = 1.0 / timings.percentile(0.5);
    result.rateHzP99 = 1.0 / timings.percentile(0.99);
    result.missedDeadlines = timings.missedDeadlines();
    result.cycles = timings.numCycles();
    result.rolloutMedian = median(&Sample::rollout);
    result.linearizationMedian = median(&Sample::linearization);
    result.lqSolveMedian = median(&Sample::lqSolve);
    result.lineSearchMedian = median(&Sample::lineSearch);
    return result;
}

double HyQClosedLoop::median(double Sample::*field) const {
    if (log_.empty())
        return 0.0;
    std::vector<double> v;
    v.reserve(log_.size());
    for (const Sample& s : log_)
        v.push_back(s.*field);
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

void HyQClosedLoop::writeCsv(const std::string& filename) const {
    std::ofstream out(filename);
    if (!out)
        throw ct::Error("HyQClosedLoop::writeCsv: cannot write '" + filename + "'");
    static const char* legs[4] = {"lf", "lh", "rf", "rh"};
    static const char* joints[3] = {"haa", "hfe", "kfe"};
    out << "t,base_x,base_y,base_z,base_z_ref,roll,pitch,yaw";
    for (const char* leg : legs)
        for (const char* j : joints)
            out << ",q_" << leg << "_" << j;
    for (const char* leg : legs)
        for (const char* j : joints)
            out << ",tau_" << leg << "_" << j;
    for (const char* leg : legs)
        out << ",f_" << leg << "_x,f_" << leg << "_y,f_" << leg << "_z";
    out << ",solve_ms,rollout_ms,linearization_ms,lq_ms,linesearch_ms\n";
    out << std::setprecision(9);
    for (const Sample& s : log_) {
        out << s.t << "," << s.x(3) << "," << s.x(4) << "," << s.x(5) << "," << s.referenceHeight
            << "," << s.x(0) << "," << s.x(1) << "," << s.x(2);
        for (int j = 0; j < 12; ++j)
            out << "," << s.x(6 + j);
        for (int j = 0; j < 12; ++j)
            out << "," << s.u(j);
        for (const auto& fc : s.contactForces)
            out << "," << fc(0) << "," << fc(1) << "," << fc(2);
        out << "," << 1e3 * s.solveSeconds << "," << 1e3 * s.rollout << "," << 1e3 * s.linearization
            << "," << 1e3 * s.lqSolve << "," << 1e3 * s.lineSearch << "\n";
    }
    if (!out)
        throw ct::Error("HyQClosedLoop::writeCsv: writing '" + filename + "' failed");
}

}  // namespace models
}  // namespace ct
