#pragma once

#include "../TermBase.h"

namespace ct {
namespace optcon {

/**
 * @brief The linear term l = a' x + b' u + c.
 * Usage: `auto term = std::make_shared<TermLinear<2, 1>>(a, b, 0.0);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermLinear : public TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;

    TermLinear(const StateVectorT& a, const ControlVectorT& b, double c = 0.0,
               const std::string& name = "linear")
        : Base(static_cast<int>(a.size()), static_cast<int>(b.size()), name), a_(a), b_(b), c_(c) {
        const std::string where = "TermLinear '" + name + "'";
        core::checkFinite(a, where.c_str(), "a");
        core::checkFinite(b, where.c_str(), "b");
        if (!std::isfinite(c))
            throw ct::Error(where + ": c must be finite");
    }
    TermLinear* clone() const override { return new TermLinear(*this); }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double) override {
        return a_.dot(x) + b_.dot(u) + c_;
    }
    void addQuadraticApproximation(const StateVectorT& x, const ControlVectorT& u, double,
                                   double weight, ApproximationT& approx) override {
        approx.value += weight * (a_.dot(x) + b_.dot(u) + c_);
        approx.lx += weight * a_;
        approx.lu += weight * b_;
    }
    bool hasAnalyticDerivatives() const override { return true; }

    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector&) const override {
        core::ADCGScalar sum(c_);
        for (int i = 0; i < a_.size(); ++i)
            if (a_(i) != 0.0)
                sum += core::ADCGScalar(a_(i)) * x(i);
        for (int i = 0; i < b_.size(); ++i)
            if (b_(i) != 0.0)
                sum += core::ADCGScalar(b_(i)) * u(i);
        return sum;
    }
    bool isTraceable() const override { return true; }

private:
    StateVectorT a_;
    ControlVectorT b_;
    double c_;
};

}  // namespace optcon
}  // namespace ct
