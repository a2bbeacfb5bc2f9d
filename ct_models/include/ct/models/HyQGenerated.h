#pragma once

#include <ct/core/linearization/LinearizerBase.h>
#include <ct/core/systems/ControlledSystem.h>
#include <Eigen/Core>

namespace ct {
namespace models {

/**
 * @brief HyQ's linearisation with contacts from code generated and compiled while ct was built
 * (ahead of time: no compiler is needed at run time): f(x, u) and A = df/dx, B = df/du of
 * HyQ::system() with its default contact parameters.
 *
 * Fixed sizes (HyQLinearizer) for fixed-size solvers; HyQLinearizerT<Eigen::Dynamic,
 * Eigen::Dynamic> for the dynamic-size solvers compiled into libct_optcon (36 x 12 at run time).
 * Usage: `auto lin = std::make_shared<ct::models::HyQLinearizer>(); lin->getDerivativeState(x, u);`
 */
template <int STATE_DIM = 36, int CONTROL_DIM = 12>
class HyQLinearizerT : public core::LinearizerBase<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = core::LinearizerBase<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    HyQLinearizerT();
    HyQLinearizerT* clone() const override { return new HyQLinearizerT(*this); }
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override;

private:
    void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) override;

    Eigen::Matrix<double, 49, 1> z_;
    Eigen::VectorXd work_, nonZeros_;
};
using HyQLinearizer = HyQLinearizerT<36, 12>;
extern template class HyQLinearizerT<36, 12>;
extern template class HyQLinearizerT<Eigen::Dynamic, Eigen::Dynamic>;

/**
 * @brief HyQ's dynamics with contacts, x' = f(x, u), from the ahead-of-time generated code: the
 * same function as HyQ::system() (to rounding) at a fraction of the cost, for rollouts.
 * Usage: `auto sys = std::make_shared<ct::models::HyQGeneratedSystem<>>();`
 */
template <int STATE_DIM = 36, int CONTROL_DIM = 12>
class HyQGeneratedSystem : public core::ControlledSystem<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = core::ControlledSystem<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    HyQGeneratedSystem();
    HyQGeneratedSystem* clone() const override { return new HyQGeneratedSystem(*this); }
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override;

private:
    Eigen::Matrix<double, 49, 1> z_;
    Eigen::VectorXd work_;
};
extern template class HyQGeneratedSystem<36, 12>;
extern template class HyQGeneratedSystem<Eigen::Dynamic, Eigen::Dynamic>;

/**
 * @brief HyQ's four foot contact forces (world frame; LF, LH, RF, RH, each x, y, z) as a function
 * of the state, f(x) in R^12 and df/dx (12 x 36), from ahead-of-time generated code: the forces
 * HyQ::system() applies (contactForces(), to rounding), without the dynamics.
 * Usage: `HyQContactForces c; const auto& f = c.forces(x); const auto& J = c.jacobian(x);`
 */
class HyQContactForces {
public:
    using Forces = Eigen::Matrix<double, 12, 1>;
    using Jacobian = Eigen::Matrix<double, 12, 36>;

    HyQContactForces();
    //! f(x); throws a ct::Error unless x has 36 finite entries.
    const Forces& forces(const Eigen::Ref<const Eigen::VectorXd>& x);
    //! df/dx at x (the structural zeros included); the same checks.
    const Jacobian& jacobian(const Eigen::Ref<const Eigen::VectorXd>& x);
    //! The structural non-zeros of df/dx: true where an entry can be non-zero.
    const Eigen::Matrix<bool, 12, 36>& sparsity() const { return pattern_; }

private:
    void load(const Eigen::Ref<const Eigen::VectorXd>& x, const char* who);

    Eigen::Matrix<double, 36, 1> x_;
    Forces f_;
    Jacobian J_;
    Eigen::Matrix<bool, 12, 36> pattern_;
    Eigen::VectorXd work_, nonZeros_;
};

/**
 * @brief HyQ's floating-base ABA and RNEA from ahead-of-time generated code, with the input
 * layouts of ct::rbd::GeneratedDynamics (48 inputs, 18 outputs each).
 * Usage: `ct::models::HyQGeneratedDynamics d; d.forwardDynamics(in, out);`
 */
class HyQGeneratedDynamics {
public:
    HyQGeneratedDynamics();
    //! (euler XYZ, p, q, w_B, v_B, v, tau) -> (base acceleration, qdd).
    void forwardDynamics(const Eigen::Matrix<double, 48, 1>& in, Eigen::Matrix<double, 18, 1>& out);
    //! (euler XYZ, p, q, w_B, v_B, v, base acceleration, a) -> (base wrench, tau).
    void inverseDynamics(const Eigen::Matrix<double, 54, 1>& in, Eigen::Matrix<double, 18, 1>& out);

private:
    Eigen::VectorXd work_;
};

}  // namespace models
}  // namespace ct
