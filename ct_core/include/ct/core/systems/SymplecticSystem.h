#pragma once

#include <sstream>

#include "../integration/SymplecticStepperFactory.h"
#include "../integration/steppers/SymplecticEulerStepper.h"
#include "../integration/steppers/SymplecticRKNStepper.h"
#include "../types/Dimensions.h"
#include "ControlledSystem.h"

namespace ct {
namespace core {

/**
 * @brief A controlled system split into positions p and velocities v, x = [p; v], with
 * p' = h(x, v, u) and v' = g(x, p, u) computed separately.
 *
 * The split lets EULER_SYM and RK_SYM update v and p in turn (semi-implicit), which keeps the
 * energy error of mechanical systems bounded. Any other integrator sees x' = [h; g].
 * Usage: `struct Pendulum : SymplecticSystem<1, 1, 1> { computePdot(...); computeVdot(...); };`
 */
template <int POS_DIM, int VEL_DIM, int CONTROL_DIM, typename SCALAR = double>
class SymplecticSystem
    : public ControlledSystem<addDimensions(POS_DIM, VEL_DIM), CONTROL_DIM, SCALAR>,
      public SymplecticStepperFactory<addDimensions(POS_DIM, VEL_DIM), SCALAR> {
public:
    static constexpr int STATE_DIM = addDimensions(POS_DIM, VEL_DIM);
    using Base = ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControllerT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;
    using PositionVectorT = StateVector<POS_DIM, SCALAR>;
    using VelocityVectorT = StateVector<VEL_DIM, SCALAR>;

    //! Fixed sizes only.
    explicit SymplecticSystem(std::shared_ptr<ControllerT> controller = nullptr)
        : Base(std::move(controller), SYMPLECTIC), positionDim_(POS_DIM), velocityDim_(VEL_DIM) {}
    //! Any size; for fixed sizes the dimensions must equal the template arguments.
    SymplecticSystem(int positionDim, int velocityDim, int controlDim,
                     std::shared_ptr<ControllerT> controller = nullptr)
        : Base(positionDim + velocityDim, controlDim, SYMPLECTIC, std::move(controller)),
          positionDim_(positionDim),
          velocityDim_(velocityDim) {
        checkDimensionArgument(POS_DIM, positionDim, "SymplecticSystem", "position dimension");
        checkDimensionArgument(VEL_DIM, velocityDim, "SymplecticSystem", "velocity dimension");
    }
    SymplecticSystem(const SymplecticSystem&) = default;
    ~SymplecticSystem() override = default;

    SymplecticSystem* clone() const override = 0;

    //! p' = h(x, v, u), where v may differ from x's velocity part (the stepper's stage value).
    virtual void computePdot(const StateVectorT& x, const VelocityVectorT& v,
                             const ControlVectorT& control, PositionVectorT& pDot) = 0;
    //! v' = g(x, p, u), where p may differ from x's position part (the stepper's stage value).
    virtual void computeVdot(const StateVectorT& x, const PositionVectorT& p,
                             const ControlVectorT& control, VelocityVectorT& vDot) = 0;

    //! x' = [h(x, v, u); g(x, p, u)] for non-symplectic integrators.
    void computeControlledDynamics(const StateVectorT& x, const time_t& /*t*/,
                                   const ControlVectorT& u, StateVectorT& dx) override {
        p_ = x.head(positionDim_);
        v_ = x.tail(velocityDim_);
        computePdot(x, v_, u, pDot_);
        computeVdot(x, p_, u, vDot_);
        dx.resize(x.size());
        dx.head(positionDim_) = pDot_;
        dx.tail(velocityDim_) = vDot_;
    }

    std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> createSymplecticStepper(
        IntegrationType type) const override {
        if (type == EULER_SYM)
            return std::make_unique<
                SymplecticEulerStepper<POS_DIM, VEL_DIM, CONTROL_DIM, SCALAR>>();
        if (type == RK_SYM) {
            if constexpr (std::is_floating_point<SCALAR>::value) {
                return std::make_unique<
                    SymplecticRKNStepper<POS_DIM, VEL_DIM, CONTROL_DIM, SCALAR>>();
            } else {
                throw ct::Error(
                    "SymplecticSystem: RK_SYM uses Boost.Odeint and needs a floating-point scalar; "
                    "use EULER_SYM");
            }
        }
        throw ct::Error("SymplecticSystem::createSymplecticStepper: " + toString(type) +
                        " is not a symplectic scheme (EULER_SYM, RK_SYM)");
    }

    int positionDim() const { return positionDim_; }
    int velocityDim() const { return velocityDim_; }

private:
    int positionDim_;
    int velocityDim_;
    PositionVectorT p_, pDot_;
    VelocityVectorT v_, vDot_;
};

}  // namespace core
}  // namespace ct
