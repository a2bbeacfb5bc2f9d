#pragma once

#include <functional>

#include "Derivatives.h"
#include "NumDiffStep.h"

namespace ct {
namespace core {

/**
 * @brief Derivatives of y = f(x) by finite differences: the reference engine, and the one for
 * black-box code.
 *
 * J(:, i) = (f(x + h e_i) - f(x - h e_i)) / 2h (central, error O(h^2)) or (f(x + h e_i) - f(x)) / h
 * (forward), with the step from numDiffStep(); Hessians of w^T f by central second differences.
 * Usage: `DerivativesNumDiff<3, 2> d([](const auto& x, auto& y) { ... }); d.jacobian(x);`
 */
template <int IN_DIM, int OUT_DIM>
class DerivativesNumDiff : public Derivatives<IN_DIM, OUT_DIM, double> {
public:
    using Base = Derivatives<IN_DIM, OUT_DIM, double>;
    using typename Base::HessianT;
    using typename Base::InVectorT;
    using typename Base::JacobianT;
    using typename Base::OutVectorT;
    using Function = std::function<void(const InVectorT&, OutVectorT&)>;

    explicit DerivativesNumDiff(Function f, int inputDim = IN_DIM, int outputDim = OUT_DIM,
                                bool central = true)
        : Base(inputDim, outputDim), f_(std::move(f)), central_(central) {
        if (!f_)
            throw ct::Error("DerivativesNumDiff: the function is empty");
        xTmp_.setZero(inputDim);
        yPlus_.setZero(outputDim);
        yMinus_.setZero(outputDim);
        y0_.setZero(outputDim);
    }
    DerivativesNumDiff* clone() const override { return new DerivativesNumDiff(*this); }

protected:
    void evaluate(const InVectorT& x, OutVectorT& y) override { f_(x, y); }

    void evaluateJacobian(const InVectorT& x, JacobianT& J) override {
        if (!central_)
            f_(x, y0_);
        xTmp_ = x;
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            const double h = numDiffStep(x(i), central_);
            xTmp_(i) = x(i) + h;
            f_(xTmp_, yPlus_);
            if (central_) {
                xTmp_(i) = x(i) - h;
                f_(xTmp_, yMinus_);
                J.col(i) = (yPlus_ - yMinus_) / (2.0 * h);
            } else {
                J.col(i) = (yPlus_ - y0_) / h;
            }
            xTmp_(i) = x(i);
        }
    }

    void evaluateHessian(const InVectorT& x, const OutVectorT& w, HessianT& H) override {
        // H_ij = [g(+i,+j) - g(+i,-j) - g(-i,+j) + g(-i,-j)] / (4 h_i h_j), g = w^T f.
        xTmp_ = x;
        auto g = [&](Eigen::Index i, double di, Eigen::Index j, double dj) {
            xTmp_(i) += di;
            xTmp_(j) += dj;
            f_(xTmp_, yPlus_);
            xTmp_(i) = x(i);
            xTmp_(j) = x(j);
            return w.dot(yPlus_);
        };
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            const double hi = numDiffStepSecondOrder(x(i));
            for (Eigen::Index j = 0; j <= i; ++j) {
                const double hj = numDiffStepSecondOrder(x(j));
                double value;
                if (i == j) {
                    // Diagonal: (g(x + 2h) - 2 g(x) + g(x - 2h)) / 4h^2, the same stencil squeezed.
                    value = (g(i, hi, i, hi) - 2.0 * g(i, 0.0, i, 0.0) + g(i, -hi, i, -hi)) /
                            (4.0 * hi * hi);
                } else {
                    value = (g(i, hi, j, hj) - g(i, hi, j, -hj) - g(i, -hi, j, hj) +
                             g(i, -hi, j, -hj)) /
                            (4.0 * hi * hj);
                }
                H(i, j) = value;
                H(j, i) = value;
            }
        }
    }

private:
    Function f_;
    bool central_;
    InVectorT xTmp_;
    OutVectorT yPlus_, yMinus_, y0_;
};

}  // namespace core
}  // namespace ct
