#pragma once

#include <memory>

#include "LinearizerBase.h"

namespace ct {
namespace core {

/**
 * @brief A fixed-size linearisation (any LinearSystem, e.g. an ADCodegenLinearizer) seen at
 * dynamic size: A = df/dx and B = df/du of the wrapped one, as dynamic matrices.
 *
 * The partner of DynamicSizeSystem for the dynamic-size solvers of libct_optcon. Copies clone
 * the wrapped linearisation.
 * Usage: `auto lin = std::make_shared<DynamicSizeLinearizer<12, 4>>(codegenLinearizer);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class DynamicSizeLinearizer : public LinearizerBase<Eigen::Dynamic, Eigen::Dynamic, double> {
public:
    using Base = LinearizerBase<Eigen::Dynamic, Eigen::Dynamic, double>;
    using WrappedT = LinearSystem<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    explicit DynamicSizeLinearizer(std::shared_ptr<WrappedT> linearization)
        : Base(STATE_DIM, CONTROL_DIM, "DynamicSizeLinearizer"),
          linearization_(std::move(linearization)) {
        static_assert(STATE_DIM > 0 && CONTROL_DIM > 0, "the wrapped system has fixed sizes");
        if (!linearization_)
            throw ct::Error("DynamicSizeLinearizer: the wrapped linearisation is null");
    }
    DynamicSizeLinearizer(const DynamicSizeLinearizer& other)
        : Base(other), linearization_(other.linearization_->clone()) {}
    DynamicSizeLinearizer* clone() const override { return new DynamicSizeLinearizer(*this); }

    //! f(x, u, t) of the wrapped linearisation (sizes checked).
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        checkSize(x, STATE_DIM, "DynamicSizeLinearizer", "state x");
        checkSize(u, CONTROL_DIM, "DynamicSizeLinearizer", "control u");
        x_ = x;
        u_ = u;
        linearization_->computeControlledDynamics(x_, t, u_, dx_);
        dx = dx_;
    }

private:
    void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) override {
        x_ = x;
        u_ = u;
        linearization_->getDerivatives(A_f_, B_f_, x_, u_, t);
        this->A_ = A_f_;
        this->B_ = B_f_;
    }

    std::shared_ptr<WrappedT> linearization_;
    typename WrappedT::StateVectorT x_, dx_;
    typename WrappedT::ControlVectorT u_;
    typename WrappedT::StateMatrixT A_f_;
    typename WrappedT::StateControlMatrixT B_f_;
};

}  // namespace core
}  // namespace ct
