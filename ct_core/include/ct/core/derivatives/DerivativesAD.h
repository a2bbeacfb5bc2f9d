#pragma once

#include <functional>

#include "ADScalar.h"
#include "Derivatives.h"

namespace ct {
namespace core {

/**
 * @brief Derivatives of y = f(x) by forward-mode automatic differentiation (Eigen AutoDiff).
 *
 * The user's function is written once for any scalar (a generic lambda or a functor with a
 * templated call operator) and instantiated here on double, on a first-order AD scalar with IN_DIM
 * directions (fixed-size when IN_DIM is fixed) for J, and on a nested AD scalar (forward over
 * forward) for the Hessian of w^T f. Exact to rounding.
 * Usage: `DerivativesAD<2, 1> d([](const auto& x, auto& y) { using std::sin; y(0) = sin(x(0)) *
 * x(1); });`
 */
template <int IN_DIM, int OUT_DIM>
class DerivativesAD : public Derivatives<IN_DIM, OUT_DIM, double> {
public:
    using Base = Derivatives<IN_DIM, OUT_DIM, double>;
    using typename Base::HessianT;
    using typename Base::InVectorT;
    using typename Base::JacobianT;
    using typename Base::OutVectorT;

    using AD1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, IN_DIM, 1>>;
    // Nested (second-order) scalars hold n^2 values each: past 12 inputs they go to the heap,
    // or the fixed-size vectors of them would not fit on the stack.
    static constexpr int HESSIAN_DIM =
        (IN_DIM != Eigen::Dynamic && IN_DIM <= 12) ? IN_DIM : int(Eigen::Dynamic);
    using AD1H = Eigen::AutoDiffScalar<Eigen::Matrix<double, HESSIAN_DIM, 1>>;
    using AD2 = Eigen::AutoDiffScalar<Eigen::Matrix<AD1H, HESSIAN_DIM, 1>>;
    template <typename T>
    using In = Eigen::Matrix<T, IN_DIM, 1>;
    template <typename T>
    using Out = Eigen::Matrix<T, OUT_DIM, 1>;

    template <typename F>
    explicit DerivativesAD(F f, int inputDim = IN_DIM, int outputDim = OUT_DIM)
        : Base(inputDim, outputDim), f0_(f), f1_(f), f2_(f) {
        x1_.resize(inputDim);
        y1_.resize(outputDim);
        x2_.resize(inputDim);
        y2_.resize(outputDim);
    }
    DerivativesAD* clone() const override { return new DerivativesAD(*this); }

protected:
    void evaluate(const InVectorT& x, OutVectorT& y) override { f0_(x, y); }

    void evaluateJacobian(const InVectorT& x, JacobianT& J) override {
        const Eigen::Index n = x.size();
        for (Eigen::Index i = 0; i < n; ++i) {
            x1_(i).value() = x(i);
            x1_(i).derivatives() = Eigen::Matrix<double, IN_DIM, 1>::Unit(n, i);
        }
        f1_(x1_, y1_);
        for (Eigen::Index k = 0; k < y1_.size(); ++k) {
            // An output that does not depend on x has an empty derivative vector.
            if (y1_(k).derivatives().size() == n)
                J.row(k) = y1_(k).derivatives().transpose();
            else
                J.row(k).setZero();
        }
    }

    void evaluateHessian(const InVectorT& x, const OutVectorT& w, HessianT& H) override {
        const Eigen::Index n = x.size();
        for (Eigen::Index i = 0; i < n; ++i) {
            // Inner directions give the gradient, outer ones differentiate it again.
            x2_(i).value() = AD1H(x(i), Eigen::Matrix<double, HESSIAN_DIM, 1>::Unit(n, i));
            x2_(i).derivatives().resize(n);
            for (Eigen::Index j = 0; j < n; ++j)
                x2_(i).derivatives()(j) =
                    AD1H(i == j ? 1.0 : 0.0, Eigen::Matrix<double, HESSIAN_DIM, 1>::Zero(n));
        }
        f2_(x2_, y2_);
        H.setZero(n, n);
        for (Eigen::Index k = 0; k < y2_.size(); ++k) {
            const auto& d = y2_(k).derivatives();
            if (d.size() != n)
                continue;
            for (Eigen::Index i = 0; i < n; ++i)
                if (d(i).derivatives().size() == n)
                    H.row(i) += w(k) * d(i).derivatives().transpose();
        }
    }

private:
    std::function<void(const In<double>&, Out<double>&)> f0_;
    std::function<void(const In<AD1>&, Out<AD1>&)> f1_;
    std::function<void(const In<AD2>&, Out<AD2>&)> f2_;
    In<AD1> x1_;
    Out<AD1> y1_;
    In<AD2> x2_;
    Out<AD2> y2_;
};

}  // namespace core
}  // namespace ct
