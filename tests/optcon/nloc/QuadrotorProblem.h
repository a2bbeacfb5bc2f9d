#pragma once

// The 12-state quadrotor point-to-point problem. Its tests use dynamic sizes (the default): they
// are about the solvers on a nonlinear 12-state system, not about fixed sizes, so they use the
// solver libct_optcon compiles once (the pendulum's tests cover the fixed-size path). The
// benchmarks use N = 12, M = 4.

#include <ct/core/linearization/ADCodegenLinearizer.h>
#include <ct/optcon/optcon.h>

#include "../../core/derivatives/ReferenceFunctions.h"

namespace ct_test {

constexpr int kDyn = Eigen::Dynamic;

//! The quadrotor of ReferenceFunctions.h as a system: x = [p, euler, v, omega],
//! u = [thrust, moments]; templated on the scalar for the AD and codegen linearizers.
template <typename SCALAR = double, int N = kDyn, int M = kDyn>
class QuadrotorSystem : public ct::core::ControlledSystem<N, M, SCALAR> {
public:
    using Base = ct::core::ControlledSystem<N, M, SCALAR>;
    QuadrotorSystem() : Base(12, 4, ct::core::GENERAL) {}
    QuadrotorSystem* clone() const override { return new QuadrotorSystem(*this); }
    void computeControlledDynamics(const typename Base::StateVectorT& x, const SCALAR&,
                                   const typename Base::ControlVectorT& u,
                                   typename Base::StateVectorT& dx) override {
        Eigen::Matrix<SCALAR, 16, 1> z;
        z << x, u;
        Eigen::Matrix<SCALAR, 12, 1> dz;
        Quadrotor{}(z, dz);
        dx = dz;
    }
};

//! The quadrotor problem's weights (diagonals) and targets: hover thrust at p = (1, 0.5, 0.3).
struct QuadrotorWeights {
    Eigen::Matrix<double, 12, 1> q, qf, xTarget;
    Eigen::Vector4d r, uTarget;
    QuadrotorWeights() {
        Eigen::Matrix<double, 12, 1> qd;
        qd << 10, 10, 10, 1, 1, 1, 1, 1, 1, 0.1, 0.1, 0.1;
        q = 0.1 * qd;
        qf = 10.0 * qd;
        r << 0.1, 10, 10, 10;
        xTarget.setZero();
        xTarget.head<3>() << 1.0, 0.5, 0.3;
        uTarget << 9.81, 0, 0, 0;
    }
};

//! Point-to-point flight of the quadrotor to p = (1, 0.5, 0.3) around hover thrust (9.81), with
//! the generated linearisation (JIT-compiled under jitName) or, for an empty name, numerical.
template <int N = kDyn, int M = kDyn>
ct::optcon::ContinuousOptConProblem<N, M> quadrotorProblem(double tf, const std::string& jitName) {
    using namespace ct::optcon;
    // No name: the problem's own numerical (finite-difference) linearizer.
    std::shared_ptr<ct::core::ADCodegenLinearizer<N, M>> linearizer;
    if (!jitName.empty()) {
        linearizer = std::make_shared<ct::core::ADCodegenLinearizer<N, M>>(
            std::make_shared<QuadrotorSystem<ct::core::ADCGScalar, N, M>>());
        linearizer->compileJIT(jitName);
    }
    const QuadrotorWeights w;
    const Eigen::Matrix<double, N, N> Q = w.q.asDiagonal(), Qf = w.qf.asDiagonal();
    const Eigen::Matrix<double, M, M> R = w.r.asDiagonal();
    const Eigen::Matrix<double, N, 1> xT = w.xTarget;
    const Eigen::Matrix<double, M, 1> uHover = w.uTarget;
    auto cost = std::make_shared<CostFunctionAnalytical<N, M>>(12, 4);
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<N, M>>(Q, R, xT, uHover));
    cost->addFinalTerm(std::make_shared<TermQuadratic<N, M>>(
        Qf, Eigen::Matrix<double, M, M>::Zero(4, 4), xT, uHover));
    return ContinuousOptConProblem<N, M>(tf, Eigen::Matrix<double, N, 1>::Zero(12),
                                         std::make_shared<QuadrotorSystem<double, N, M>>(), cost,
                                         linearizer);
}

//! Hover as the initial guess: zero states, hover thrust, no feedback.
template <int N = kDyn, int M = kDyn>
ct::core::StateFeedbackController<N, M> hoverGuess(int K, double dt) {
    ct::core::StateVectorArray<N> x(K + 1, Eigen::Matrix<double, N, 1>::Zero(12));
    ct::core::ControlVectorArray<M> u(K, Eigen::Vector4d(9.81, 0, 0, 0));
    ct::core::FeedbackArray<N, M> L(K, Eigen::Matrix<double, M, N>::Zero(4, 12));
    return ct::core::StateFeedbackController<N, M>(x, u, L, dt);
}

}  // namespace ct_test
