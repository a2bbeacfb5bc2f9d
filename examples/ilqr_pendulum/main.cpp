// iLQR swing-up of a damped pendulum (theta = 0 hanging down, pi upright) in 2.5 s, dt = 0.02 s,
// RK4, exact integrator sensitivities. Prints the iteration table and writes
// <outdir>/ilqr_pendulum.csv (angle, rate, torque).
#include <ct/core/core.h>
#include <ct/optcon/optcon.h>

#include <filesystem>
#include <iostream>

using namespace ct::core;
using namespace ct::optcon;

namespace {
// theta'' = -g/l sin(theta) - d theta' + u / (m l^2), written once for every scalar.
template <typename SCALAR>
class Pendulum : public ControlledSystem<2, 1, SCALAR> {
public:
    using Base = ControlledSystem<2, 1, SCALAR>;
    Pendulum* clone() const override { return new Pendulum(*this); }
    void computeControlledDynamics(const typename Base::StateVectorT& x, const SCALAR&,
                                   const typename Base::ControlVectorT& u,
                                   typename Base::StateVectorT& dx) override {
        using std::sin;
        dx(0) = x(1);
        dx(1) = SCALAR(-9.81) * sin(x(0)) - SCALAR(0.1) * x(1) + u(0);
    }
};
}  // namespace

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);
    const double tf = 2.5, dt = 0.02;
    const int K = static_cast<int>(std::lround(tf / dt));

    auto cost = std::make_shared<CostFunctionAnalytical<2, 1>>();
    const Eigen::Vector2d upright(M_PI, 0.0);
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<2, 1>>(
        Eigen::Vector2d(0.5, 0.05).asDiagonal(), Eigen::Matrix<double, 1, 1>::Constant(0.02),
        upright, Eigen::Matrix<double, 1, 1>::Zero()));
    cost->addFinalTerm(std::make_shared<TermQuadratic<2, 1>>(
        Eigen::Vector2d(200.0, 20.0).asDiagonal(), Eigen::Matrix<double, 1, 1>::Zero(), upright,
        Eigen::Matrix<double, 1, 1>::Zero()));
    auto linearizer =
        std::make_shared<AutoDiffLinearizer<2, 1>>(std::make_shared<Pendulum<ADScalar>>());
    ContinuousOptConProblem<2, 1> problem(tf, Eigen::Vector2d::Zero(),
                                          std::make_shared<Pendulum<double>>(), cost, linearizer);

    NLOptConSettings settings;
    settings.nlocp_algorithm = NLOptConSettings::ILQR;
    settings.dt = dt;
    settings.integrator = RK4;
    settings.useSensitivityIntegrator = true;
    settings.epsilon = 0.0;
    settings.max_iterations = 100;
    settings.min_cost_improvement = 1e-9;
    settings.lineSearchSettings.type = LineSearchSettings::TYPE::ARMIJO;
    settings.printSummary = true;
    NLOptConSolver<2, 1> solver(problem, settings);

    StateVectorArray<2> x(K + 1, Eigen::Vector2d::Zero());
    ControlVectorArray<1> u(K, ControlVector<1>::Zero());
    FeedbackArray<2, 1> L(K, FeedbackMatrix<2, 1>::Zero());
    solver.setInitialGuess(StateFeedbackController<2, 1>(x, u, L, dt));
    const bool converged = solver.solve();

    TimeArray grid(dt, static_cast<std::size_t>(K) + 1);
    TrajectoryCsvWriter csv(grid);
    csv.add("pendulum", solver.getStates(), {"angle", "rate"});
    auto controls = solver.getControlTrajectory();
    controls.setExtrapolation(true);
    csv.addSampled("pendulum", controls, {"torque"});
    const std::string path = outDir + "/ilqr_pendulum.csv";
    csv.write(path);
    const Eigen::Vector2d xf = solver.getStates().back();
    std::cout << "final state: angle " << xf(0) << " rad (target pi), rate " << xf(1)
              << " rad/s; cost " << solver.getCost() << "\nwrote " << path << "\n";
    return (converged && std::abs(xf(0) - M_PI) < 0.05 && std::abs(xf(1)) < 0.2) ? 0 : 1;
}
