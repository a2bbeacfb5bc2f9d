#pragma once

#include <sstream>
#include <vector>

#include <ct/core/common/Checks.h>
#include <ct/core/types/ArrayTypes.h>

namespace ct {
namespace optcon {

/**
 * @brief A linear-quadratic optimal control problem over K stages, in the deviations dx, du:
 * min sum_{k<K} [1/2 dx'Q_k dx + du'P_k dx + 1/2 du'R_k du + q_k'dx + r_k'du + c_k]
 *     + 1/2 dx_K'Q_K dx_K + q_K'dx_K + c_K,
 * s.t. dx_{k+1} = A_k dx_k + B_k du_k + b_k, dx_0 given,
 * and optionally box bounds on x, u and general bounds d_lb <= C_k dx + D_k du <= d_ub.
 *
 * The members are public arrays, as in the original toolbox; x_ and u_ hold the point the problem
 * was built around. Sizes are fixed at construction (changeNumStages) so that solvers can
 * preallocate. Usage: `LQOCProblem<2, 1> lq(50);
 * lq.setFromTimeInvariantLinearQuadraticProblem(...)`
 */
template <int STATE_DIM, int CONTROL_DIM>
class LQOCProblem {
public:
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;
    using StateControlMatrixT = Eigen::Matrix<double, STATE_DIM, CONTROL_DIM>;
    using FeedbackMatrixT = Eigen::Matrix<double, CONTROL_DIM, STATE_DIM>;

    explicit LQOCProblem(int K = 0, int stateDim = STATE_DIM, int controlDim = CONTROL_DIM)
        : stateDim_(stateDim), controlDim_(controlDim) {
        core::checkDimensionArgument(STATE_DIM, stateDim, "LQOCProblem", "state dimension");
        core::checkDimensionArgument(CONTROL_DIM, controlDim, "LQOCProblem", "control dimension");
        changeNumStages(K);
    }

    //! Resizes every array for K stages and zeroes them (constraints are cleared).
    void changeNumStages(int K) {
        if (K < 0)
            throw ct::Error("LQOCProblem: the number of stages must be >= 0, got " +
                            std::to_string(K));
        K_ = K;
        const int n = stateDim_, m = controlDim_;
        const std::size_t k = static_cast<std::size_t>(K);
        x_.assign(k + 1, StateVectorT::Zero(n));
        u_.assign(k, ControlVectorT::Zero(m));
        A_.assign(k, StateMatrixT::Zero(n, n));
        B_.assign(k, StateControlMatrixT::Zero(n, m));
        b_.assign(k, StateVectorT::Zero(n));
        Q_.assign(k + 1, StateMatrixT::Zero(n, n));
        P_.assign(k, FeedbackMatrixT::Zero(m, n));
        R_.assign(k, ControlMatrixT::Zero(m, m));
        qv_.assign(k + 1, StateVectorT::Zero(n));
        rv_.assign(k, ControlVectorT::Zero(m));
        q_.assign(k + 1, 0.0);
        dx0_.setZero(n);
        clearConstraints();
    }
    int getNumberOfStages() const { return K_; }
    int stateDim() const { return stateDim_; }
    int controlDim() const { return controlDim_; }

    /**
     * @brief Fills every stage with the same data: dynamics (A, B, b), stage cost (Q, P, R, q, r)
     * and final cost (Q_f, q_f); x_ and u_ (the point linearised about) are set to zero, or to
     * the given (x, u) by the 12-argument form.
     */
    void setFromTimeInvariantLinearQuadraticProblem(
        const StateMatrixT& A, const StateControlMatrixT& B, const StateVectorT& b,
        const StateMatrixT& Q, const FeedbackMatrixT& P, const ControlMatrixT& R,
        const StateVectorT& q, const ControlVectorT& r, const StateMatrixT& Q_f,
        const StateVectorT& q_f) {
        // The stored linearisation point is zero. (A default argument StateVectorT() would be
        // an uninitialised vector for fixed sizes, indistinguishable from a given one.)
        setFromTimeInvariantLinearQuadraticProblem(A, B, b, Q, P, R, q, r, Q_f, q_f,
                                                   StateVectorT::Zero(stateDim_),
                                                   ControlVectorT::Zero(controlDim_));
    }
    //! The same, with the point (x, u) the problem was linearised about stored in x_, u_.
    void setFromTimeInvariantLinearQuadraticProblem(
        const StateMatrixT& A, const StateControlMatrixT& B, const StateVectorT& b,
        const StateMatrixT& Q, const FeedbackMatrixT& P, const ControlMatrixT& R,
        const StateVectorT& q, const ControlVectorT& r, const StateMatrixT& Q_f,
        const StateVectorT& q_f, const StateVectorT& x, const ControlVectorT& u) {
        const char* where = "LQOCProblem::setFromTimeInvariantLinearQuadraticProblem";
        const int n = stateDim_, m = controlDim_;
        core::checkShape(A, n, n, where, "A");
        core::checkShape(B, n, m, where, "B");
        core::checkSize(b, n, where, "b");
        core::checkShape(Q, n, n, where, "Q");
        core::checkShape(P, m, n, where, "P");
        core::checkShape(R, m, m, where, "R");
        core::checkSize(q, n, where, "q");
        core::checkSize(r, m, where, "r");
        core::checkShape(Q_f, n, n, where, "Q_f");
        core::checkSize(q_f, n, where, "q_f");
        core::checkSize(x, n, where, "x");
        core::checkSize(u, m, where, "u");
        for (int k = 0; k < K_; ++k) {
            const std::size_t i = static_cast<std::size_t>(k);
            A_[i] = A;
            B_[i] = B;
            b_[i] = b;
            Q_[i] = Q;
            P_[i] = P;
            R_[i] = R;
            qv_[i] = q;
            rv_[i] = r;
            q_[i] = 0.0;
            u_[i] = u;
        }
        for (auto& xk : x_)
            xk = x;
        Q_.back() = Q_f;
        qv_.back() = q_f;
        q_.back() = 0.0;
        verify();
    }

    /**
     * @brief Box bounds on the deviations: x_lb <= dx_k <= x_ub (k = 1..K) and u_lb <= du_k <=
     * u_ub (k = 0..K-1). Throws if a lower bound exceeds its upper bound. (Solved by the
     * constrained LQ solvers of a later issue; GNRiccatiSolver rejects constrained problems.)
     */
    void setBoxConstraints(const StateVectorT& x_lb, const StateVectorT& x_ub,
                           const ControlVectorT& u_lb, const ControlVectorT& u_ub) {
        const char* where = "LQOCProblem::setBoxConstraints";
        core::checkSize(x_lb, stateDim_, where, "x_lb");
        core::checkSize(x_ub, stateDim_, where, "x_ub");
        core::checkSize(u_lb, controlDim_, where, "u_lb");
        core::checkSize(u_ub, controlDim_, where, "u_ub");
        checkBounds(x_lb, x_ub, where, "state");
        checkBounds(u_lb, u_ub, where, "control");
        x_lb_.assign(static_cast<std::size_t>(K_ + 1), x_lb);
        x_ub_.assign(static_cast<std::size_t>(K_ + 1), x_ub);
        u_lb_.assign(static_cast<std::size_t>(K_), u_lb);
        u_ub_.assign(static_cast<std::size_t>(K_), u_ub);
        hasBoxConstraints_ = true;
    }
    /**
     * @brief General bounds d_lb <= C dx_k + D du_k <= d_ub at every stage (D unused at K).
     */
    void setGeneralConstraints(const Eigen::VectorXd& d_lb, const Eigen::VectorXd& d_ub,
                               const Eigen::MatrixXd& C, const Eigen::MatrixXd& D) {
        const char* where = "LQOCProblem::setGeneralConstraints";
        const Eigen::Index nc = d_lb.size();
        core::checkSize(d_ub, nc, where, "d_ub");
        core::checkShape(C, nc, stateDim_, where, "C");
        core::checkShape(D, nc, controlDim_, where, "D");
        core::checkFinite(C, where, "C");
        core::checkFinite(D, where, "D");
        checkBounds(d_lb, d_ub, where, "general constraint");
        d_lb_.assign(static_cast<std::size_t>(K_ + 1), d_lb);
        d_ub_.assign(static_cast<std::size_t>(K_ + 1), d_ub);
        C_.assign(static_cast<std::size_t>(K_ + 1), C);
        D_.assign(static_cast<std::size_t>(K_ + 1), D);
        hasGeneralConstraints_ = true;
    }
    void clearConstraints() {
        hasBoxConstraints_ = hasGeneralConstraints_ = false;
        x_lb_.clear();
        x_ub_.clear();
        u_lb_.clear();
        u_ub_.clear();
        d_lb_.clear();
        d_ub_.clear();
        C_.clear();
        D_.clear();
    }
    bool isBoxConstrained() const { return hasBoxConstraints_; }
    bool isGeneralConstrained() const { return hasGeneralConstraints_; }
    bool isConstrained() const { return hasBoxConstraints_ || hasGeneralConstraints_; }

    //! Checks sizes and finiteness of every stage; throws naming the stage and the member.
    void verify() const {
        const int n = stateDim_, m = controlDim_;
        for (int k = 0; k <= K_; ++k) {
            const std::size_t i = static_cast<std::size_t>(k);
            const std::string where = "LQOCProblem, stage " + std::to_string(k);
            core::checkShape(Q_[i], n, n, where.c_str(), "Q");
            core::checkFinite(Q_[i], where.c_str(), "Q");
            core::checkSize(qv_[i], n, where.c_str(), "q");
            core::checkFinite(qv_[i], where.c_str(), "q");
            if (k == K_)
                break;
            core::checkShape(A_[i], n, n, where.c_str(), "A");
            core::checkFinite(A_[i], where.c_str(), "A");
            core::checkShape(B_[i], n, m, where.c_str(), "B");
            core::checkFinite(B_[i], where.c_str(), "B");
            core::checkSize(b_[i], n, where.c_str(), "b");
            core::checkFinite(b_[i], where.c_str(), "b");
            core::checkShape(P_[i], m, n, where.c_str(), "P");
            core::checkFinite(P_[i], where.c_str(), "P");
            core::checkShape(R_[i], m, m, where.c_str(), "R");
            core::checkFinite(R_[i], where.c_str(), "R");
            core::checkSize(rv_[i], m, where.c_str(), "r");
            core::checkFinite(rv_[i], where.c_str(), "r");
        }
        core::checkSize(dx0_, n, "LQOCProblem", "dx0");
        core::checkFinite(dx0_, "LQOCProblem", "dx0");
    }

    // Stage data (see the class comment for the maths).
    std::vector<StateVectorT> x_;
    std::vector<ControlVectorT> u_;
    std::vector<StateMatrixT> A_;
    std::vector<StateControlMatrixT> B_;
    std::vector<StateVectorT> b_;
    std::vector<StateMatrixT> Q_;
    std::vector<FeedbackMatrixT> P_;
    std::vector<ControlMatrixT> R_;
    std::vector<StateVectorT> qv_;
    std::vector<ControlVectorT> rv_;
    std::vector<double> q_;
    StateVectorT dx0_;  //!< the initial deviation dx_0

    // Constraint data (empty unless set).
    std::vector<StateVectorT> x_lb_, x_ub_;
    std::vector<ControlVectorT> u_lb_, u_ub_;
    std::vector<Eigen::VectorXd> d_lb_, d_ub_;
    std::vector<Eigen::MatrixXd> C_, D_;

private:
    template <typename V>
    static void checkBounds(const V& lb, const V& ub, const char* where, const char* what) {
        for (Eigen::Index i = 0; i < lb.size(); ++i)
            if (std::isnan(lb(i)) || std::isnan(ub(i)) || lb(i) > ub(i)) {
                std::ostringstream os;
                os << where << ": infeasible " << what << " bounds at index " << i << ": lower "
                   << lb(i) << " > upper " << ub(i);
                throw ct::Error(os.str());
            }
    }

    int K_ = 0;
    int stateDim_, controlDim_;
    bool hasBoxConstraints_ = false, hasGeneralConstraints_ = false;
};

}  // namespace optcon
}  // namespace ct
