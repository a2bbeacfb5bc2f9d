// Semi-implicit integration of a pendulum keeps the energy error bounded; explicit Euler drifts.
#include <gtest/gtest.h>

#include <algorithm>

#include "../TestSystems.h"

using namespace ct::core;

namespace {
struct EnergyStats {
    double maxErrorFirstHalf = 0.0;
    double maxErrorSecondHalf = 0.0;
    double finalError = 0.0;
};

EnergyStats run(IntegrationType type, std::size_t steps, double dt) {
    auto pendulum = std::make_shared<test::Pendulum<>>();
    Integrator<2> integrator(pendulum, type);
    StateVector<2> x(1.0, 0.0);  // 57 degrees, released from rest
    const double e0 = pendulum->energy(x);
    EnergyStats s;
    const std::size_t chunk = 100;
    for (std::size_t k = 0; k < steps; k += chunk) {
        integrator.integrate_n_steps(x, double(k) * dt, chunk, dt);
        const double err = std::abs(pendulum->energy(x) - e0);
        (k < steps / 2 ? s.maxErrorFirstHalf : s.maxErrorSecondHalf) =
            std::max(k < steps / 2 ? s.maxErrorFirstHalf : s.maxErrorSecondHalf, err);
        s.finalError = err;
    }
    return s;
}
}  // namespace

TEST(SymplecticIntegrator, EnergyErrorStaysBoundedOver1e5Steps) {
    const std::size_t steps = 100000;
    const double dt = 0.01;
    const EnergyStats sym = run(EULER_SYM, steps, dt);
    const EnergyStats rkSym = run(RK_SYM, steps, dt);
    const EnergyStats euler = run(EULERCT, steps, dt);
    // |E0| = 9.81 cos(1) = 5.3. Symplectic Euler's energy error oscillates with O(dt) amplitude
    // and does not grow: the second half is no worse than the first.
    EXPECT_LT(sym.maxErrorFirstHalf, 0.3);
    EXPECT_LT(sym.maxErrorSecondHalf, 1.1 * sym.maxErrorFirstHalf);
    EXPECT_LT(rkSym.maxErrorSecondHalf, 1e-5);
    // Explicit Euler gains energy every step until the pendulum spins over.
    EXPECT_GT(euler.finalError, 20.0 * sym.maxErrorSecondHalf);
    EXPECT_GT(euler.maxErrorSecondHalf, euler.maxErrorFirstHalf);
}

TEST(SymplecticIntegrator, SemiImplicitStepIsTheTextbookUpdate) {
    // v1 = v0 + dt g(p0), p1 = p0 + dt v1.
    auto pendulum = std::make_shared<test::Pendulum<>>(4.0);
    Integrator<2> integrator(pendulum, EULER_SYM);
    StateVector<2> x(0.3, 0.2);
    const double dt = 0.1;
    const double v1 = 0.2 + dt * (-4.0 * std::sin(0.3));
    const double p1 = 0.3 + dt * v1;
    integrator.integrate_n_steps(x, 0.0, 1, dt);
    EXPECT_DOUBLE_EQ(x(1), v1);
    EXPECT_DOUBLE_EQ(x(0), p1);
}

TEST(SymplecticIntegrator, DynamicSizeSymplecticSystemMatchesFixed) {
    auto fixed = std::make_shared<test::Pendulum<>>();
    auto dynamic =
        std::make_shared<test::Pendulum<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>>();
    for (IntegrationType type : {EULER_SYM, RK_SYM}) {
        Integrator<2> a(fixed, type);
        Integrator<Eigen::Dynamic> b(dynamic, type);
        StateVector<2> xa(1.0, 0.5);
        Eigen::VectorXd xb = xa;
        a.integrate_n_steps(xa, 0.0, 500, 0.01);
        b.integrate_n_steps(xb, 0.0, 500, 0.01);
        EXPECT_NEAR((xa - xb).norm(), 0.0, 1e-14) << toString(type);
    }
}

TEST(SymplecticIntegrator, NonSymplecticSystemIsRejected) {
    auto osc = std::make_shared<SecondOrderSystem>(1.0);
    EXPECT_THROW((Integrator<2>(osc, EULER_SYM)), ct::Error);
    EXPECT_THROW((Integrator<2>(osc, RK_SYM)), ct::Error);
    // A symplectic system still runs with ordinary schemes through x' = [p'; v'].
    auto pendulum = std::make_shared<test::Pendulum<>>();
    Integrator<2> rk(pendulum, RK4);
    StateVector<2> x(1.0, 0.0);
    const double e0 = pendulum->energy(x);
    rk.integrate_n_steps(x, 0.0, 1000, 0.001);
    EXPECT_NEAR(pendulum->energy(x), e0, 1e-9);
}
