#pragma once

#include <Eigen/LU>
#include <memory>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "../systems/LinearSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"
#include "../types/Dimensions.h"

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
 * exponential (see SensitivityApproximationSettings); t_n = t_0 + n dt. With dynamic sizes every
 * work matrix is sized at construction, so getAandB allocates nothing, except inside Eigen's
 * matrix exponential (MATRIX_EXPONENTIAL).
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
          startTime_(startTime),
          lu_(this->stateDim()) {
        checkPositiveFinite(dt, "SensitivityApproximation", "dt");
        if (method == APPROXIMATION::SYMPLECTIC_EULER &&
            (positionDim <= 0 || positionDim >= this->stateDim())) {
            std::ostringstream os;
            os << "SensitivityApproximation: SYMPLECTIC_EULER needs the position dimension p of "
                  "x = [p; v] with 0 < p < "
               << this->stateDim() << ", got " << positionDim;
            throw ct::Error(os.str());
        }
        allocate();
    }
    SensitivityApproximation(const SensitivityApproximation& other)
        : Base(other),
          linearSystem_(other.linearSystem_->clone()),
          dt_(other.dt_),
          method_(other.method_),
          positionDim_(other.positionDim_),
          startTime_(other.startTime_),
          lu_(other.stateDim()) {
        allocate();
    }
    SensitivityApproximation* clone() const override { return new SensitivityApproximation(*this); }

    void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n, StateMatrixT& Ad,
                  StateControlMatrixT& Bd) override {
        const SCALAR t = startTime_ + SCALAR(double(n)) * dt_;
        linearSystem_->getDerivatives(A_, B_, x, u, t);
        const Eigen::Index nx = this->stateDim(), nu = this->controlDim();
        if (A_.rows() != nx || A_.cols() != nx || B_.rows() != nx || B_.cols() != nu) {
            std::ostringstream os;
            os << "SensitivityApproximation: the linear system returned A " << A_.rows() << " x "
               << A_.cols() << " and B " << B_.rows() << " x " << B_.cols() << ", expected " << nx
               << " x " << nx << " and " << nx << " x " << nu;
            throw ct::Error(os.str());
        }
        switch (method_) {
            case APPROXIMATION::FORWARD_EULER:
                Ad = dt_ * A_;
                Ad.diagonal().array() += SCALAR(1);
                Bd = dt_ * B_;
                break;
            case APPROXIMATION::BACKWARD_EULER:
                // A_d = (I - dt A)^-1 and B_d = A_d dt B, both as solves with one factorisation.
                factorize(-dt_);
                Ad = lu_.solve(identity_);
                scaledB_ = dt_ * B_;
                Bd = lu_.solve(scaledB_);
                break;
            case APPROXIMATION::TUSTIN:
                factorize(-SCALAR(0.5) * dt_);
                work_ = SCALAR(0.5) * dt_ * A_;
                work_.diagonal().array() += SCALAR(1);
                Ad = lu_.solve(work_);
                scaledB_ = dt_ * B_;
                Bd = lu_.solve(scaledB_);
                break;
            case APPROXIMATION::SYMPLECTIC_EULER:
                symplecticEuler(Ad, Bd);
                break;
            case APPROXIMATION::MATRIX_EXPONENTIAL:
                // The zero bottom rows of the block matrix were set at construction.
                block_.topLeftCorner(nx, nx) = A_ * dt_;
                block_.topRightCorner(nx, nu) = B_ * dt_;
                // Eigen's exp() keeps its Pade terms in local matrices (heap ones for dynamic
                // sizes) and takes no workspace, so this one allocates per call unless the sizes
                // are fixed; avoiding it would mean a scaling-and-squaring of our own.
                blockExp_ = block_.exp();
                Ad = blockExp_.topLeftCorner(nx, nx);
                Bd = blockExp_.topRightCorner(nx, nu);
                break;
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

    using BlockMatrixT = Eigen::Matrix<SCALAR, addDimensions(STATE_DIM, CONTROL_DIM),
                                       addDimensions(STATE_DIM, CONTROL_DIM)>;

    // Every work matrix at its final size (lu_ is sized in the constructors), so that no call
    // resizes one.
    void allocate() {
        const Eigen::Index nx = this->stateDim(), nu = this->controlDim();
        A_.setZero(nx, nx);
        B_.setZero(nx, nu);
        identity_.setIdentity(nx, nx);
        work_.setZero(nx, nx);
        scaledB_.setZero(nx, nu);
        block_.setZero(nx + nu, nx + nu);
        blockExp_.setZero(nx + nu, nx + nu);
        // Writes every member of the decomposition (its size constructor leaves fixed-size
        // storage uninitialised, which copies of this object would read).
        lu_.compute(identity_);
    }

    // LU of I + c A, in place of an inverse.
    void factorize(const SCALAR& c) {
        work_ = c * A_;
        work_.diagonal().array() += SCALAR(1);
        lu_.compute(work_);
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
        Ad.bottomRightCorner(nv, nv) = dt_ * Avv;
        Ad.bottomRightCorner(nv, nv).diagonal().array() += SCALAR(1);
        Bd.bottomRows(nv) = dt_ * B_.bottomRows(nv);
        // Position rows: p+ = p + dt A_pp p + dt A_pv v+ + dt B_p u. They read only the velocity
        // rows they do not write, hence noalias (no temporary for the products).
        Ad.topRows(np).noalias() = (dt_ * Apv) * Ad.bottomRows(nv);
        Ad.topLeftCorner(np, np) += dt_ * App;
        Ad.topLeftCorner(np, np).diagonal().array() += SCALAR(1);
        Bd.topRows(np) = dt_ * B_.topRows(np);
        Bd.topRows(np).noalias() += (dt_ * Apv) * Bd.bottomRows(nv);
    }

    std::shared_ptr<LinearSystemT> linearSystem_;
    SCALAR dt_;
    APPROXIMATION method_;
    int positionDim_;
    SCALAR startTime_;
    StateMatrixT A_, identity_, work_;
    StateControlMatrixT B_, scaledB_;
    Eigen::PartialPivLU<StateMatrixT> lu_;
    BlockMatrixT block_, blockExp_;
};

}  // namespace core
}  // namespace ct
