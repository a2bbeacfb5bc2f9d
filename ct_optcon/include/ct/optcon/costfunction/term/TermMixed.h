#pragma once

#include "../TermBase.h"

namespace ct {
namespace optcon {

/**
 * @brief The state-control coupling l = u' P x, with P of size m x n.
 * Usage: `auto term = std::make_shared<TermMixed<2, 1>>(P);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermMixed : public TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;
    using FeedbackMatrixT = Eigen::Matrix<double, CONTROL_DIM, STATE_DIM>;

    explicit TermMixed(const FeedbackMatrixT& P, const std::string& name = "mixed")
        : Base(static_cast<int>(P.cols()), static_cast<int>(P.rows()), name), P_(P) {
        core::checkFinite(P, ("TermMixed '" + name + "'").c_str(), "P");
    }
    TermMixed* clone() const override { return new TermMixed(*this); }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double) override {
        return u.dot(P_ * x);
    }
    void addQuadraticApproximation(const StateVectorT& x, const ControlVectorT& u, double,
                                   double weight, ApproximationT& a) override {
        a.value += weight * u.dot(P_ * x);
        a.lx.noalias() += weight * (P_.transpose() * u);
        a.lu.noalias() += weight * (P_ * x);
        a.lux += weight * P_;
    }
    bool hasAnalyticDerivatives() const override { return true; }

    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector&) const override {
        core::ADCGScalar sum(0.0);
        for (int i = 0; i < P_.rows(); ++i)
            for (int j = 0; j < P_.cols(); ++j)
                if (P_(i, j) != 0.0)
                    sum += u(i) * core::ADCGScalar(P_(i, j)) * x(j);
        return sum;
    }
    bool isTraceable() const override { return true; }

private:
    FeedbackMatrixT P_;
};

}  // namespace optcon
}  // namespace ct
