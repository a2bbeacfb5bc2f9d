// A pendulum as a SymplecticSystem: the semi-implicit (symplectic) Euler keeps its energy
// error bounded over long runs while explicit Euler gains energy until the pendulum spins over.
#include <ct/core/core.h>

#include <filesystem>
#include <iostream>

using namespace ct::core;

// p' = v, v' = -(g/l) sin(p) + u
class Pendulum : public SymplecticSystem<1, 1, 1> {
public:
    explicit Pendulum(double gOverL) : gOverL_(gOverL) {}
    Pendulum* clone() const override { return new Pendulum(*this); }
    void computePdot(const StateVector<2>&, const StateVector<1>& v, const ControlVector<1>&,
                     StateVector<1>& pDot) override {
        pDot = v;
    }
    void computeVdot(const StateVector<2>&, const StateVector<1>& p, const ControlVector<1>& u,
                     StateVector<1>& vDot) override {
        vDot(0) = -gOverL_ * std::sin(p(0)) + u(0);
    }
    double energy(const StateVector<2>& x) const {
        return 0.5 * x(1) * x(1) - gOverL_ * std::cos(x(0));
    }

private:
    double gOverL_;
};

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);

    auto pendulum = std::make_shared<Pendulum>(9.81);
    const double dt = 0.01;
    const std::size_t steps = 20000, every = 20;
    const StateVector<2> x0(1.0, 0.0);
    const double e0 = pendulum->energy(x0);

    TimeArray samples(dt * every, steps / every + 1);
    TrajectoryCsvWriter csv(samples);
    double finalErrors[3] = {0, 0, 0};
    const IntegrationType types[3] = {EULER_SYM, RK_SYM, EULERCT};
    for (int i = 0; i < 3; ++i) {
        Integrator<2> integrator(pendulum, types[i]);
        StateVector<2> x = x0;
        DiscreteArray<double> energyError{0.0};
        for (std::size_t k = 0; k < steps; k += every) {
            integrator.integrate_n_steps(x, double(k) * dt, every, dt);
            energyError.push_back(pendulum->energy(x) - e0);
        }
        finalErrors[i] = std::abs(energyError.back());
        csv.add("energy_error_" + toString(types[i]), energyError);
    }
    csv.write(outDir + "/symplectic_pendulum.csv");
    std::cout << "Energy error after " << steps << " steps of " << dt << " s (E0 = " << e0
              << "):\n  EULER_SYM " << finalErrors[0] << "\n  RK_SYM    " << finalErrors[1]
              << "\n  EULERCT   " << finalErrors[2] << "\nwrote " << outDir
              << "/symplectic_pendulum.csv\n";
    return (finalErrors[0] < 0.3 && finalErrors[2] > 10 * finalErrors[0]) ? 0 : 1;
}
