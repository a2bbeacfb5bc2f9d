// Direct multiple shooting of a damped oscillator (x'' + 2 zeta w x' + w^2 x = u, w = 0.5,
// zeta = 0.01) from rest to x = (2, -1) in 5 s with 25 shots and a force limit |u| <= 0.6,
// solved by Ipopt twice: controls held on each shot with the cost at the nodes (the same
// discrete problem GNMS solves, which it also does here for comparison), and controls linear on
// each shot with the cost integrated along the shots. The solvers are the dynamic-size ones
// compiled into libct_optcon, so this file compiles in seconds.
//   example_dms_oscillator <output dir>
// Writes dms_oscillator.csv; exits non-zero unless both DMS solves converge within the limit
// and the held-control one matches GNMS.
#include <ct/core/core.h>
#include <ct/optcon/optcon.h>

#include <cmath>
#include <filesystem>
#include <iostream>

using namespace ct;
constexpr int Dyn = Eigen::Dynamic;
using Problem = optcon::ContinuousOptConProblem<Dyn, Dyn>;

namespace {
constexpr double kW = 0.5, kZeta = 0.01, kT = 5.0, kForceLimit = 0.6;
constexpr int kShots = 25;

Problem oscillator() {
    Eigen::Matrix2d A;
    A << 0, 1, -kW * kW, -2 * kZeta * kW;
    auto lti = std::make_shared<core::LTISystem<2, 1>>(A, Eigen::Vector2d(0, 1));
    Eigen::VectorXd xT(2), u0 = Eigen::VectorXd::Zero(1);
    xT << 2.0, -1.0;
    const Eigen::MatrixXd Q = Eigen::Vector2d(0.1, 0.1).asDiagonal();
    const Eigen::MatrixXd Qf = Eigen::Vector2d(100, 100).asDiagonal();
    auto cost = std::make_shared<optcon::CostFunctionAnalytical<Dyn, Dyn>>(2, 1);
    cost->addIntermediateTerm(std::make_shared<optcon::TermQuadratic<Dyn, Dyn>>(
        Q, Eigen::MatrixXd::Identity(1, 1), xT, u0));
    cost->addFinalTerm(
        std::make_shared<optcon::TermQuadratic<Dyn, Dyn>>(Qf, Eigen::MatrixXd::Zero(1, 1), xT, u0));
    Problem problem(kT, Eigen::VectorXd::Zero(2),
                    std::make_shared<core::DynamicSizeSystem<2, 1>>(
                        std::make_shared<core::SecondOrderSystem>(kW, kZeta)),
                    cost, std::make_shared<core::DynamicSizeLinearizer<2, 1>>(lti));
    auto limit = std::make_shared<optcon::ConstraintContainerAnalytical<Dyn, Dyn>>(2, 1);
    limit->addIntermediateConstraint(
        std::make_shared<optcon::ControlInputConstraint<Dyn, Dyn>>(
            Eigen::VectorXd::Constant(1, -kForceLimit), Eigen::VectorXd::Constant(1, kForceLimit),
            Eigen::VectorXi::Ones(1), 2),
        false);
    problem.setInputBoxConstraints(limit);
    return problem;
}

double largestForce(const core::ControlVectorArray<Dyn>& u) {
    double m = 0.0;
    for (const auto& ui : u)
        m = std::max(m, std::abs(ui(0)));
    return m;
}
}  // namespace

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);
    const Problem problem = oscillator();
    const double h = kT / kShots;

    optcon::DmsSettings settings;
    settings.N_ = kShots;
    settings.dt_sim_ = 0.01;
    settings.integrationType_ = optcon::DmsSettings::RK4;
    settings.solverSettings_.ipoptSettings_.tol_ = 1e-10;
    settings.solverSettings_.ipoptSettings_.printLevel_ = 5;
    settings.solverSettings_.ipoptSettings_.print_frequency_iter_ = 1;
    settings.printSolution_ = true;

    core::StateVectorArray<Dyn> x0(kShots + 1, Eigen::VectorXd::Zero(2));
    core::ControlVectorArray<Dyn> u0(kShots, Eigen::VectorXd::Zero(1));
    core::FeedbackArray<Dyn, Dyn> L0(kShots, Eigen::MatrixXd::Zero(1, 2));
    const core::StateFeedbackController<Dyn, Dyn> guess(x0, u0, L0, h);

    std::cout << "== DMS, controls held on each shot, cost at the nodes\n";
    optcon::DmsSolver<Dyn, Dyn> held(problem, settings);
    held.setInitialGuess(guess);
    const bool heldOk = held.solve();

    std::cout << "\n== DMS, controls linear on each shot, cost integrated along the shots\n";
    settings.splineType_ = optcon::DmsSettings::PIECEWISE_LINEAR;
    settings.costEvaluationType_ = optcon::DmsSettings::FULL;
    settings.solverSettings_.ipoptSettings_.printLevel_ = 0;
    optcon::DmsSolver<Dyn, Dyn> linear(problem, settings);
    linear.setInitialGuess(guess);
    const bool linearOk = linear.solve();

    // GNMS with the interior-point LQ solver on the held-control problem's grid.
    optcon::NLOptConSettings gs;
    gs.nlocp_algorithm = optcon::NLOptConSettings::GNMS;
    gs.dt = h;
    gs.K_sim = int(std::lround(h / 0.01));
    gs.integrator = core::RK4;
    gs.useSensitivityIntegrator = true;
    gs.epsilon = 0.0;
    gs.max_iterations = 50;
    gs.min_cost_improvement = 1e-12;
    gs.maxConstraintViolation = 1e-9;
    optcon::NLOptConSolver<Dyn, Dyn> gnms(problem, gs);
    gnms.setInitialGuess(guess);
    const bool gnmsOk = gnms.solve();

    core::TimeArray grid(h, static_cast<std::size_t>(kShots) + 1);
    core::TrajectoryCsvWriter csv(grid);
    csv.add("held", held.getStates(), {"held_position", "held_velocity"});
    auto heldForce = held.getControlTrajectory();
    heldForce.setExtrapolation(true);
    csv.addSampled("held", heldForce, {"held_force"});
    csv.add("linear", linear.getStates(), {"linear_position", "linear_velocity"});
    auto linearForce = linear.getControlTrajectory();
    csv.addSampled("linear", linearForce, {"linear_force"});
    const std::string path = outDir + "/dms_oscillator.csv";
    csv.write(path);

    const double heldPeak = largestForce(held.getControls());
    const double linearPeak = largestForce(linear.getControls());
    std::cout << "\nheld controls:   cost " << held.getCost() << ", final state ("
              << held.getStates().back().transpose() << "), largest force " << heldPeak << ", "
              << held.getIterationCount() << " Ipopt iterations\n"
              << "linear controls: cost " << linear.getCost() << ", final state ("
              << linear.getStates().back().transpose() << "), largest force " << linearPeak << ", "
              << linear.getIterationCount() << " Ipopt iterations\n"
              << "GNMS (same grid as held): cost " << gnms.getCost() << ", difference to DMS "
              << std::abs(gnms.getCost() - held.getCost()) << "\nwrote " << path << "\n";
    const bool agree = gnmsOk && std::abs(gnms.getCost() - held.getCost()) < 1e-5;
    const bool withinLimit = heldPeak <= kForceLimit + 1e-6 && linearPeak <= kForceLimit + 1e-6;
    return (heldOk && linearOk && agree && withinLimit) ? 0 : 1;
}
