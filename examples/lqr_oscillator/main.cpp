// LQR on a lightly damped oscillator: the CARE gives K, the closed loop u = -K x is simulated
// with RK4 next to the open loop. Writes <outdir>/lqr_oscillator.csv (plot with scripts/plot).
#include <ct/core/core.h>
#include <ct/optcon/optcon.h>

#include <filesystem>
#include <iostream>

using namespace ct::core;

namespace {
// The closed loop x' = A x + B u with u = -K x, as a ControlledSystem with its controller.
class LinearFeedback : public Controller<2, 1> {
public:
    explicit LinearFeedback(const Eigen::Matrix<double, 1, 2>& K) : K_(K) {}
    LinearFeedback* clone() const override { return new LinearFeedback(*this); }
    void computeControl(const StateVector<2>& x, const double&, ControlVector<1>& u) override {
        u = -K_ * x;
    }

private:
    Eigen::Matrix<double, 1, 2> K_;
};
}  // namespace

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);

    const double w = 2.0, zeta = 0.05, tf = 6.0, dt = 0.01;
    Eigen::Matrix2d A;
    A << 0, 1, -w * w, -2 * zeta * w;
    const Eigen::Vector2d B(0, 1);
    const Eigen::Matrix2d Q = Eigen::Vector2d(10.0, 1.0).asDiagonal();
    const Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Constant(0.1);

    ct::optcon::LQR<2, 1> lqr;
    Eigen::Matrix<double, 1, 2> K;
    lqr.compute(Q, R, A, B, K);
    const double residual = ct::optcon::CARE<2, 1>::residual(Q, R, A, B, lqr.riccatiMatrix());
    std::cout << "LQR gain K = [" << K << "], CARE residual " << residual << "\n";

    auto open = std::make_shared<LTISystem<2, 1>>(A, B);
    auto closed = std::make_shared<LTISystem<2, 1>>(A, B);
    closed->setController(std::make_shared<LinearFeedback>(K));
    const StateVector<2> x0(1.0, 0.0);

    TimeArray grid(dt, static_cast<std::size_t>(std::llround(tf / dt)) + 1);
    TrajectoryCsvWriter csv(grid);
    double finalNorm[2] = {0, 0};
    int i = 0;
    for (const auto& system : {open, closed}) {
        Integrator<2> integrator(system, RK4);
        StateVector<2> x = x0;
        StateVectorArray<2> xs;
        TimeArray ts;
        integrator.integrate_const(x, 0.0, tf, dt, xs, ts);
        if (i == 0)
            csv.add("open", xs, {"open_position", "open_velocity"});
        else
            csv.add("lqr", xs, {"lqr_position", "lqr_velocity"});
        if (i == 1) {
            DiscreteArray<ControlVector<1>> us;
            for (const auto& xk : xs)
                us.push_back(-K * xk);
            csv.add("lqr", us, {"lqr_force"});
        }
        finalNorm[i++] = x.norm();
    }
    const std::string path = outDir + "/lqr_oscillator.csv";
    csv.write(path);
    std::cout << "|x(tf)|: open loop " << finalNorm[0] << ", LQR " << finalNorm[1] << "\nwrote "
              << path << "\n";
    // The feedback must damp the oscillation far faster than the plant's own damping.
    return (residual < 1e-9 && finalNorm[1] < 1e-3 && finalNorm[0] > 0.3) ? 0 : 1;
}
