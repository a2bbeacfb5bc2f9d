#pragma once

#include <cstdio>
#include <limits>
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
     * @brief Box bounds on the deviations: x_lb <= dx_k <= x_ub (k = 1..K; dx_0 is given, so its
     * bounds are not imposed) and u_lb <= du_k <= u_ub (k = 0..K-1), the same at every stage.
     * Infinite entries mean "no bound". Throws if a lower bound exceeds its upper bound or is NaN.
     * Solved by RiccatiIPMSolver; GNRiccatiSolver rejects constrained problems.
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
     * @brief Box bounds at every stage, all infinite (no bound) until the arrays x_lb_, x_ub_,
     * u_lb_, u_ub_ are written stage by stage (what the nonlinear solvers do every iteration).
     */
    void enableBoxConstraints() {
        const double inf = std::numeric_limits<double>::infinity();
        setBoxConstraints(StateVectorT::Constant(stateDim_, -inf),
                          StateVectorT::Constant(stateDim_, inf),
                          ControlVectorT::Constant(controlDim_, -inf),
                          ControlVectorT::Constant(controlDim_, inf));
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
        d_soft_Z_.clear();
        d_soft_z_.clear();
        hasGeneralConstraints_ = true;
    }
    /**
     * @brief General constraints with ngIntermediate rows at stages 0..K-1 and ngTerminal rows at
     * stage K, zero matrices and infinite bounds, to be written stage by stage (C_, D_, d_lb_,
     * d_ub_). Either count may be 0.
     */
    void enableGeneralConstraints(int ngIntermediate, int ngTerminal) {
        if (ngIntermediate < 0 || ngTerminal < 0)
            throw ct::Error("LQOCProblem::enableGeneralConstraints: negative constraint count (" +
                            std::to_string(ngIntermediate) + ", " + std::to_string(ngTerminal) +
                            ")");
        const double inf = std::numeric_limits<double>::infinity();
        const std::size_t K = static_cast<std::size_t>(K_);
        d_lb_.assign(K + 1, Eigen::VectorXd::Constant(ngIntermediate, -inf));
        d_ub_.assign(K + 1, Eigen::VectorXd::Constant(ngIntermediate, inf));
        C_.assign(K + 1, Eigen::MatrixXd::Zero(ngIntermediate, stateDim_));
        D_.assign(K + 1, Eigen::MatrixXd::Zero(ngIntermediate, controlDim_));
        d_lb_[K].setConstant(ngTerminal, -inf);
        d_ub_[K].setConstant(ngTerminal, inf);
        C_[K].setZero(ngTerminal, stateDim_);
        D_[K].setZero(ngTerminal, controlDim_);
        d_soft_Z_.clear();
        d_soft_z_.clear();
        hasGeneralConstraints_ = true;
    }
    /**
     * @brief Makes the box bounds soft: a violation v >= 0 of either bound of entry i costs
     * z_i v + Z_i v^2 / 2 instead of being forbidden; entries with Z_i = z_i = 0 stay hard. The
     * same weights at every stage (the arrays x_soft_Z_, ... may be written per stage). Requires
     * the box constraints to be set; Z, z must be finite and >= 0.
     */
    void setSoftBoxConstraints(const StateVectorT& x_Z, const StateVectorT& x_z,
                               const ControlVectorT& u_Z, const ControlVectorT& u_z) {
        const char* where = "LQOCProblem::setSoftBoxConstraints";
        if (!hasBoxConstraints_)
            throw ct::Error(std::string(where) + ": set the box constraints first");
        checkPenalty(x_Z, stateDim_, where, "x_Z");
        checkPenalty(x_z, stateDim_, where, "x_z");
        checkPenalty(u_Z, controlDim_, where, "u_Z");
        checkPenalty(u_z, controlDim_, where, "u_z");
        x_soft_Z_.assign(static_cast<std::size_t>(K_ + 1), x_Z);
        x_soft_z_.assign(static_cast<std::size_t>(K_ + 1), x_z);
        u_soft_Z_.assign(static_cast<std::size_t>(K_), u_Z);
        u_soft_z_.assign(static_cast<std::size_t>(K_), u_z);
    }
    /**
     * @brief Soft general constraints, as setSoftBoxConstraints; Z and z have one entry per row of
     * the intermediate stages' constraints, Z_f and z_f per row of the terminal stage's.
     */
    void setSoftGeneralConstraints(const Eigen::VectorXd& Z, const Eigen::VectorXd& z,
                                   const Eigen::VectorXd& Z_f, const Eigen::VectorXd& z_f) {
        const char* where = "LQOCProblem::setSoftGeneralConstraints";
        if (!hasGeneralConstraints_)
            throw ct::Error(std::string(where) + ": set the general constraints first");
        const std::size_t K = static_cast<std::size_t>(K_);
        checkPenalty(Z, d_lb_[0].size(), where, "Z");
        checkPenalty(z, d_lb_[0].size(), where, "z");
        checkPenalty(Z_f, d_lb_[K].size(), where, "Z_f");
        checkPenalty(z_f, d_lb_[K].size(), where, "z_f");
        d_soft_Z_.assign(K + 1, Z);
        d_soft_z_.assign(K + 1, z);
        d_soft_Z_[K] = Z_f;
        d_soft_z_[K] = z_f;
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
        x_soft_Z_.clear();
        x_soft_z_.clear();
        u_soft_Z_.clear();
        u_soft_z_.clear();
        d_soft_Z_.clear();
        d_soft_z_.clear();
    }
    bool hasSoftBoxConstraints() const { return !x_soft_Z_.empty(); }
    bool hasSoftGeneralConstraints() const { return !d_soft_Z_.empty(); }
    //! Rows of the general constraints at stage k (0 without general constraints).
    int getNumberOfGeneralConstraints(int k) const {
        return hasGeneralConstraints_ ? static_cast<int>(d_lb_[static_cast<std::size_t>(k)].size())
                                      : 0;
    }
    bool isBoxConstrained() const { return hasBoxConstraints_; }
    bool isGeneralConstrained() const { return hasGeneralConstraints_; }
    bool isConstrained() const { return hasBoxConstraints_ || hasGeneralConstraints_; }

    //! Checks sizes and finiteness of every stage; throws naming the stage and the member.
    void verify() const {
        for (int k = 0; k <= K_; ++k)
            verifyStage(k);
        verifyInitialState();
    }
    //! verify() for stage k alone (a stage-wise solver checks each stage as it comes).
    void verifyStage(int k) const {
        const int n = stateDim_, m = controlDim_;
        {
            const std::size_t i = static_cast<std::size_t>(k);
            // A stack buffer: verify() runs in every solve, which must not allocate.
            char where[48];
            std::snprintf(where, sizeof(where), "LQOCProblem, stage %d", k);
            core::checkShape(Q_[i], n, n, where, "Q");
            core::checkFinite(Q_[i], where, "Q");
            core::checkSize(qv_[i], n, where, "q");
            core::checkFinite(qv_[i], where, "q");
            if (k == K_)
                return;
            core::checkShape(A_[i], n, n, where, "A");
            core::checkFinite(A_[i], where, "A");
            core::checkShape(B_[i], n, m, where, "B");
            core::checkFinite(B_[i], where, "B");
            core::checkSize(b_[i], n, where, "b");
            core::checkFinite(b_[i], where, "b");
            core::checkShape(P_[i], m, n, where, "P");
            core::checkFinite(P_[i], where, "P");
            core::checkShape(R_[i], m, m, where, "R");
            core::checkFinite(R_[i], where, "R");
            core::checkSize(rv_[i], m, where, "r");
            core::checkFinite(rv_[i], where, "r");
        }
    }
    void verifyInitialState() const {
        core::checkSize(dx0_, stateDim_, "LQOCProblem", "dx0");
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

    // Constraint data (empty unless set): bounds on the deviations, infinite where there is none.
    std::vector<StateVectorT> x_lb_, x_ub_;
    std::vector<ControlVectorT> u_lb_, u_ub_;
    std::vector<Eigen::VectorXd> d_lb_, d_ub_;
    std::vector<Eigen::MatrixXd> C_, D_;
    // Soft-constraint penalties (empty: all hard): quadratic Z and linear z weights on a violation.
    std::vector<StateVectorT> x_soft_Z_, x_soft_z_;
    std::vector<ControlVectorT> u_soft_Z_, u_soft_z_;
    std::vector<Eigen::VectorXd> d_soft_Z_, d_soft_z_;

private:
    template <typename V>
    static void checkPenalty(const V& w, Eigen::Index size, const char* where, const char* what) {
        core::checkSize(w, size, where, what);
        for (Eigen::Index i = 0; i < w.size(); ++i)
            if (!(w(i) >= 0.0) || !std::isfinite(w(i))) {
                std::ostringstream os;
                os << where << ": soft-constraint weight " << what << "(" << i
                   << ") must be finite and >= 0, got " << w(i);
                throw ct::Error(os.str());
            }
    }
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
