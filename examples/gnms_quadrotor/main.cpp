// GNMS on a 12-state quadrotor: point-to-point flight from hover at the origin to (1, 0.5, 0.3) m
// in 2 s (K = 100, dt = 0.02 s), with the Jacobians from generated code (JIT, cached on disk).
// Writes <outdir>/gnms_quadrotor.csv (positions and thrust).
#include <ct/core/core.h>
#include <ct/optcon/optcon.h>

#include <filesystem>
#include <iostream>

using namespace ct::core;
using namespace ct::optcon;

namespace {
// x = [position, roll-pitch-yaw (ZYX), velocity, body rates], u = [thrust/m, moments];
// mass 1 kg, inertia diag(0.03, 0.03, 0.05).
template <typename SCALAR>
class Quadrotor : public ControlledSystem<12, 4, SCALAR> {
public:
    using Base = ControlledSystem<12, 4, SCALAR>;
    Quadrotor* clone() const override { return new Quadrotor(*this); }
    void computeControlledDynamics(const typename Base::StateVectorT& x, const SCALAR&,
                                   const typename Base::ControlVectorT& u,
                                   typename Base::StateVectorT& dx) override {
        using std::cos;
        using std::sin;
        const SCALAR cphi = cos(x(3)), sphi = sin(x(3)), cth = cos(x(4)), sth = sin(x(4));
        const SCALAR cpsi = cos(x(5)), spsi = sin(x(5));
        const SCALAR p = x(9), q = x(10), r = x(11);
        for (int i = 0; i < 3; ++i)
            dx(i) = x(6 + i);
        dx(3) = p + sphi * sth / cth * q + cphi * sth / cth * r;
        dx(4) = cphi * q - sphi * r;
        dx(5) = sphi / cth * q + cphi / cth * r;
        dx(6) = (cphi * sth * cpsi + sphi * spsi) * u(0);
        dx(7) = (cphi * sth * spsi - sphi * cpsi) * u(0);
        dx(8) = cphi * cth * u(0) - SCALAR(9.81);
        const double Jx = 0.03, Jy = 0.03, Jz = 0.05;
        dx(9) = (u(1) - SCALAR(Jz - Jy) * q * r) / SCALAR(Jx);
        dx(10) = (u(2) - SCALAR(Jx - Jz) * p * r) / SCALAR(Jy);
        dx(11) = (u(3) - SCALAR(Jy - Jx) * p * q) / SCALAR(Jz);
    }
};
}  // namespace

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);
    const double tf = 2.0, dt = 0.02;
    const int K = static_cast<int>(std::lround(tf / dt));

    auto linearizer =
        std::make_shared<ADCodegenLinearizer<12, 4>>(std::make_shared<Quadrotor<ADCGScalar>>());
    linearizer->compileJIT("ct_example_quadrotor");

    Eigen::Matrix<double, 12, 1> q;
    q << 10, 10, 10, 1, 1, 1, 1, 1, 1, 0.1, 0.1, 0.1;
    StateVector<12> target = StateVector<12>::Zero();
    target.head<3>() << 1.0, 0.5, 0.3;
    const ControlVector<4> hover(9.81, 0, 0, 0);
    auto cost = std::make_shared<CostFunctionAnalytical<12, 4>>();
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<12, 4>>(
        (0.1 * q).asDiagonal(), Eigen::Vector4d(0.1, 10, 10, 10).asDiagonal(), target, hover));
    cost->addFinalTerm(std::make_shared<TermQuadratic<12, 4>>(
        (10.0 * q).asDiagonal(), Eigen::Matrix4d::Zero(), target, hover));
    ContinuousOptConProblem<12, 4> problem(tf, StateVector<12>::Zero(),
                                           std::make_shared<Quadrotor<double>>(), cost, linearizer);

    NLOptConSettings settings;
    settings.nlocp_algorithm = NLOptConSettings::GNMS;
    settings.dt = dt;
    settings.integrator = RK4;
    settings.useSensitivityIntegrator = true;
    settings.epsilon = 0.0;
    settings.max_iterations = 50;
    settings.min_cost_improvement = 1e-9;
    settings.meritFunctionRho = 10.0;
    settings.lineSearchSettings.type = LineSearchSettings::TYPE::ARMIJO;
    settings.nThreads = 2;
    NLOptConSolver<12, 4> solver(problem, settings);

    StateVectorArray<12> x(K + 1, StateVector<12>::Zero());
    ControlVectorArray<4> u(K, hover);
    FeedbackArray<12, 4> L(K, FeedbackMatrix<12, 4>::Zero());
    solver.setInitialGuess(StateFeedbackController<12, 4>(x, u, L, dt));
    const bool converged = solver.solve();

    TimeArray grid(dt, static_cast<std::size_t>(K) + 1);
    TrajectoryCsvWriter csv(grid);
    DiscreteArray<Eigen::Vector3d> positions;
    for (const auto& xk : solver.getStates())
        positions.push_back(xk.head<3>());
    csv.add("quadrotor", positions, {"x", "y", "z"});
    auto controls = solver.getControlTrajectory();
    controls.setExtrapolation(true);
    csv.addSampled("quadrotor", controls, {"thrust", "mx", "my", "mz"});
    const std::string path = outDir + "/gnms_quadrotor.csv";
    csv.write(path);
    const double error = (solver.getStates().back().head<3>() - target.head<3>()).norm();
    std::cout << "final position error " << error << " m, defects " << solver.getDefectNorm()
              << "\nwrote " << path << "\n";
    return (converged && error < 0.05) ? 0 : 1;
}
