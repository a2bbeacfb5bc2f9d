#pragma once

#include <memory>

#include "../common/Checks.h"
#include "ControlledSystem.h"

namespace ct {
namespace core {

/**
 * @brief A fixed-size ControlledSystem seen at dynamic size: f(x, u, t) of the wrapped system,
 * with x and u of Eigen::Dynamic size (checked against STATE_DIM and CONTROL_DIM).
 *
 * It lets fixed-size models run in the dynamic-size solvers and MPC compiled once into
 * libct_optcon, so that user code compiles no solver template. Copies clone the wrapped system
 * (each solver thread gets its own). The copies in and out are the only overhead.
 * Usage: `auto sys = std::make_shared<DynamicSizeSystem<12, 4>>(std::make_shared<Quadrotor>());`
 */
template <int STATE_DIM, int CONTROL_DIM>
class DynamicSizeSystem : public ControlledSystem<Eigen::Dynamic, Eigen::Dynamic, double> {
public:
    using Base = ControlledSystem<Eigen::Dynamic, Eigen::Dynamic, double>;
    using WrappedT = ControlledSystem<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    explicit DynamicSizeSystem(std::shared_ptr<WrappedT> system)
        : Base(STATE_DIM, CONTROL_DIM, system ? system->getType() : GENERAL),
          system_(std::move(system)) {
        static_assert(STATE_DIM > 0 && CONTROL_DIM > 0, "the wrapped system has fixed sizes");
        if (!system_)
            throw ct::Error("DynamicSizeSystem: the wrapped system is null");
    }
    DynamicSizeSystem(const DynamicSizeSystem& other)
        : Base(other), system_(other.system_->clone()) {}
    DynamicSizeSystem* clone() const override { return new DynamicSizeSystem(*this); }

    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        checkSize(x, STATE_DIM, "DynamicSizeSystem", "state x");
        checkSize(u, CONTROL_DIM, "DynamicSizeSystem", "control u");
        x_ = x;
        u_ = u;
        system_->computeControlledDynamics(x_, t, u_, dx_);
        dx = dx_;
    }
    const WrappedT& wrapped() const { return *system_; }

private:
    std::shared_ptr<WrappedT> system_;
    typename WrappedT::StateVectorT x_, dx_;
    typename WrappedT::ControlVectorT u_;
};

}  // namespace core
}  // namespace ct
