// A damped oscillator simulated with several integrators and compared with its exact solution.
// Writes <outdir>/damped_oscillator.csv (plot it with scripts/plot) and prints an error table.
#include <ct/core/core.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>

using namespace ct::core;

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);

    const double w = 10.0, zeta = 0.1, tf = 2.0, dt = 0.01;
    auto oscillator = std::make_shared<SecondOrderSystem>(w, zeta);
    const StateVector<2> x0(1.0, 0.0);

    // Exact solution of x'' + 2 zeta w x' + w^2 x = 0.
    const double wd = w * std::sqrt(1.0 - zeta * zeta);
    auto exact = [&](double t) {
        return std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
    };

    TimeArray grid(dt, static_cast<std::size_t>(std::llround(tf / dt)) + 1);
    TrajectoryCsvWriter csv(grid);
    DiscreteArray<double> exactPositions;
    for (double t : grid)
        exactPositions.push_back(exact(t));
    csv.add("exact", exactPositions);

    std::cout << "Damped oscillator, w_n = " << w << " rad/s, zeta = " << zeta << ", dt = " << dt
              << ", t_f = " << tf << " s\n";
    std::cout << std::left << std::setw(10) << "scheme" << std::setw(16) << "|x(t_f) error|"
              << "max error on the grid\n";
    bool ok = true;
    for (IntegrationType type : {EULERCT, RK4, ODE45, RK78}) {
        Integrator<2> integrator(oscillator, type);
        StateVector<2> x = x0;
        StateVectorArray<2> xs;
        TimeArray ts;
        integrator.integrate_const(x, 0.0, tf, dt, xs, ts);
        DiscreteArray<double> positions;
        double maxError = 0.0;
        for (std::size_t k = 0; k < xs.size(); ++k) {
            positions.push_back(xs[k](0));
            maxError = std::max(maxError, std::abs(xs[k](0) - exact(ts[k])));
        }
        csv.add(toString(type), positions);
        const double finalError = std::abs(x(0) - exact(tf));
        std::cout << std::setw(10) << toString(type) << std::setw(16) << std::scientific
                  << std::setprecision(3) << finalError << maxError << "\n";
        // Euler at w dt = 0.1 is visibly off; the higher-order schemes must be accurate.
        if (type != EULERCT && maxError > 1e-5)
            ok = false;
    }
    const std::string path = outDir + "/damped_oscillator.csv";
    csv.write(path);
    std::cout << "wrote " << path << "\n";
    return ok ? 0 : 1;
}
