#pragma once

#include <memory>

#include "../derivatives/ADScalar.h"
#include "../systems/discrete/DiscreteControlledSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"
#include "ADJacobians.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a DiscreteControlledSystem written on an AD scalar: A_n = df/dx_n and
 * B_n = df/du_n, exact to rounding, from one forward-mode pass with n + m directions.
 *
 * Usage: `DiscreteSystemLinearizerAD<2, 1> lin(std::make_shared<MyMap<ADScalar>>());
 * lin.getAandB(...);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename AD_SCALAR = ADScalar>
class DiscreteSystemLinearizerAD : public DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using ADSystemT = DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, AD_SCALAR>;

    explicit DiscreteSystemLinearizerAD(const std::shared_ptr<ADSystemT>& system)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim()),
          system_(system->clone()),
          ad_(this->stateDim(), this->controlDim(), "DiscreteSystemLinearizerAD") {}
    DiscreteSystemLinearizerAD(const DiscreteSystemLinearizerAD& other)
        : Base(other), system_(other.system_->clone()), ad_(other.ad_), xNextAD_(other.xNextAD_) {}
    DiscreteSystemLinearizerAD* clone() const override {
        return new DiscreteSystemLinearizerAD(*this);
    }

    void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n, StateMatrixT& A,
                  StateControlMatrixT& B) override {
        const char* where = "DiscreteSystemLinearizerAD::getAandB";
        checkSize(x, this->stateDim(), where, "state x");
        checkSize(u, this->controlDim(), where, "control u");
        checkFinite(x, where, "state x");
        checkFinite(u, where, "control u");
        ad_.seed(x, u);
        system_->propagateControlledDynamics(ad_.x(), n, ad_.u(), xNextAD_);
        ad_.extract(xNextAD_, A, B);
    }

    //! The nonlinear map itself (one AD pass without directions).
    void propagateControlledDynamics(const StateVectorT& x, const int n, const ControlVectorT& u,
                                     StateVectorT& xNext) override {
        ad_.seedValues(x, u);
        system_->propagateControlledDynamics(ad_.x(), n, ad_.u(), xNextAD_);
        ad_.values(xNextAD_, xNext);
    }

private:
    static const ADSystemT& nonNull(const std::shared_ptr<ADSystemT>& system) {
        if (!system)
            throw ct::Error("DiscreteSystemLinearizerAD: the system is null");
        return *system;
    }

    std::shared_ptr<ADSystemT> system_;
    ADJacobians<STATE_DIM, CONTROL_DIM, AD_SCALAR> ad_;
    StateVector<STATE_DIM, AD_SCALAR> xNextAD_;
};

}  // namespace core
}  // namespace ct
