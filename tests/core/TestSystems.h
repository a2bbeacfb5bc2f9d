#pragma once

// Systems with known solutions, shared by the ct_core tests.

#include <ct/core/core.h>

#include <cmath>

namespace ct {
namespace core {
namespace test {

/**
 * Closed-form solution of x'' + 2 zeta w x' + w^2 x = g u for constant u and zeta < 1:
 * x(t) = xs + e^{-zeta w t} (c1 cos(wd t) + c2 sin(wd t)), xs = g u / w^2, wd = w sqrt(1 - zeta^2).
 */
inline StateVector<2> dampedOscillatorSolution(double w, double zeta, double g, double u,
                                               const StateVector<2>& x0, double t) {
    const double xs = g * u / (w * w);
    const double wd = w * std::sqrt(1.0 - zeta * zeta);
    const double c1 = x0(0) - xs;
    const double c2 = (x0(1) + zeta * w * c1) / wd;
    const double e = std::exp(-zeta * w * t);
    const double c = std::cos(wd * t), s = std::sin(wd * t);
    StateVector<2> x;
    x(0) = xs + e * (c1 * c + c2 * s);
    x(1) = e * (-zeta * w * (c1 * c + c2 * s) + wd * (-c1 * s + c2 * c));
    return x;
}

/**
 * A nonlinear 3-state system written once for any dimension template, so that the fixed-size and
 * the Eigen::Dynamic instantiations run the same arithmetic:
 * x0' = x1, x1' = -sin(x0) - 0.1 x1 + 0.2 x2, x2' = -0.5 x2 + cos(t).
 */
template <int N>
class NonlinearTestSystem : public System<N> {
public:
    NonlinearTestSystem() : System<N>(3, GENERAL) {}
    NonlinearTestSystem* clone() const override { return new NonlinearTestSystem(*this); }
    void computeDynamics(const StateVector<N>& x, const double& t, StateVector<N>& dx) override {
        dx.resize(3);
        dx(0) = x(1);
        dx(1) = -std::sin(x(0)) - 0.1 * x(1) + 0.2 * x(2);
        dx(2) = -0.5 * x(2) + std::cos(t);
    }
};

/**
 * The pendulum p'' = -(g/l) sin(p) as a SymplecticSystem, energy E = v^2/2 - (g/l) cos(p).
 */
template <int P = 1, int V = 1, int M = 1>
class Pendulum : public SymplecticSystem<P, V, M> {
public:
    using Base = SymplecticSystem<P, V, M>;
    explicit Pendulum(double gOverL = 9.81) : Base(1, 1, 1), gOverL_(gOverL) {}
    Pendulum* clone() const override { return new Pendulum(*this); }
    void computePdot(const typename Base::StateVectorT&, const typename Base::VelocityVectorT& v,
                     const typename Base::ControlVectorT&,
                     typename Base::PositionVectorT& pDot) override {
        pDot = v;
    }
    void computeVdot(const typename Base::StateVectorT&, const typename Base::PositionVectorT& p,
                     const typename Base::ControlVectorT& u,
                     typename Base::VelocityVectorT& vDot) override {
        vDot.resize(1);
        vDot(0) = -gOverL_ * std::sin(p(0)) + u(0);
    }
    double energy(const typename Base::StateVectorT& x) const {
        return 0.5 * x(1) * x(1) - gOverL_ * std::cos(x(0));
    }

private:
    double gOverL_;
};

}  // namespace test
}  // namespace core
}  // namespace ct
