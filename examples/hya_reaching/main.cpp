// The HyA arm (6 joints, torque inputs) reaches an end-effector target under NMPC with a
// task-space cost: the end effector's world position against the target (analytic gradient,
// Gauss-Newton Hessian), plus small joint-velocity and torque terms. One GNMS iteration per
// 10 ms cycle over a 0.6 s horizon (with a line search), JIT-generated Jacobians of the URDF model,
// closed against the templated model on a 1 ms RK4 step. The target is the end effector's position
// at another joint configuration, so it is reachable; halfway through the target moves
// (setReference).
//   example_hya_reaching <output dir>
// Writes hya_reaching.csv; exits non-zero unless the end effector ends within 1 cm of the target.
#include <ct/models/HyA.h>
#include <ct/optcon/optcon.h>
#include <ct/rbd/rbd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

using namespace ct;
constexpr int Dyn = Eigen::Dynamic;
using Mpc = optcon::MPC<optcon::NLOptConSolver<Dyn, Dyn>>;
using Policy = core::StateFeedbackController<Dyn, Dyn>;
using TaskTerm = rbd::TermTaskspacePosition<Dyn, Dyn>;

namespace {
Eigen::Vector3d endEffector(const rbd::RigidBodyModel<double>& model, const Eigen::VectorXd& q) {
    rbd::RigidBodyData<double> data(model);
    rbd::forwardKinematics(model, data, q);
    return rbd::framePose(model, data, model.frameId(models::HyA::eeFrame())).translation();
}
}  // namespace

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    try {
        std::filesystem::create_directories(outDir);
        const auto model = models::HyA::model();
        Eigen::VectorXd q0(6), qA(6), qB(6);
        q0 << 0.0, 0.4, -0.8, 0.0, 0.4, 0.0;
        qA << 0.8, 0.1, -0.5, 0.3, -0.3, 0.0;
        qB << 0.1, 0.5, -1.0, 0.1, 0.3, 0.0;
        const Eigen::Vector3d targetA = endEffector(model, qA), targetB = endEffector(model, qB);
        rbd::RigidBodyData<double> data(model);
        const Eigen::VectorXd gravity = rbd::computeGravityTerms(model, data, q0);
        // The torque term is about the torques that hold the arm at the target (from inverse
        // kinematics in an application; here the targets come from joint configurations).
        const Eigen::VectorXd holdA = rbd::computeGravityTerms(model, data, qA);
        const Eigen::VectorXd holdB = rbd::computeGravityTerms(model, data, qB);

        // The model for the MPC: the URDF arm, its Jacobians generated and JIT-compiled.
        auto codegen = std::make_shared<core::ADCodegenLinearizer<12, 6>>(
            models::HyA::system<core::ADCGScalar>());
        codegen->compileJIT("ct_example_hya_reaching");
        const double dt = 0.01, horizon = 0.6;
        const int K = static_cast<int>(std::lround(horizon / dt));
        auto task = std::make_shared<TaskTerm>(model, models::HyA::eeFrame(),
                                               1000.0 * Eigen::Matrix3d::Identity(), targetA, 12, 6,
                                               "end effector");
        auto finalTask = std::make_shared<TaskTerm>(model, models::HyA::eeFrame(),
                                                    10000.0 * Eigen::Matrix3d::Identity(), targetA,
                                                    12, 6, "end effector (final)");
        Eigen::VectorXd qWeights = Eigen::VectorXd::Zero(12);
        qWeights.tail<6>().setConstant(0.5);  // joint velocities
        const Eigen::MatrixXd Qv = qWeights.asDiagonal();
        const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(6, 6) * 1e-2;
        auto cost = std::make_shared<optcon::CostFunctionAnalytical<Dyn, Dyn>>(12, 6);
        cost->addIntermediateTerm(task);
        auto effort = std::make_shared<optcon::TermQuadratic<Dyn, Dyn>>(
            Qv, R, Eigen::VectorXd::Zero(12), holdA, "damping and effort");
        cost->addIntermediateTerm(effort);
        cost->addFinalTerm(finalTask);
        cost->addFinalTerm(std::make_shared<optcon::TermQuadratic<Dyn, Dyn>>(
            10.0 * Qv, Eigen::MatrixXd::Zero(6, 6), Eigen::VectorXd::Zero(12), holdA, "rest"));
        Eigen::VectorXd x0 = Eigen::VectorXd::Zero(12);
        x0.head<6>() = q0;
        optcon::ContinuousOptConProblem<Dyn, Dyn> problem(
            horizon, x0, std::make_shared<core::DynamicSizeSystem<12, 6>>(models::HyA::system()),
            cost, std::make_shared<core::DynamicSizeLinearizer<12, 6>>(codegen));

        optcon::NLOptConSettings solver;
        solver.nlocp_algorithm = optcon::NLOptConSettings::GNMS;
        solver.dt = dt;
        solver.integrator = core::RK4;
        solver.useSensitivityIntegrator = true;
        solver.max_iterations = 1;
        // A moved target makes the first steps large: a line search keeps them safe.
        solver.lineSearchSettings.type = optcon::LineSearchSettings::TYPE::SIMPLE;
        solver.meritFunctionRho = 1.0;
        solver.printSummary = false;
        optcon::mpc_settings settings;
        settings.useExternalTiming_ = true;
        settings.deadlineUs_ = 1e6 * dt;
        Mpc mpc(problem, solver, settings);
        core::StateVectorArray<Dyn> xs(K + 1, x0);
        core::ControlVectorArray<Dyn> us(K, gravity);
        core::FeedbackArray<Dyn, Dyn> Ls(K, Eigen::MatrixXd::Zero(6, 12));
        mpc.setInitialGuess(Policy(xs, us, Ls, dt));

        // The plant: the templated arm on a 1 ms RK4 step.
        auto plant = models::HyA::system();
        Eigen::Matrix<double, 12, 1> x = x0;
        Eigen::VectorXd xd(12), ud(6);
        Eigen::Matrix<double, 6, 1> u;
        Policy policy;
        double tPolicy = 0.0, errorBeforeSwitch = 0.0;
        const double duration = 3.0, tSwitch = 1.5;
        const int cycles = static_cast<int>(std::lround(duration / dt)), substeps = 10;
        std::ofstream csv(outDir + "/hya_reaching.csv");
        csv << "t,ee_x,ee_y,ee_z,target_x,target_y,target_z,error\n";
        Eigen::Vector3d target = targetA;
        auto f = [&](const Eigen::Matrix<double, 12, 1>& y) {
            Eigen::Matrix<double, 12, 1> dy;
            plant->computeControlledDynamics(y, 0.0, u, dy);
            return dy;
        };
        int failures = 0;
        for (int c = 0; c < cycles; ++c) {
            const double t = c * dt;
            if (c == static_cast<int>(std::lround(tSwitch / dt))) {
                errorBeforeSwitch = (endEffector(model, x.head<6>()) - target).norm();
                target = targetB;
                task->setReference(target);
                finalTask->setReference(target);
                effort->setReference(Eigen::VectorXd::Zero(12), holdB);
                mpc.getSolver().changeCostFunction(cost);
            }
            mpc.prepareIteration(t);
            xd = x;
            if (!mpc.finishIteration(xd, t, policy, tPolicy))
                ++failures;
            const double h = dt / substeps;
            for (int i = 0; i < substeps; ++i) {
                xd = x;
                policy.computeControl(xd, t + i * h - tPolicy, ud);
                u = ud;
                const Eigen::Matrix<double, 12, 1> k1 = f(x), k2 = f(x + h / 2 * k1),
                                                   k3 = f(x + h / 2 * k2), k4 = f(x + h * k3);
                x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            }
            const Eigen::Vector3d ee = endEffector(model, x.head<6>());
            csv << t + dt << "," << ee(0) << "," << ee(1) << "," << ee(2) << "," << target(0) << ","
                << target(1) << "," << target(2) << "," << (ee - target).norm() << "\n";
        }
        const double finalError = (endEffector(model, x.head<6>()) - target).norm();
        std::cout << "HyA reaching: " << cycles << " cycles, failures " << failures
                  << "; end-effector error " << errorBeforeSwitch << " m before the target moves ("
                  << (targetB - targetA).norm() << " m), " << finalError << " m at the end\n"
                  << mpc.mpcSummary() << "\nwrote " << outDir << "/hya_reaching.csv\n";
        return (failures == 0 && errorBeforeSwitch < 0.01 && finalError < 0.01) ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "example_hya_reaching: " << e.what() << "\n";
        return 1;
    }
}
