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
    negHinv_.assign(K, ControlMatrixT::Zero(m, m));
    hessianShift_.assign(K, ControlMatrixT::Zero(m, m));
    stageShifted_.assign(K, 0);
    wv_.setZero(n);
    Blv_.setZero(n);
    At_.setZero(n, n);
    Bt_.setZero(m, n);
    Lt_.setZero(n, m);
    Acl_.setZero(n, n);
    w_.setZero(m);
    inverseWork_.assign(static_cast<std::size_t>(smallkernels::invertWorkSize(m)), 0.0);
    chooseKernels(n);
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
void GNRiccatiSolver<N, M>::setMatrixProducts(RiccatiProducts products) {
    if (products == RiccatiProducts::SmallMatrixKernels && !smallkernels::available())
        throw ct::Error(
            "GNRiccatiSolver::setMatrixProducts: the small-matrix kernels need AVX2 or AVX-512, "
            "which this CPU does not have or CT_SMALL_KERNELS turned off (use Auto or Eigen)");
    if (products == RiccatiProducts::Avx2Kernels &&
        !smallkernels::supported(smallkernels::KernelIsa::Avx2))
        throw ct::Error(
            "GNRiccatiSolver::setMatrixProducts: Avx2Kernels, but this CPU has no AVX2 + FMA");
    if (products == RiccatiProducts::Avx512Kernels &&
        !smallkernels::supported(smallkernels::KernelIsa::Avx512))
        throw ct::Error(
            "GNRiccatiSolver::setMatrixProducts: Avx512Kernels, but this CPU has no AVX-512");
    products_ = products;
    if (this->problem_)
        allocateWorkspace();
}

template <int N, int M>
void GNRiccatiSolver<N, M>::chooseKernels(int n) {
    using smallkernels::KernelIsa;
    switch (products_) {
        case RiccatiProducts::Avx2Kernels:
            kernels_ = smallkernels::Kernels(KernelIsa::Avx2);
            useSmallKernels_ = true;
            break;
        case RiccatiProducts::Avx512Kernels:
            kernels_ = smallkernels::Kernels(KernelIsa::Avx512);
            useSmallKernels_ = true;
            break;
        case RiccatiProducts::SmallMatrixKernels:
            kernels_ = smallkernels::Kernels();
            useSmallKernels_ = kernels_.isa() != KernelIsa::Portable;
            if (!useSmallKernels_)  // CT_SMALL_KERNELS changed since setMatrixProducts
                throw ct::Error(
                    "GNRiccatiSolver: SmallMatrixKernels, but CT_SMALL_KERNELS turned them off");
            break;
        case RiccatiProducts::Eigen:
            kernels_ = smallkernels::Kernels();  // its triangle mirror only
            useSmallKernels_ = false;
            break;
        case RiccatiProducts::Auto: {
            KernelIsa isa = smallkernels::defaultIsa();
            // Below 24 rows a column is one full AVX-512 vector and a masked remainder, or less,
            // where AVX2 fills three full ones: AVX2 is then the faster (1.2x at n = 12).
            if (isa == KernelIsa::Avx512 && n < kAvx512MinStateDim &&
                smallkernels::supported(KernelIsa::Avx2))
                isa = KernelIsa::Avx2;
            kernels_ = smallkernels::Kernels(isa);
            useSmallKernels_ = isa != KernelIsa::Portable && n >= kSmallKernelsMinStateDim;
            break;
        }
    }
}

template <int N, int M>
void GNRiccatiSolver<N, M>::regularize() {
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
        // The floor leaves H as it is when its smallest eigenvalue is at least epsilon, which a
        // Cholesky factorisation of H - epsilon I shows for m^3/6 flops; the eigen-decomposition
        // (about 9 m^3 and the stage's largest cost at m = 4) runs only where that fails.
        if (!this->regularization_.recordSmallestEigenvalue) {
            Hreg_ = H_;
            Hreg_.diagonal().array() -= this->regularization_.epsilon;
            llt_.compute(Hreg_);
            if (llt_.info() == Eigen::Success) {
                Hreg_ = H_;
                hessianShifted_ = false;
                return;
            }
        }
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
}

template <int N, int M>
void GNRiccatiSolver<N, M>::throwNotPositiveDefinite(int k) const {
    std::ostringstream os;
    os << "GNRiccatiSolver: the control Hessian R + B'SB at stage " << k
       << " is not positive definite; raise the regularisation epsilon (now "
       << this->regularization_.epsilon << ") or make R positive definite";
    throw ct::Error(os.str());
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
    if (stabilized_ && useSmallKernels_)
        stabilizedStageWithKernels(k);
    else if (stabilized_)
        stabilizedStage(k);
    else if (useSmallKernels_)
        stageWithSmallKernels(k);
    else
        stageWithEigen(k);
}

template <int N, int M>
const typename GNRiccatiSolver<N, M>::FeedbackMatrixT& GNRiccatiSolver<N, M>::feedbackCostTerm(
    const FeedbackMatrixT& L) {
    if (!hessianShifted_)
        return G_;
    HL_ = G_;
    core::addProduct(HL_, H_, L);
    core::subtractProduct(HL_, Hreg_, L);
    return HL_;
}

template <int N, int M>
void GNRiccatiSolver<N, M>::stageGainsWithEigen(int k) {
    const auto& p = *this->problem_;
    const std::size_t i = static_cast<std::size_t>(k);
    const auto& A = p.A_[i];
    const auto& B = p.B_[i];
    const auto& Snext = S_[i + 1];
    auto& L = this->L_[i];
    auto& lv = this->lv_[i];

    core::assignProduct(SA_, Snext, A);
    core::assignProduct(SB_, Snext, B);
    Sb_ = sv_[i + 1];
    Sb_.noalias() += Snext * p.b_[i];
    H_ = p.R_[i];
    core::addProduct(H_, B.transpose(), SB_);
    G_ = p.P_[i];
    core::addProduct(G_, B.transpose(), SA_);
    g_ = p.rv_[i];
    g_.noalias() += B.transpose() * Sb_;

    regularize();
    llt_.compute(Hreg_);
    if (llt_.info() != Eigen::Success)
        throwNotPositiveDefinite(k);
    // -Hreg^-1 once (m right-hand sides), then products: Eigen's triangular solve is slow for the
    // n columns of G at these sizes (a fifth of the stage's time with AVX-512).
    auto& negHinv = negHinv_[i];
    negHinv.setIdentity();
    llt_.solveInPlace(negHinv);
    negHinv = -negHinv;
    core::assignProduct(L, negHinv, G_);
    lv.noalias() = negHinv * g_;
    keepHessianShift(k);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::stageWithEigen(int k) {
    stageGainsWithEigen(k);
    const auto& p = *this->problem_;
    const std::size_t i = static_cast<std::size_t>(k);
    const auto& A = p.A_[i];
    const auto& L = this->L_[i];
    const auto& lv = this->lv_[i];

    // S = Q + A'SA + L'HL + L'G + G'L. With L = -Hreg^-1 G the last three terms are
    // L'G + L'(H - Hreg)L, which is L'G alone when the regularisation left H unchanged. S is
    // symmetric: the lower triangle is mirrored into the upper one (without AVX-512 only the lower
    // triangle is computed by Eigen).
    auto& S = S_[i];
    S = p.Q_[i];
    const FeedbackMatrixT& LG = feedbackCostTerm(L);
    if constexpr (core::isSmallFixedProduct<StateMatrixT, StateMatrixT>()) {
        // Unrolled full products: at these sizes cheaper than a triangular GEMM's packing.
        core::addProduct(S, A.transpose(), SA_);
        core::addProduct(S, L.transpose(), LG);
    } else {
#if defined(__AVX512F__)
        // Eigen's triangular products lag its full GEMM with AVX-512: at n = 36, m = 12 the full
        // products take 10-12 us per stage against 14 us (SSE2: 29-34 us against 19-22 us).
        S.noalias() += A.transpose() * SA_;
        S.noalias() += L.transpose() * LG;
#else
        S.template triangularView<Eigen::Lower>() += A.transpose() * SA_;
        S.template triangularView<Eigen::Lower>() += L.transpose() * LG;
#endif
    }
    kernels_.mirrorLowerTriangle(static_cast<int>(S.rows()), S.data(), static_cast<int>(S.rows()));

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

template <int N, int M>
void GNRiccatiSolver<N, M>::stabilizedStage(int k) {
    stageGainsWithEigen(k);
    const auto& p = *this->problem_;
    const std::size_t i = static_cast<std::size_t>(k);
    const auto& A = p.A_[i];
    const auto& B = p.B_[i];
    const auto& L = this->L_[i];
    // The cost-to-go of the policy du = lv + L dx term by term (the Joseph form):
    // S = Q + L'P + P'L + L'RL + (A + BL)'S'(A + BL), a sum of positive semidefinite parts, so
    // that an ill-conditioned H (interior-point barrier weights) cannot make S indefinite
    // through the cancellation in A'S'A - G'H^-1 G.
    At_ = A;
    core::addProduct(At_, B, L);    // A + BL
    core::addProduct(SA_, SB_, L);  // S'(A + BL)
    auto& S = S_[i];
    S = p.Q_[i];
    core::addProduct(S, At_.transpose(), SA_);
    HL_ = p.P_[i];
    core::addProduct(HL_, 0.5 * p.R_[i], L);       // P + RL/2
    core::assignProduct(SA_, L.transpose(), HL_);  // L'P + L'RL/2
    S += SA_;
    S += SA_.transpose();
    stabilizedStageVectors(k);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::stabilizedStageVectors(int k) {
    // s = q + P'lv + L'(r + R lv + B'w) + A'w with w = s' + S'(b + B lv): the gradient of the
    // policy's cost-to-go. g_, SB_, Sb_, H_ hold the stage's r + B'(s' + S'b), S'B, s' + S'b and
    // R + B'S'B. r + R lv + B'w vanishes up to the regularisation; computed as written (not as
    // g + H lv), it also carries the rounding error of lv, which keeps the interior-point
    // corrections accurate when H is ill-conditioned.
    const auto& p = *this->problem_;
    const std::size_t i = static_cast<std::size_t>(k);
    const auto& L = this->L_[i];
    const auto& lv = this->lv_[i];
    Hl_.noalias() = H_ * lv;
    predictedChange_ += lv.dot(g_) + 0.5 * lv.dot(Hl_);
    wv_ = Sb_;
    wv_.noalias() += SB_ * lv;
    g_ = p.rv_[i];
    g_.noalias() += p.R_[i] * lv;
    g_.noalias() += p.B_[i].transpose() * wv_;
    auto& s = sv_[i];
    s = p.qv_[i];
    s.noalias() += p.P_[i].transpose() * lv;
    s.noalias() += L.transpose() * g_;
    s.noalias() += p.A_[i].transpose() * wv_;
}

template <int N, int M>
void GNRiccatiSolver<N, M>::stageGainsWithKernels(int k) {
    // The same recursion as stageWithEigen. The kernels multiply column-major operands as they
    // are (X Y), so A', B' and L' are copied once per stage (O(n^2) against the O(n^3) products),
    // and matrix-vector products are products with one column.
    const smallkernels::Kernels& sk = kernels_;
    const auto& p = *this->problem_;
    const std::size_t i = static_cast<std::size_t>(k);
    const auto& A = p.A_[i];
    const auto& B = p.B_[i];
    const auto& Snext = S_[i + 1];
    auto& L = this->L_[i];
    auto& lv = this->lv_[i];
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());

    sk.multiply(n, n, n, Snext.data(), n, A.data(), n, SA_.data(), n, false, false);
    sk.multiply(n, m, n, Snext.data(), n, B.data(), n, SB_.data(), n, false, false);
    sk.multiplyAdd(n, 1, n, Snext.data(), n, p.b_[i].data(), n, sv_[i + 1].data(), n, Sb_.data(), n,
                   false);
    sk.transpose(n, m, B.data(), n, Bt_.data(), m);
    sk.multiplyAdd(m, m, n, Bt_.data(), m, SB_.data(), n, p.R_[i].data(), m, H_.data(), m, false);
    sk.multiplyAdd(m, n, n, Bt_.data(), m, SA_.data(), n, p.P_[i].data(), m, G_.data(), m, false);
    sk.multiplyAdd(m, 1, n, Bt_.data(), m, Sb_.data(), n, p.rv_[i].data(), m, g_.data(), m, false);

    regularize();
    double* negHinv = negHinv_[i].data();
    if (!sk.invertPositiveDefinite(m, Hreg_.data(), m, -1.0, negHinv, m, inverseWork_.data()))
        throwNotPositiveDefinite(k);
    sk.multiply(m, n, m, negHinv, m, G_.data(), m, L.data(), m, false, false);
    sk.multiply(m, 1, m, negHinv, m, g_.data(), m, lv.data(), m, false, false);
    keepHessianShift(k);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::stabilizedStageWithKernels(int k) {
    // stabilizedStage on the kernels: the Joseph form's extra products (A + BL, S'BL, L'(P + RL/2))
    // are n^2 m each, against the n^3 of S'A and (A + BL)'S'(A + BL).
    const smallkernels::Kernels& sk = kernels_;
    stageGainsWithKernels(k);
    const auto& p = *this->problem_;
    const std::size_t i = static_cast<std::size_t>(k);
    const auto& A = p.A_[i];
    const auto& B = p.B_[i];
    const auto& L = this->L_[i];
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
    auto& S = S_[i];
    sk.multiplyAdd(n, n, m, B.data(), n, L.data(), m, A.data(), n, Acl_.data(), n, false);
    sk.multiply(n, n, m, SB_.data(), n, L.data(), m, SA_.data(), n, true, false);  // S'(A + BL)
    sk.transpose(n, n, Acl_.data(), n, At_.data(), n);
    sk.multiplyAdd(n, n, n, At_.data(), n, SA_.data(), n, p.Q_[i].data(), n, S.data(), n, true);
    sk.multiply(m, n, m, p.R_[i].data(), m, L.data(), m, HL_.data(), m, false, false);
    HL_ = p.P_[i] + 0.5 * HL_;  // P + RL/2
    sk.transpose(m, n, L.data(), m, Lt_.data(), n);
    sk.multiply(n, n, m, Lt_.data(), n, HL_.data(), m, Acl_.data(), n, false,
                false);  // L'(P+RL/2)
    for (int c = 0; c < n; ++c)
        for (int r = c; r < n; ++r)
            S(r, c) += Acl_(r, c) + Acl_(c, r);
    sk.mirrorLowerTriangle(n, S.data(), n);
    stabilizedStageVectors(k);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::stageWithSmallKernels(int k) {
    const smallkernels::Kernels& sk = kernels_;
    stageGainsWithKernels(k);
    const auto& p = *this->problem_;
    const std::size_t i = static_cast<std::size_t>(k);
    const auto& A = p.A_[i];
    const auto& L = this->L_[i];
    const auto& lv = this->lv_[i];
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(L.rows());

    // S = Q + A'SA + L'(G + (H - Hreg) L), lower triangle, then mirrored (see stageWithEigen).
    auto& S = S_[i];
    sk.transpose(n, n, A.data(), n, At_.data(), n);
    sk.transpose(m, n, L.data(), m, Lt_.data(), n);
    const double* LG = feedbackCostTerm(L).data();
    sk.multiplyAdd(n, n, n, At_.data(), n, SA_.data(), n, p.Q_[i].data(), n, S.data(), n, true);
    sk.multiply(n, n, m, Lt_.data(), n, LG, m, S.data(), n, true, true);
    sk.mirrorLowerTriangle(n, S.data(), n);

    // s = q + A'(s + Sb) + G'lv + L'(g + H lv) = q + A'(s + Sb) + L'(g + (H - Hreg) lv), as
    // G = -Hreg L.
    sk.multiply(m, 1, m, H_.data(), m, lv.data(), m, Hl_.data(), m, false, false);
    w_ = g_;
    if (hessianShifted_) {
        w_ += Hl_;
        w_.noalias() -= Hreg_ * lv;
    }
    auto& s = sv_[i];
    sk.multiplyAdd(n, 1, n, At_.data(), n, Sb_.data(), n, p.qv_[i].data(), n, s.data(), n, false);
    sk.multiply(n, 1, m, Lt_.data(), n, w_.data(), m, s.data(), n, true, false);
    predictedChange_ += lv.dot(g_) + 0.5 * lv.dot(Hl_);
}

template <int N, int M>
void GNRiccatiSolver<N, M>::keepHessianShift(int k) {
    const std::size_t i = static_cast<std::size_t>(k);
    stageShifted_[i] = hessianShifted_ ? 1 : 0;
    if (hessianShifted_)
        hessianShift_[i] = H_ - Hreg_;
}

template <int N, int M>
void GNRiccatiSolver<N, M>::backwardVectorPass() {
    if (!this->problem_)
        throw ct::Error("GNRiccatiSolver::backwardVectorPass: no problem set (call setProblem)");
    const auto& p = *this->problem_;
    const int K = p.getNumberOfStages();
    if (static_cast<int>(negHinv_.size()) != K)
        throw ct::Error(
            "GNRiccatiSolver::backwardVectorPass: the problem changed size since setProblem");
    predictedChange_ = 0.0;
    sv_[static_cast<std::size_t>(K)] = p.qv_[static_cast<std::size_t>(K)];
    for (int k = K - 1; k >= 0; --k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const auto& L = this->L_[i];
        auto& lv = this->lv_[i];
        // w = s' + S'b, g = r + B'w, lv = -Hreg^-1 g, s = q + A'w + L'(g + (H - Hreg) lv): the
        // vector half of the stage (see stageWithSmallKernels for the last identity).
        wv_ = sv_[i + 1];
        wv_.noalias() += S_[i + 1] * p.b_[i];
        g_ = p.rv_[i];
        g_.noalias() += p.B_[i].transpose() * wv_;
        lv.noalias() = negHinv_[i] * g_;
        auto& s = sv_[i];
        s = p.qv_[i];
        if (stabilized_) {
            // As stabilizedStageVectors: w = s' + S'(b + B lv), s = q + P'lv + L'(r + R lv + B'w)
            // + A'w.
            const double lvg = lv.dot(g_);
            Blv_.noalias() = p.B_[i] * lv;
            wv_.noalias() += S_[i + 1] * Blv_;
            g_ = p.rv_[i];
            g_.noalias() += p.R_[i] * lv;
            g_.noalias() += p.B_[i].transpose() * wv_;
            s.noalias() += p.P_[i].transpose() * lv;
            s.noalias() += L.transpose() * g_;
            s.noalias() += p.A_[i].transpose() * wv_;
            // lv'(g + H lv / 2) = lv'g / 2 + lv'(H - Hreg) lv / 2 (Hreg lv = -g).
            predictedChange_ += 0.5 * lvg;
            if (stageShifted_[i])
                predictedChange_ += 0.5 * lv.dot(hessianShift_[i] * lv);
            continue;
        }
        Hl_ = g_;
        if (stageShifted_[i])
            Hl_.noalias() += hessianShift_[i] * lv;
        s.noalias() += p.A_[i].transpose() * wv_;
        s.noalias() += L.transpose() * Hl_;
        // The model change lv'(g + H lv / 2) = lv'g / 2 + lv'(H - Hreg) lv / 2 (Hreg lv = -g).
        predictedChange_ += 0.5 * lv.dot(g_) + 0.5 * lv.dot(Hl_ - g_);
    }
}

template <int N, int M>
void GNRiccatiSolver<N, M>::computeStatesAndControls() {
    if (!this->problem_)
        throw ct::Error("GNRiccatiSolver::computeStatesAndControls: no problem set");
    this->rollOutPolicy();
}

}  // namespace optcon
}  // namespace ct
