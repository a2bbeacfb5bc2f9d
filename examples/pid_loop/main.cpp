// A sampled PID loop: a saturated PID with anti-windup drives a mass-spring-damper to a setpoint.
// The plant is discretised exactly for each sample with SystemDiscretizer (input held, RK4).
#include <ct/core/core.h>

#include <filesystem>
#include <iostream>

using namespace ct::core;

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);

    // x'' + 2 zeta w x' + w^2 x = g u with w = 2 rad/s, zeta = 0.3, g = 4 (so x = u at rest).
    auto plant = std::make_shared<SecondOrderSystem>(2.0, 0.3, 4.0);
    const double dt = 0.01;
    SystemDiscretizer<2, 1> discrete(plant, dt, RK4, 5);

    PIDController<>::parameters_t p;
    p.k_p = 3.0;
    p.k_i = 4.0;
    p.k_d = 0.8;
    p.dt = dt;
    p.uMin = -2.0;
    p.uMax = 2.0;
    PIDController<> pid(p);
    const double setpoint = 1.5;
    pid.setDesiredState(setpoint);

    const std::size_t steps = 1500;
    StateVector<2> x = StateVector<2>::Zero(), xNext;
    StateVectorArray<2> xs{x};
    ControlVectorArray<1> us;
    for (std::size_t n = 0; n < steps; ++n) {
        ControlVector<1> u;
        u << pid.computeControl(x(0), x(1), double(n) * dt);
        discrete.propagateControlledDynamics(x, static_cast<int>(n), u, xNext);
        x = xNext;
        xs.push_back(x);
        us.push_back(u);
    }
    TrajectoryCsvWriter csv(TimeArray(dt, steps + 1));
    csv.add("x", xs, {"position", "velocity"});
    csv.add("u", us);
    csv.write(outDir + "/pid_loop.csv");

    std::cout << "PID loop: setpoint " << setpoint << ", final position " << x(0)
              << ", final velocity " << x(1) << "\nwrote " << outDir << "/pid_loop.csv\n";
    return std::abs(x(0) - setpoint) < 1e-3 ? 0 : 1;
}
