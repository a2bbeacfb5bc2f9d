#pragma once

#include <cmath>

#include "../TermBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A smooth L1 penalty: l = sum_i a_i (sqrt((x_i - x_ref,i)^2 + alpha^2) - alpha) +
 * sum_j b_j (sqrt((u_j - u_ref,j)^2 + alpha^2) - alpha), with non-negative weights a, b.
 *
 * It is about a_i |x_i - x_ref,i| far from the reference and quadratic within alpha of it.
 * Usage: `TermSmoothAbs<2, 1> t(a, b, x_ref, u_ref, 0.01);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermSmoothAbs : public TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;

    TermSmoothAbs(const StateVectorT& a, const ControlVectorT& b, const StateVectorT& x_ref,
                  const ControlVectorT& u_ref, double alpha, const std::string& name = "smooth-abs")
        : Base(static_cast<int>(a.size()), static_cast<int>(b.size()), name),
          a_(a),
          b_(b),
          x_ref_(x_ref),
          u_ref_(u_ref),
          alpha_(alpha) {
        const std::string where = "TermSmoothAbs '" + name + "'";
        core::checkSize(x_ref, a.size(), where.c_str(), "x_ref");
        core::checkSize(u_ref, b.size(), where.c_str(), "u_ref");
        core::checkFinite(x_ref, where.c_str(), "x_ref");
        core::checkFinite(u_ref, where.c_str(), "u_ref");
        core::checkPositiveFinite(alpha, where.c_str(), "alpha");
        if (!a.allFinite() || !b.allFinite() || (a.size() > 0 && a.minCoeff() < 0.0) ||
            (b.size() > 0 && b.minCoeff() < 0.0))
            throw ct::Error(where + ": the weights a and b must be finite and >= 0");
    }
    TermSmoothAbs* clone() const override { return new TermSmoothAbs(*this); }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double) override {
        return value<double>(x, u);
    }
    void addQuadraticApproximation(const StateVectorT& x, const ControlVectorT& u, double,
                                   double weight, ApproximationT& a) override {
        const double a2 = alpha_ * alpha_;
        for (int i = 0; i < a_.size(); ++i) {
            const double d = x(i) - x_ref_(i), r = std::sqrt(d * d + a2);
            a.value += weight * a_(i) * (r - alpha_);
            a.lx(i) += weight * a_(i) * d / r;
            a.lxx(i, i) += weight * a_(i) * a2 / (r * r * r);
        }
        for (int j = 0; j < b_.size(); ++j) {
            const double d = u(j) - u_ref_(j), r = std::sqrt(d * d + a2);
            a.value += weight * b_(j) * (r - alpha_);
            a.lu(j) += weight * b_(j) * d / r;
            a.luu(j, j) += weight * b_(j) * a2 / (r * r * r);
        }
    }
    bool hasAnalyticDerivatives() const override { return true; }

    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector&) const override {
        return value<core::ADCGScalar>(x, u);
    }
    bool isTraceable() const override { return true; }

private:
    template <typename T>
    T value(const Eigen::Matrix<T, STATE_DIM, 1>& x,
            const Eigen::Matrix<T, CONTROL_DIM, 1>& u) const {
        using std::sqrt;
        const T a2(alpha_ * alpha_);
        T sum(0.0);
        for (int i = 0; i < a_.size(); ++i)
            if (a_(i) != 0.0) {
                const T d = x(i) - T(x_ref_(i));
                sum += T(a_(i)) * (sqrt(d * d + a2) - T(alpha_));
            }
        for (int j = 0; j < b_.size(); ++j)
            if (b_(j) != 0.0) {
                const T d = u(j) - T(u_ref_(j));
                sum += T(b_(j)) * (sqrt(d * d + a2) - T(alpha_));
            }
        return sum;
    }

    StateVectorT a_;
    ControlVectorT b_;
    StateVectorT x_ref_;
    ControlVectorT u_ref_;
    double alpha_;
};

}  // namespace optcon
}  // namespace ct
