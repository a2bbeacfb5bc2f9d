#pragma once

#include <Eigen/LU>
#include <memory>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "../systems/LinearSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief How SensitivityApproximation turns continuous A, B into discrete A_d, B_d over dt
 * (the original toolbox's names).
 *
 * FORWARD_EULER: A_d = I + dt A, B_d = dt B. BACKWARD_EULER: A_d = (I - dt A)^-1,
 * B_d = A_d dt B. SYMPLECTIC_EULER: velocities first, then positions with the new velocities
 * (x = [p; v]). TUSTIN: A_d = (I - dt/2 A)^-1 (I + dt/2 A), B_d = (I - dt/2 A)^-1 dt B.
 * MATRIX_EXPONENTIAL: [A_d B_d; 0 I] = exp([A B; 0 0] dt), exact for LTI systems under ZOH.
 * Usage: `SensitivityApproximationSettings::APPROXIMATION::TUSTIN`
 */
struct SensitivityApproximationSettings {
    enum class APPROXIMATION {
        FORWARD_EULER = 0,
        BACKWARD_EULER,
        SYMPLECTIC_EULER,
        TUSTIN,
        MATRIX_EXPONENTIAL
    };
};

/**
 * @brief Discrete sensitivities A_n, B_n of x_{n+1} = A_n x_n + B_n u_n from the continuous
 * Jacobians A(x, u, t), B(x, u, t) of a LinearSystem, by a low-order rule or the matrix
 * exponential (see SensitivityApproximationSettings); t_n = t_0 + n dt.
 *
 * Usage: `SensitivityApproximation<2, 1> s(0.01, linearizer,
 * SensitivityApproximationSettings::APPROXIMATION::TUSTIN); s.getAandB(x, u, n, Ad, Bd);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class SensitivityApproximation : public DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using LinearSystemT = LinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using APPROXIMATION = SensitivityApproximationSettings::APPROXIMATION;

    //! positionDim is the size of p in x = [p; v], needed only for SYMPLECTIC_EULER.
    SensitivityApproximation(const SCALAR& dt, const std::shared_ptr<LinearSystemT>& linearSystem,
                             APPROXIMATION method = APPROXIMATION::FORWARD_EULER,
                             int positionDim = -1, const SCALAR& startTime = SCALAR(0))
        : Base(nonNull(linearSystem).stateDim(), nonNull(linearSystem).controlDim()),
          linearSystem_(linearSystem->clone()),
          dt_(dt),
          method_(method),
          positionDim_(positionDim),
          startTime_(startTime) {
        checkPositiveFinite(dt, "SensitivityApproximation", "dt");
        if (method == APPROXIMATION::SYMPLECTIC_EULER &&
            (positionDim <= 0 || positionDim >= this->stateDim())) {
            std::ostringstream os;
            os << "SensitivityApproximation: SYMPLECTIC_EULER needs the position dimension p of "
                  "x = [p; v] with 0 < p < "
               << this->stateDim() << ", got " << positionDim;
            throw ct::Error(os.str());
        }
    }
    SensitivityApproximation(const SensitivityApproximation& other)
        : Base(other),
          linearSystem_(other.linearSystem_->clone()),
          dt_(other.dt_),
          method_(other.method_),
          positionDim_(other.positionDim_),
          startTime_(other.startTime_) {}
    SensitivityApproximation* clone() const override { return new SensitivityApproximation(*this); }

    void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n, StateMatrixT& Ad,
                  StateControlMatrixT& Bd) override {
        const SCALAR t = startTime_ + SCALAR(double(n)) * dt_;
        linearSystem_->getDerivatives(A_, B_, x, u, t);
        const Eigen::Index nx = A_.rows(), nu = B_.cols();
        const StateMatrixT I = StateMatrixT::Identity(nx, nx);
        switch (method_) {
            case APPROXIMATION::FORWARD_EULER:
                Ad = I + dt_ * A_;
                Bd = dt_ * B_;
                break;
            case APPROXIMATION::BACKWARD_EULER: {
                const StateMatrixT inv = (I - dt_ * A_).inverse();
                Ad = inv;
                Bd = inv * (dt_ * B_);
                break;
            }
            case APPROXIMATION::TUSTIN: {
                const StateMatrixT inv = (I - SCALAR(0.5) * dt_ * A_).inverse();
                Ad = inv * (I + SCALAR(0.5) * dt_ * A_);
                Bd = inv * (dt_ * B_);
                break;
            }
            case APPROXIMATION::SYMPLECTIC_EULER:
                symplecticEuler(Ad, Bd);
                break;
            case APPROXIMATION::MATRIX_EXPONENTIAL: {
                Eigen::Matrix<SCALAR, Eigen::Dynamic, Eigen::Dynamic> M =
                    Eigen::Matrix<SCALAR, Eigen::Dynamic, Eigen::Dynamic>::Zero(nx + nu, nx + nu);
                M.topLeftCorner(nx, nx) = A_ * dt_;
                M.topRightCorner(nx, nu) = B_ * dt_;
                const Eigen::Matrix<SCALAR, Eigen::Dynamic, Eigen::Dynamic> E = M.exp();
                Ad = E.topLeftCorner(nx, nx);
                Bd = E.topRightCorner(nx, nu);
                break;
            }
        }
    }

    const SCALAR& getDt() const { return dt_; }
    APPROXIMATION getMethod() const { return method_; }

private:
    static const LinearSystemT& nonNull(const std::shared_ptr<LinearSystemT>& system) {
        if (!system)
            throw ct::Error("SensitivityApproximation: the linear system is null");
        return *system;
    }

    // v+ = v + dt (A_vp p + A_vv v + B_v u), then p+ = p + dt (A_pp p + A_pv v+ + B_p u).
    void symplecticEuler(StateMatrixT& Ad, StateControlMatrixT& Bd) const {
        const Eigen::Index np = positionDim_, nv = A_.rows() - positionDim_, nu = B_.cols();
        const auto App = A_.topLeftCorner(np, np);
        const auto Apv = A_.topRightCorner(np, nv);
        const auto Avp = A_.bottomLeftCorner(nv, np);
        const auto Avv = A_.bottomRightCorner(nv, nv);
        Ad.resize(A_.rows(), A_.cols());
        Bd.resize(B_.rows(), nu);
        // Velocity rows: v+ = [dt A_vp, I + dt A_vv] x + dt B_v u.
        Ad.bottomLeftCorner(nv, np) = dt_ * Avp;
        Ad.bottomRightCorner(nv, nv) =
            Eigen::Matrix<SCALAR, Eigen::Dynamic, Eigen::Dynamic>::Identity(nv, nv) + dt_ * Avv;
        Bd.bottomRows(nv) = dt_ * B_.bottomRows(nv);
        // Position rows: p+ = p + dt A_pp p + dt A_pv v+ + dt B_p u.
        Ad.topRows(np) = dt_ * Apv * Ad.bottomRows(nv);
        Ad.topLeftCorner(np, np) +=
            Eigen::Matrix<SCALAR, Eigen::Dynamic, Eigen::Dynamic>::Identity(np, np) + dt_ * App;
        Bd.topRows(np) = dt_ * B_.topRows(np) + dt_ * Apv * Bd.bottomRows(nv);
    }

    std::shared_ptr<LinearSystemT> linearSystem_;
    SCALAR dt_;
    APPROXIMATION method_;
    int positionDim_;
    SCALAR startTime_;
    StateMatrixT A_;
    StateControlMatrixT B_;
};

}  // namespace core
}  // namespace ct
