// SensitivityIntegrator: exact derivatives of the integrator map, checked against a numerical
// derivative of the actual Integrator map, and against the matrix exponential on an LTI system.
#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

namespace {
// A damped, driven pendulum written once for any scalar: x = [theta, omega], u = [torque].
template <typename S>
class Pendulum : public ControlledSystem<2, 1, S> {
public:
    Pendulum* clone() const override { return new Pendulum(*this); }
    void computeControlledDynamics(const StateVector<2, S>& x, const S& t,
                                   const ControlVector<1, S>& u, StateVector<2, S>& dx) override {
        using std::cos;
        using std::sin;
        dx(0) = x(1);
        dx(1) = -9.81 * sin(x(0)) - 0.3 * x(1) + u(0) * (1.0 + 0.5 * cos(x(0))) + 0.2 * sin(t);
    }
};

// The same pendulum, time-invariant, as a SymplecticSystem (x = [p; v]) for EULER_SYM.
template <typename S>
class SymplecticPendulum : public SymplecticSystem<1, 1, 1, S> {
public:
    using Base = SymplecticSystem<1, 1, 1, S>;
    SymplecticPendulum* clone() const override { return new SymplecticPendulum(*this); }
    void computePdot(const typename Base::StateVectorT&, const StateVector<1, S>& v,
                     const ControlVector<1, S>&, StateVector<1, S>& pDot) override {
        pDot = v;
    }
    void computeVdot(const typename Base::StateVectorT& x, const StateVector<1, S>& p,
                     const ControlVector<1, S>& u, StateVector<1, S>& vDot) override {
        using std::cos;
        using std::sin;
        vDot(0) = -9.81 * sin(p(0)) - 0.3 * x(1) + u(0) * (1.0 + 0.5 * cos(p(0)));
    }
};

// Central differences of the map (x, u) -> Integrator(x) over one step with u held.
template <template <typename> class Plant>
void numericalMapJacobian(IntegrationType type, int K_sim, double dt, double t0,
                          const StateVector<2>& x, const ControlVector<1>& u, StateMatrix<2>& A,
                          StateControlMatrix<2, 1>& B) {
    auto hold = std::make_shared<ConstantController<2, 1>>(u);
    auto system = std::make_shared<Plant<double>>();
    system->setController(hold);
    Integrator<2> integrator(system, type);
    auto map = [&](const StateVector<2>& x0, const ControlVector<1>& u0) {
        hold->setControl(u0);
        StateVector<2> xx = x0;
        integrator.integrate_n_steps(xx, t0, K_sim, dt / K_sim);
        return xx;
    };
    const double h = 1e-6;
    for (int i = 0; i < 2; ++i) {
        StateVector<2> xp = x, xm = x;
        xp(i) += h;
        xm(i) -= h;
        A.col(i) = (map(xp, u) - map(xm, u)) / (2 * h);
    }
    ControlVector<1> up = u, um = u;
    up(0) += h;
    um(0) -= h;
    B.col(0) = (map(x, up) - map(x, um)) / (2 * h);
}

struct Case {
    IntegrationType type;
    int K_sim;
};
class ExactSensitivities : public ::testing::TestWithParam<Case> {};
void PrintTo(const Case& c, std::ostream* os) {
    *os << toString(c.type) << " K_sim=" << c.K_sim;
}
}  // namespace

template <template <typename> class Plant>
void checkExactSensitivities(const Case& c) {
    const double dt = 0.05;
    auto system = std::make_shared<Plant<double>>();
    auto linearizer =
        std::make_shared<AutoDiffLinearizer<2, 1>>(std::make_shared<Plant<ADScalar>>());
    SensitivityIntegrator<2, 1> sens(dt, system, linearizer, c.type, c.K_sim,
                                     c.type == EULER_SYM ? 1 : -1);
    const StateVector<2> x(0.8, -0.4);
    const ControlVector<1> u = ControlVector<1>::Constant(0.6);
    const int n = 3;
    StateMatrix<2> A, Anum;
    StateControlMatrix<2, 1> B, Bnum;
    sens.getAandB(x, u, n, A, B);
    numericalMapJacobian<Plant>(c.type, c.K_sim, dt, n * dt, x, u, Anum, Bnum);
    EXPECT_LT((A - Anum).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((B - Bnum).cwiseAbs().maxCoeff(), 1e-7);

    // The map itself equals the Integrator's.
    auto hold = std::make_shared<ConstantController<2, 1>>(u);
    system->setController(hold);
    Integrator<2> integrator(system, c.type);
    StateVector<2> xInt = x, xNext;
    integrator.integrate_n_steps(xInt, n * dt, c.K_sim, dt / c.K_sim);
    sens.propagateControlledDynamics(x, n, u, xNext);
    EXPECT_LT((xNext - xInt).norm(), 1e-14);
}

TEST_P(ExactSensitivities, MatchNumericalDerivativesOfTheIntegratorMap) {
    const Case c = GetParam();
    if (c.type == EULER_SYM)
        checkExactSensitivities<SymplecticPendulum>(c);
    else
        checkExactSensitivities<Pendulum>(c);
}

INSTANTIATE_TEST_SUITE_P(Core, ExactSensitivities,
                         ::testing::Values(Case{EULERCT, 1}, Case{EULER, 3}, Case{RK4, 1},
                                           Case{RK4CT, 4}, Case{EULER_SYM, 2}),
                         [](const auto& p) {
                             return toString(p.param.type) + "_K" + std::to_string(p.param.K_sim);
                         });

TEST(SensitivityIntegrator, RK4SensitivitiesOfAnLTISystemMatchTheMatrixExponential) {
    StateMatrix<2> A;
    A << 0, 1, -4, -0.4;
    const StateControlMatrix<2, 1> B(0, 1);
    auto lti = std::make_shared<LTISystem<2, 1>>(A, B);
    const double dt = 0.05;
    SensitivityIntegrator<2, 1> rk4(dt, lti, lti, RK4, 10);
    SensitivityApproximation<2, 1> expm(
        dt, lti, SensitivityApproximationSettings::APPROXIMATION::MATRIX_EXPONENTIAL);
    StateMatrix<2> A1, A2;
    StateControlMatrix<2, 1> B1, B2;
    rk4.getAandB(StateVector<2>::Zero(), ControlVector<1>::Zero(), 0, A1, B1);
    expm.getAandB(StateVector<2>::Zero(), ControlVector<1>::Zero(), 0, A2, B2);
    EXPECT_LT((A1 - A2).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((B1 - B2).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(SensitivityIntegrator, RejectsBadSettings) {
    auto lti = std::make_shared<LTISystem<2, 1>>(StateMatrix<2>::Identity(),
                                                 StateControlMatrix<2, 1>::Ones());
    EXPECT_THROW((SensitivityIntegrator<2, 1>(0.0, lti, lti)), ct::Error);
    EXPECT_THROW((SensitivityIntegrator<2, 1>(0.1, lti, lti, ODE45)), ct::Error);
    EXPECT_THROW((SensitivityIntegrator<2, 1>(0.1, lti, lti, RK4, 0)), ct::Error);
    EXPECT_THROW((SensitivityIntegrator<2, 1>(0.1, lti, lti, EULER_SYM)), ct::Error);
    EXPECT_THROW((SensitivityIntegrator<2, 1>(0.1, nullptr, lti)), ct::Error);
    EXPECT_THROW((SensitivityIntegrator<2, 1>(0.1, lti, nullptr)), ct::Error);
}
