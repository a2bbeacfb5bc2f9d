// A separate project that uses an installed ct through find_package(ct).
#include <ct/core/core.h>

#include <cmath>
#include <iostream>
#include <memory>

int main() {
    using namespace ct::core;
    // Fixed size: an undamped oscillator with w_n = 1 over a quarter period, x(t) = cos(t).
    auto osc = std::make_shared<SecondOrderSystem>(1.0, 0.0);
    Integrator<2> integrator(osc, RK4);
    StateVector<2> x(1.0, 0.0);
    integrator.integrate_n_steps(x, 0.0, 1000, M_PI / 2 / 1000);

    // Dynamic size goes through the explicitly instantiated Integrator<Eigen::Dynamic> in the
    // library.
    Eigen::MatrixXd A(1, 1), B(1, 1);
    A << -1.0;
    B << 0.0;
    auto lti = std::make_shared<LTISystem<Eigen::Dynamic, Eigen::Dynamic>>(A, B);
    Integrator<Eigen::Dynamic> dynIntegrator(lti, ODE45);
    Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
    dynIntegrator.integrate_adaptive(y, 0.0, 1.0);

    const double errOsc = std::abs(x(0));
    const double errLti = std::abs(y(0) - std::exp(-1.0));
    std::cout << "downstream: |x(pi/2)| = " << errOsc << ", |y(1) - e^-1| = " << errLti << "\n";
    if (errOsc > 1e-9 || errLti > 1e-6)
        return 1;
    try {
        integrator.integrate_const(x, 0.0, 1.0, -0.1);
    } catch (const ct::Error& e) {
        std::cout << "downstream: bad dt rejected: " << e.what() << "\n";
        return 0;
    }
    return 1;
}
