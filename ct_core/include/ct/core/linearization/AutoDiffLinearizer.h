#pragma once

#include <memory>

#include "../derivatives/ADScalar.h"
#include "../systems/ControlledSystem.h"
#include "ADJacobians.h"
#include "LinearizerBase.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a ControlledSystem written on an AD scalar: A = df/dx and B = df/du, exact to
 * rounding, from one forward-mode pass with n + m directions.
 *
 * The system is the user's template instantiated on AD_SCALAR: ADScalar (any size) or, faster,
 * ADScalarN<n + m>. A and B of the same (x, u, t) come from one pass.
 * Usage: `AutoDiffLinearizer<2, 1> lin(std::make_shared<Pendulum<ADScalar>>());
 * lin.getDerivativeState(x, u);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename AD_SCALAR = ADScalar>
class AutoDiffLinearizer : public LinearizerBase<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = LinearizerBase<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using typename Base::time_t;
    using ADSystemT = ControlledSystem<STATE_DIM, CONTROL_DIM, AD_SCALAR>;

    explicit AutoDiffLinearizer(const std::shared_ptr<ADSystemT>& system)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim(), "AutoDiffLinearizer"),
          system_(system->clone()),
          ad_(this->stateDim(), this->controlDim(), "AutoDiffLinearizer") {}
    AutoDiffLinearizer(const AutoDiffLinearizer& other)
        : Base(other), system_(other.system_->clone()), ad_(other.ad_), dxAD_(other.dxAD_) {}
    AutoDiffLinearizer* clone() const override { return new AutoDiffLinearizer(*this); }

    //! The nonlinear dynamics f(x, u, t) (one AD pass without directions).
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        ad_.seedValues(x, u);
        system_->computeControlledDynamics(ad_.x(), AD_SCALAR(t), ad_.u(), dxAD_);
        ad_.values(dxAD_, dx);
    }

private:
    static const ADSystemT& nonNull(const std::shared_ptr<ADSystemT>& system) {
        if (!system)
            throw ct::Error("AutoDiffLinearizer: the system is null");
        return *system;
    }

    void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) override {
        ad_.seed(x, u);
        system_->computeControlledDynamics(ad_.x(), ad_.constant(t), ad_.u(), dxAD_);
        ad_.extract(dxAD_, this->A_, this->B_);
    }

    std::shared_ptr<ADSystemT> system_;
    ADJacobians<STATE_DIM, CONTROL_DIM, AD_SCALAR> ad_;
    StateVector<STATE_DIM, AD_SCALAR> dxAD_;
};

}  // namespace core
}  // namespace ct
