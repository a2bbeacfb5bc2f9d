#pragma once

#include <ct/core/linearization/LinearizerBase.h>
#include <Eigen/Core>

namespace ct {
namespace models {

/**
 * @brief HyQ's linearisation with contacts from code generated and compiled while ct was built
 * (ahead of time: no compiler is needed at run time): f(x, u) and A = df/dx, B = df/du of
 * HyQ::system() with its default contact parameters.
 * Usage: `auto lin = std::make_shared<ct::models::HyQLinearizer>(); lin->getDerivativeState(x, u);`
 */
class HyQLinearizer : public core::LinearizerBase<36, 12, double> {
public:
    HyQLinearizer();
    HyQLinearizer* clone() const override { return new HyQLinearizer(*this); }
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override;

private:
    void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) override;
    void pack(const StateVectorT& x, const ControlVectorT& u, const time_t& t);

    Eigen::Matrix<double, 49, 1> z_;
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
