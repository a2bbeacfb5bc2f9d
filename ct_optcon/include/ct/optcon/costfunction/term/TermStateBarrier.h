#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "../TermBase.h"

namespace ct {
namespace optcon {

/**
 * @brief Soft state bounds lb <= x <= ub: l = w s^2 sum_i [sp((x_i - ub_i)/s)^2 +
 * sp((lb_i - x_i)/s)^2], with the softplus sp(z) = log(1 + e^z).
 *
 * It is about w (x_i - ub_i)^2 outside a bound, vanishes smoothly inside (within a few s), and is
 * smooth everywhere. Infinite bounds are skipped. Usage: `TermStateBarrier<2, 1> t(lb, ub, 100.0);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermStateBarrier : public TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;

    TermStateBarrier(const StateVectorT& lb, const StateVectorT& ub, double weight,
                     double smoothing = 0.01, int controlDim = CONTROL_DIM,
                     const std::string& name = "state-barrier")
        : Base(static_cast<int>(lb.size()), controlDim, name),
          lb_(lb),
          ub_(ub),
          w_(weight),
          s_(smoothing) {
        const std::string where = "TermStateBarrier '" + name + "'";
        core::checkSize(ub, lb.size(), where.c_str(), "ub");
        core::checkPositiveFinite(weight, where.c_str(), "weight");
        core::checkPositiveFinite(smoothing, where.c_str(), "smoothing");
        for (int i = 0; i < lb.size(); ++i) {
            if (std::isnan(lb(i)) || std::isnan(ub(i)) || lb(i) > ub(i) ||
                lb(i) == std::numeric_limits<double>::infinity() ||
                ub(i) == -std::numeric_limits<double>::infinity()) {
                std::ostringstream os;
                os << where << ": infeasible bounds for state " << i << ": lb = " << lb(i)
                   << ", ub = " << ub(i);
                throw ct::Error(os.str());
            }
        }
    }
    TermStateBarrier* clone() const override { return new TermStateBarrier(*this); }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double) override {
        return value<double>(x, u);
    }
    void addQuadraticApproximation(const StateVectorT& x, const ControlVectorT&, double,
                                   double weight, ApproximationT& a) override {
        const double c = weight * w_ * s_ * s_;
        for (int i = 0; i < lb_.size(); ++i) {
            // d/dx [sp(z)^2] with z = +-(x - bound)/s: 2 sp sigma z', and the second derivative
            // 2 (sigma^2 + sp sigma (1 - sigma)) / s^2.
            if (std::isfinite(ub_(i)))
                addSide((x(i) - ub_(i)) / s_, 1.0, c, i, a);
            if (std::isfinite(lb_(i)))
                addSide((lb_(i) - x(i)) / s_, -1.0, c, i, a);
        }
    }
    bool hasAnalyticDerivatives() const override { return true; }

    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector&) const override {
        return value<core::ADCGScalar>(x, u);
    }
    bool isTraceable() const override { return true; }

private:
    static double softplus(double z) {
        return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z)));
    }
    static double sigmoid(double z) {
        return z >= 0.0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z));
    }
    void addSide(double z, double sign, double c, int i, ApproximationT& a) const {
        const double sp = softplus(z), sg = sigmoid(z);
        a.value += c * sp * sp;
        a.lx(i) += c * 2.0 * sp * sg * sign / s_;
        a.lxx(i, i) += c * 2.0 * (sg * sg + sp * sg * (1.0 - sg)) / (s_ * s_);
    }
    template <typename T>
    T value(const Eigen::Matrix<T, STATE_DIM, 1>& x,
            const Eigen::Matrix<T, CONTROL_DIM, 1>&) const {
        using std::abs;
        using std::exp;
        using std::log;
        using std::max;
        // The overflow-free softplus max(z, 0) + log(1 + exp(-|z|)), written branch-free.
        auto sp = [](const T& z) { return max(z, T(0.0)) + log(T(1.0) + exp(-abs(z))); };
        T sum(0.0);
        for (int i = 0; i < lb_.size(); ++i) {
            if (std::isfinite(ub_(i))) {
                const T s = sp((x(i) - T(ub_(i))) / T(s_));
                sum += s * s;
            }
            if (std::isfinite(lb_(i))) {
                const T s = sp((T(lb_(i)) - x(i)) / T(s_));
                sum += s * s;
            }
        }
        return T(w_ * s_ * s_) * sum;
    }

    StateVectorT lb_, ub_;
    double w_, s_;
};

}  // namespace optcon
}  // namespace ct
