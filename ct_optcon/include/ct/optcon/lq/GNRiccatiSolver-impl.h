#pragma once

#include <sstream>

namespace ct {
namespace optcon {

template <int N, int M>
GNRiccatiSolver<N, M>::GNRiccatiSolver(const RiccatiRegularization& settings) {
    this->setRegularization(settings);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::allocateWorkspace() {
    const auto& p = *this->problem_;
    const int n = p.stateDim(), m = p.controlDim();
    const std::size_t K = static_cast<std::size_t>(p.getNumberOfStages());
    S_.assign(K + 1, StateMatrixT::Zero(n, n));
    sv_.assign(K + 1, StateVectorT::Zero(n));
    SA_.setZero(n, n);
    SB_.setZero(n, m);
    Sb_.setZero(n);
    H_.setZero(m, m);
    Hreg_.setZero(m, m);
    Hinv_.setZero(m, m);
    G_.setZero(m, n);
    HL_.setZero(m, n);
    g_.setZero(m);
    Hl_.setZero(m);
    // Factorising once here sizes the decompositions' storage, so solve() allocates nothing.
    Hreg_.setIdentity(m, m);
    llt_.compute(Hreg_);
    eig_.compute(Hreg_);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::regularize(int k) {
    const Eigen::Index m = H_.rows();
    if (this->regularization_.fixedHessianCorrection) {
        Hreg_ = H_;
        hessianShifted_ = this->regularization_.epsilon > 0.0;
        if (hessianShifted_)
            Hreg_.diagonal().array() += this->regularization_.epsilon;
        if (this->regularization_.recordSmallestEigenvalue) {
            eig_.compute(H_, Eigen::EigenvaluesOnly);
            this->smallestEigenvalue_ =
                std::min(this->smallestEigenvalue_, eig_.eigenvalues().minCoeff());
        }
    } else {
        eig_.compute(H_);
        const auto& lambda = eig_.eigenvalues();
        this->smallestEigenvalue_ = std::min(this->smallestEigenvalue_, lambda.minCoeff());
        const auto& V = eig_.eigenvectors();
        hessianShifted_ = lambda.minCoeff() < this->regularization_.epsilon;
        Hreg_.setZero();
        for (Eigen::Index i = 0; i < m; ++i) {
            const double l = std::max(lambda(i), this->regularization_.epsilon);
            Hreg_.noalias() += l * V.col(i) * V.col(i).transpose();
        }
    }
    llt_.compute(Hreg_);
    if (llt_.info() != Eigen::Success) {
        std::ostringstream os;
        os << "GNRiccatiSolver: the control Hessian R + B'SB at stage " << k
           << " is not positive definite; raise the regularisation epsilon (now "
           << this->regularization_.epsilon << ") or make R positive definite";
        throw ct::Error(os.str());
    }
}

template <int N, int M>
void GNRiccatiSolver<N, M>::solve() {
    beginBackwardPass();
    for (int k = this->problem_->getNumberOfStages() - 1; k >= 0; --k)
        backwardStage(k);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::beginBackwardPass() {
    if (!this->problem_)
        throw ct::Error("GNRiccatiSolver::solve: no problem set (call setProblem)");
    const auto& p = *this->problem_;
    if (p.isConstrained())
        throw ct::Error(
            "GNRiccatiSolver::solve: the LQ problem has constraints; the Riccati solver handles "
            "unconstrained problems only");
    const int K = p.getNumberOfStages();
    if (static_cast<int>(S_.size()) != K + 1 || S_[0].rows() != p.stateDim() ||
        (K > 0 && this->lv_[0].size() != p.controlDim()))
        throw ct::Error(
            "GNRiccatiSolver::solve: the problem changed size since setProblem; call setProblem "
            "again");
    this->smallestEigenvalue_ = std::numeric_limits<double>::infinity();
    predictedChange_ = 0.0;

    S_[K] = p.Q_[K];
    sv_[K] = p.qv_[K];
    if (K == 0)
        this->smallestEigenvalue_ = 0.0;
}

template <int N, int M>
void GNRiccatiSolver<N, M>::backwardStage(int k) {
    if (!this->problem_ || k < 0 || k >= this->problem_->getNumberOfStages())
        throw ct::Error("GNRiccatiSolver::backwardStage: stage " + std::to_string(k) +
                        " is not a stage of the problem (call setProblem and beginBackwardPass)");
    const auto& p = *this->problem_;
    {
        const std::size_t i = static_cast<std::size_t>(k);
        const auto& A = p.A_[i];
        const auto& B = p.B_[i];
        const auto& Snext = S_[i + 1];
        auto& L = this->L_[i];
        auto& lv = this->lv_[i];

        SA_.noalias() = Snext * A;
        SB_.noalias() = Snext * B;
        Sb_ = sv_[i + 1];
        Sb_.noalias() += Snext * p.b_[i];
        H_ = p.R_[i];
        H_.noalias() += B.transpose() * SB_;
        G_ = p.P_[i];
        G_.noalias() += B.transpose() * SA_;
        g_ = p.rv_[i];
        g_.noalias() += B.transpose() * Sb_;

        regularize(k);
        // Hreg^-1 once (m right-hand sides), then products: Eigen's triangular solve is slow for
        // the n columns of G at these sizes (a fifth of the stage's time with AVX-512).
        Hinv_.setIdentity();
        llt_.solveInPlace(Hinv_);
        L.noalias() = -Hinv_ * G_;
        lv.noalias() = -Hinv_ * g_;

        // S = Q + A'SA + L'HL + L'G + G'L. With L = -Hreg^-1 G the last three terms are
        // L'G + L'(H - Hreg)L, which is L'G alone when the regularisation left H unchanged. S is
        // symmetric: the lower triangle is mirrored into the upper one (without AVX-512 only the
        // lower triangle is computed).
        auto& S = S_[i];
        S = p.Q_[i];
        if (hessianShifted_) {
            HL_ = G_;
            HL_.noalias() += H_ * L;
            HL_.noalias() -= Hreg_ * L;
        }
        const FeedbackMatrixT& LG = hessianShifted_ ? HL_ : G_;
#if defined(__AVX512F__)
        // Eigen's triangular products lag its full GEMM with AVX-512: at n = 36, m = 12 the full
        // products take 10-12 us per stage against 14 us (SSE2: 29-34 us against 19-22 us).
        S.noalias() += A.transpose() * SA_;
        S.noalias() += L.transpose() * LG;
#else
        S.template triangularView<Eigen::Lower>() += A.transpose() * SA_;
        S.template triangularView<Eigen::Lower>() += L.transpose() * LG;
#endif
        for (Eigen::Index c = 1; c < S.cols(); ++c)
            for (Eigen::Index r = 0; r < c; ++r)
                S(r, c) = S(c, r);

        Hl_.noalias() = H_ * lv;
        auto& s = sv_[i];
        s = p.qv_[i];
        s.noalias() += A.transpose() * Sb_;
        s.noalias() += G_.transpose() * lv;
        g_ += Hl_;
        s.noalias() += L.transpose() * g_;
        // g_ now holds g + H lv: the model change is lv'(g + H lv / 2).
        predictedChange_ += lv.dot(g_) - 0.5 * lv.dot(Hl_);
    }
}

template <int N, int M>
void GNRiccatiSolver<N, M>::computeStatesAndControls() {
    if (!this->problem_)
        throw ct::Error("GNRiccatiSolver::computeStatesAndControls: no problem set");
    const auto& p = *this->problem_;
    const int K = p.getNumberOfStages();
    this->x_sol_[0] = p.dx0_;
    for (int k = 0; k < K; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        auto& du = this->u_sol_[i];
        du = this->lv_[i];
        du.noalias() += this->L_[i] * this->x_sol_[i];
        auto& dxNext = this->x_sol_[i + 1];
        dxNext = p.b_[i];
        dxNext.noalias() += p.A_[i] * this->x_sol_[i];
        dxNext.noalias() += p.B_[i] * du;
    }
}

}  // namespace optcon
}  // namespace ct
