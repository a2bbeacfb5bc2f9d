#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <ct/core/common/SmallProducts.h>

#include "LQOCSolver.h"
#include "SmallMatrixKernels.h"

namespace ct {
namespace optcon {

/**
 * @brief The Riccati recursion for an unconstrained LQOCProblem, O(K) in the horizon.
 *
 * Backward: S_K = Q_K, s_K = q_K; for k = K-1..0 with H = R + B'SB, G = P + B'SA,
 * g = r + B'(s + Sb): L = -H^-1 G, lv = -H^-1 g, S = Q + A'SA + L'HL + L'G + G'L,
 * s = q + A'(s + Sb) + G'lv + L'(g + H lv). Forward: du = lv + L dx, dx' = A dx + B du + b.
 * H is regularised as set in RiccatiRegularization. After setProblem, solve() and
 * computeStatesAndControls() allocate nothing. Constrained problems are rejected.
 * Usage: `GNRiccatiSolver<2, 1> s; s.setProblem(lq); s.solve(); s.computeStatesAndControls();`
 */
//! How GNRiccatiSolver forms its stage products. Auto takes the small-matrix kernels
//! (smallkernels::defaultIsa(): AVX-512, else AVX2 + FMA; AVX2 for n < 24 where the CPU has both)
//! where the CPU has them and n >= 12, Eigen's products otherwise; SmallMatrixKernels the kernels
//! of defaultIsa() at any size; Avx2Kernels and Avx512Kernels force one instruction set (for tests
//! and comparisons).
enum class RiccatiProducts { Auto, Eigen, SmallMatrixKernels, Avx2Kernels, Avx512Kernels };

template <int STATE_DIM, int CONTROL_DIM>
class GNRiccatiSolver : public LQOCSolver<STATE_DIM, CONTROL_DIM> {
public:
    using Base = LQOCSolver<STATE_DIM, CONTROL_DIM>;
    using typename Base::ControlVectorT;
    using typename Base::FeedbackMatrixT;
    using typename Base::StateVectorT;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;
    using StateControlMatrixT = Eigen::Matrix<double, STATE_DIM, CONTROL_DIM>;

    explicit GNRiccatiSolver(const RiccatiRegularization& settings = RiccatiRegularization());

    /**
     * Chooses the stage products (Auto by default). All give the same solution to rounding; a
     * choice of kernels this CPU does not run throws ct::Error naming the instruction set.
     */
    void setMatrixProducts(RiccatiProducts products);
    //! True when the backward pass of the current problem runs on the small-matrix kernels.
    bool usesSmallMatrixKernels() const { return useSmallKernels_; }
    //! The kernels the pass uses (their instruction set: smallMatrixKernels().isa()).
    const smallkernels::Kernels& smallMatrixKernels() const { return kernels_; }
    /**
     * The stabilised recursion: S = Q + L'P + P'L + L'RL + (A + BL)'S'(A + BL), a sum of positive
     * semidefinite terms, instead of Q + A'S'A - G'H^-1 G, whose cancellation loses precision when
     * H is ill-conditioned (the interior-point solver's barrier weights). About 1.4x the flops, on
     * the same products (kernels or Eigen). The same solution in exact arithmetic.
     */
    void setStabilizedRecursion(bool stabilized) { stabilized_ = stabilized; }
    bool usesStabilizedRecursion() const { return stabilized_; }

    void solve() override;
    /**
     * The backward pass stage by stage, for callers that produce the stages' data while it runs
     * (NLOptConSolver linearises ahead of it on other threads): beginBackwardPass() once the
     * final stage's data is in, then backwardStage(k) for k = K-1 down to 0. Together they are
     * solve().
     */
    bool supportsStagewiseBackwardPass() const override { return true; }
    void beginBackwardPass() override;
    void backwardStage(int k) override;
    /**
     * Repeats only the vector half of the last backward pass (s_k, lv_k) for new b_k, q_k, r_k,
     * with the matrices (A, B, Q, P, R) and the factorisations of the last solve(): O(n^2) a
     * stage instead of O(n^3). The interior-point solver's corrector step uses it.
     */
    void backwardVectorPass();
    void computeStatesAndControls() override;
    void computeFeedbackMatrices() override {}  // solve() computes L_k
    void compute_lv() override {}               // solve() computes lv_k

    //! The cost-to-go Hessians S_k and gradients s_k of the last solve().
    const std::vector<StateMatrixT>& getCostToGoHessians() const { return S_; }
    const std::vector<StateVectorT>& getCostToGoGradients() const { return sv_; }
    //! The predicted change of the LQ cost from the solution, sum_k lv_k'(g_k + H_k lv_k / 2).
    double getPredictedCostChange() const { return predictedChange_; }

protected:
    void allocateWorkspace() override;

private:
    void regularize();  // Hreg_ from H_
    [[noreturn]] void throwNotPositiveDefinite(int k) const;
    //! G + (H - Hreg) L, the factor of L' in S (G itself when H was not shifted).
    const FeedbackMatrixT& feedbackCostTerm(const FeedbackMatrixT& L);
    void stageGainsWithEigen(int k);  // H, G, g, L, lv of stage k
    void stageWithEigen(int k);
    void stabilizedStage(int k);
    void stageGainsWithKernels(int k);
    void stabilizedStageWithKernels(int k);
    void stabilizedStageVectors(int k);  // s_k, the model change of the stabilised stage
    void stageWithSmallKernels(int k);
    void keepHessianShift(int k);  // H - Hreg of stage k, for backwardVectorPass
    void chooseKernels(int n);     // kernels_ and useSmallKernels_ from products_

    // Below this state dimension Eigen's (fixed-size, unrolled) products are as fast.
    static constexpr int kSmallKernelsMinStateDim = 12;
    // Auto takes the AVX2 kernels below this state dimension where both instruction sets exist.
    static constexpr int kAvx512MinStateDim = 24;
    RiccatiProducts products_ = RiccatiProducts::Auto;
    bool useSmallKernels_ = false;
    smallkernels::Kernels kernels_{smallkernels::KernelIsa::Portable};
    bool stabilized_ = false;

    std::vector<StateMatrixT> S_;
    std::vector<StateVectorT> sv_;
    // Per-stage workspace, sized by allocateWorkspace.
    StateMatrixT SA_;
    StateControlMatrixT SB_;
    StateVectorT Sb_;
    ControlMatrixT H_, Hreg_;
    std::vector<ControlMatrixT> negHinv_;       // -Hreg^-1 of every stage
    std::vector<ControlMatrixT> hessianShift_;  // H - Hreg where stageShifted_
    std::vector<char> stageShifted_;
    StateVectorT wv_, Blv_;
    StateMatrixT At_, Acl_;  // A' (or (A + BL)'), A + BL; with B', L' for the kernels
    FeedbackMatrixT Bt_;
    StateControlMatrixT Lt_;
    ControlVectorT w_;
    std::vector<double> inverseWork_;
    bool hessianShifted_ = false;  // Hreg_ != H_ at the current stage
    FeedbackMatrixT G_, HL_;
    ControlVectorT g_, Hl_;
    Eigen::LLT<ControlMatrixT> llt_;
    Eigen::SelfAdjointEigenSolver<ControlMatrixT> eig_;
    double predictedChange_ = 0.0;
};

}  // namespace optcon
}  // namespace ct

#include "GNRiccatiSolver-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/Instantiations.cpp).
extern template class GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
