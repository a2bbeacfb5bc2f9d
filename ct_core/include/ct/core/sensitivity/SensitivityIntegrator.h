#pragma once

#include <memory>
#include <sstream>

#include "../common/SmallProducts.h"
#include "../integration/IntegrationType.h"
#include "../systems/ControlledSystem.h"
#include "../systems/LinearSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief The exact sensitivities A_n = dx_{n+1}/dx_n and B_n = dx_{n+1}/du_n of the discrete map
 * that an integrator applies over one step dt (K_sim substeps, u held), by propagating the
 * variational equations through every stage of the scheme.
 *
 * Schemes: explicit Euler (EULER, EULERCT), classical Runge-Kutta (RK4, RK4CT) and symplectic
 * Euler (EULER_SYM, x = [p; v], velocities first). The map itself is propagateControlledDynamics,
 * so x_{n+1} and (A_n, B_n) come from the same arithmetic; t_n = t_0 + n dt.
 * Usage: `SensitivityIntegrator<2, 1> s(0.01, system, linearizer, RK4, 4); s.getAandB(x, u, n, A,
 * B);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class SensitivityIntegrator : public DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using SystemT = ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using LinearSystemT = LinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;

    SensitivityIntegrator(const SCALAR& dt, const std::shared_ptr<SystemT>& system,
                          const std::shared_ptr<LinearSystemT>& linearSystem,
                          IntegrationType type = RK4, int K_sim = 1, int positionDim = -1,
                          const SCALAR& startTime = SCALAR(0));
    SensitivityIntegrator(const SensitivityIntegrator& other);
    SensitivityIntegrator* clone() const override { return new SensitivityIntegrator(*this); }

    void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n, StateMatrixT& A,
                  StateControlMatrixT& B) override;
    //! The integrator's map x_{n+1} = Phi(x_n, u_n) itself.
    void propagateControlledDynamics(const StateVectorT& x, const int n, const ControlVectorT& u,
                                     StateVectorT& xNext) override;

    const SCALAR& getDt() const { return dt_; }
    int getKSim() const { return K_sim_; }

private:
    enum class Scheme { EULER, RK4, SYMPLECTIC_EULER };
    static const SystemT& nonNull(const std::shared_ptr<SystemT>& system);
    static Scheme schemeOf(IntegrationType type);
    // One substep of size h from (x, t); with sensitivities, Phi = dx/dx_n and Gamma = dx/du_n
    // are carried along.
    void substep(StateVectorT& x, const SCALAR& t, const SCALAR& h, const ControlVectorT& u,
                 bool withSensitivities);
    void jacobiansAt(const StateVectorT& x, const SCALAR& t, const ControlVectorT& u);
    void run(const StateVectorT& x, const int n, const ControlVectorT& u, bool withSensitivities);

    std::shared_ptr<SystemT> system_;
    std::shared_ptr<LinearSystemT> linearSystem_;
    SCALAR dt_;
    Scheme scheme_;
    int K_sim_;
    int positionDim_;
    SCALAR startTime_;

    // Workspaces, sized in the constructor: the step allocates nothing.
    StateVectorT x_, xStage_, f_, k1_, k2_, k3_, k4_;
    StateMatrixT Phi_, PhiStage_, Jx1_, Jx2_, Jx3_, Jx4_, Ajac_;
    StateControlMatrixT Gamma_, GammaStage_, Ju1_, Ju2_, Ju3_, Ju4_, Bjac_;
};

}  // namespace core
}  // namespace ct

#include "SensitivityIntegrator-impl.h"
