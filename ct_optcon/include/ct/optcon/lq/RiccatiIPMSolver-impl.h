#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>
#include <utility>

#include "SmallMatrixKernels.h"

namespace ct {
namespace optcon {

namespace ipm_detail {
constexpr double kInf = std::numeric_limits<double>::infinity();

//! Swaps the dynamics matrices (A, B) of two problems for the lifetime of the guard, so that the
//! Newton systems use the user's arrays without copying them; restored on every exit.
template <typename ProblemT>
class DynamicsSwap {
public:
    DynamicsSwap(ProblemT& a, ProblemT& b) : a_(a), b_(b) { swap(); }
    ~DynamicsSwap() { swap(); }
    DynamicsSwap(const DynamicsSwap&) = delete;
    DynamicsSwap& operator=(const DynamicsSwap&) = delete;

private:
    void swap() {
        a_.A_.swap(b_.A_);
        a_.B_.swap(b_.B_);
    }
    ProblemT &a_, &b_;
};
}  // namespace ipm_detail

template <int N, int M>
RiccatiIPMSolver<N, M>::RiccatiIPMSolver(const RiccatiIPMSettings& settings) {
    configure(settings);
    // The barrier weights make the Newton systems' H ill-conditioned near the solution.
    riccati_.setStabilizedRecursion(true);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::configure(const RiccatiIPMSettings& settings) {
    settings.validate();
    settings_ = settings;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::setRegularization(const RiccatiRegularization& settings) {
    Base::setRegularization(settings);
    riccati_.setRegularization(settings);
}

template <int N, int M>
bool RiccatiIPMSolver<N, M>::structureChanged() const {
    const auto& p = *this->problem_;
    const int K = p.getNumberOfStages();
    if (static_cast<int>(generalRows_.size()) != K + 1 || hadBox_ != p.isBoxConstrained() ||
        !inner_ || inner_->getNumberOfStages() != K)
        return true;
    for (int k = 0; k <= K; ++k)
        if (generalRows_[static_cast<std::size_t>(k)] != p.getNumberOfGeneralConstraints(k))
            return true;
    return false;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::allocateWorkspace() {
    const auto& p = *this->problem_;
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    const std::size_t Ks = static_cast<std::size_t>(K);
    inner_ = std::make_shared<ProblemT>(K, n, m);
    riccati_.setRegularization(this->regularization_);
    riccati_.setProblem(inner_);

    hadBox_ = p.isBoxConstrained();
    generalRows_.assign(Ks + 1, 0);
    rowBegin_.assign(Ks + 2, 0);
    int maxGeneral = 0;
    for (int k = 0; k <= K; ++k) {
        const int ng = p.getNumberOfGeneralConstraints(k);
        generalRows_[static_cast<std::size_t>(k)] = ng;
        maxGeneral = std::max(maxGeneral, ng);
        rowBegin_[static_cast<std::size_t>(k) + 1] =
            rowBegin_[static_cast<std::size_t>(k)] + n + (k < K ? m : 0) + ng;
    }
    numRows_ = rowBegin_.back();
    const Eigen::Index R = numRows_;
    for (Eigen::VectorXd* v : {&lb_, &ub_, &softZ_, &softz_, &y_, &dy_, &weight_, &coefficient_,
                               &hasLower_, &hasUpper_, &isSoft_})
        v->setZero(R);
    for (int side = 0; side < 2; ++side)
        for (Eigen::VectorXd* v :
             {&t_[side], &lam_[side], &s_[side], &ls_[side], &dt_[side], &dlam_[side], &ds_[side],
              &dls_[side], &dtAff_[side], &dlamAff_[side], &dsAff_[side], &dlsAff_[side],
              &rc_[side], &rcs_[side]})
            v->setZero(R);
    pi_.assign(Ks, StateVectorT::Zero(n));
    dynamicsResidual_.assign(Ks, StateVectorT::Zero(n));
    rx_.assign(Ks + 1, StateVectorT::Zero(n));
    ru_.assign(Ks, ControlVectorT::Zero(m));
    dpi_.setZero(n);
    WC_.setZero(n, maxGeneral);  // C'W
    WD_.setZero(m, maxGeneral);  // D'W
    gtmp_.setZero(maxGeneral);
    solvedDx0_.setZero(n);
    haveSolution_ = false;
    status_ = IPMStatus::NOT_SOLVED;
    iterations_ = 0;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::fail(IPMStatus status, const std::string& what) {
    status_ = status;
    std::ostringstream os;
    os << "RiccatiIPMSolver: " << what << " (" << toString(status) << " after " << iterations_
       << " iterations; residuals: stationarity " << residuals_.stationarity << ", equality "
       << residuals_.equality << ", inequality " << residuals_.inequality << ", complementarity "
       << residuals_.complementarity << ")";
    throw ct::Error(os.str());
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::loadBounds() {
    for (int k = 0; k <= this->problem_->getNumberOfStages(); ++k)
        loadStageBounds(k);
    countPairs();
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::countPairs() {
    double pairs = 0.0;
    for (Eigen::Index r = 0; r < numRows_; ++r)
        pairs += (hasLower_(r) + hasUpper_(r)) * (isSoft_(r) != 0.0 ? 2.0 : 1.0);
    numPairs_ = static_cast<int>(pairs);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::loadStageBounds(int k) {
    const auto& p = *this->problem_;
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    const bool box = p.isBoxConstrained();
    const bool softBox = p.hasSoftBoxConstraints(), softGeneral = p.hasSoftGeneralConstraints();
    auto setRow = [&](int r, double lo, double hi, double Z, double z, int stage, const char* kind,
                      int index) {
        if (std::isnan(lo) || std::isnan(hi) || lo > hi || lo == ipm_detail::kInf ||
            hi == -ipm_detail::kInf) {
            std::ostringstream os;
            os << "infeasible " << kind << " bounds at stage " << stage << ", index " << index
               << ": lower " << lo << ", upper " << hi;
            fail(IPMStatus::INFEASIBLE, os.str());
        }
        if (!(Z >= 0.0) || !(z >= 0.0) || !std::isfinite(Z) || !std::isfinite(z)) {
            std::ostringstream os;
            os << "soft-constraint weights of the " << kind << " bound at stage " << stage
               << ", index " << index << " must be finite and >= 0, got Z = " << Z << ", z = " << z;
            throw ct::Error("RiccatiIPMSolver: " + os.str());
        }
        lb_(r) = lo;
        ub_(r) = hi;
        hasLower_(r) = std::isfinite(lo) ? 1.0 : 0.0;
        hasUpper_(r) = std::isfinite(hi) ? 1.0 : 0.0;
        const bool soft = Z > 0.0 || z > 0.0;
        isSoft_(r) = soft ? 1.0 : 0.0;
        softZ_(r) = soft ? Z : 0.0;
        softz_(r) = soft ? z : 0.0;
    };
    {
        const std::size_t i = static_cast<std::size_t>(k);
        int r = rowBegin(k);
        for (int j = 0; j < n; ++j, ++r) {
            if (box && k > 0)
                setRow(r, p.x_lb_[i](j), p.x_ub_[i](j), softBox ? p.x_soft_Z_[i](j) : 0.0,
                       softBox ? p.x_soft_z_[i](j) : 0.0, k, "state", j);
            else
                setRow(r, -ipm_detail::kInf, ipm_detail::kInf, 0.0, 0.0, k, "state", j);
        }
        if (k < K)
            for (int j = 0; j < m; ++j, ++r) {
                if (box)
                    setRow(r, p.u_lb_[i](j), p.u_ub_[i](j), softBox ? p.u_soft_Z_[i](j) : 0.0,
                           softBox ? p.u_soft_z_[i](j) : 0.0, k, "control", j);
                else
                    setRow(r, -ipm_detail::kInf, ipm_detail::kInf, 0.0, 0.0, k, "control", j);
            }
        const int ng = generalRows_[i];
        if (ng > 0) {
            char where[48];  // a stack buffer: solve() must not allocate
            std::snprintf(where, sizeof(where), "RiccatiIPMSolver, stage %d", k);
            core::checkShape(p.C_[i], ng, n, where, "C");
            core::checkShape(p.D_[i], ng, m, where, "D");
            core::checkFinite(p.C_[i], where, "C");
            if (k < K)
                core::checkFinite(p.D_[i], where, "D");
            core::checkSize(p.d_ub_[i], ng, where, "d_ub");
            if (softGeneral) {
                core::checkSize(p.d_soft_Z_[i], ng, where, "soft Z");
                core::checkSize(p.d_soft_z_[i], ng, where, "soft z");
            }
        }
        for (int l = 0; l < ng; ++l, ++r)
            setRow(r, p.d_lb_[i](l), p.d_ub_[i](l), softGeneral ? p.d_soft_Z_[i](l) : 0.0,
                   softGeneral ? p.d_soft_z_[i](l) : 0.0, k, "general constraint", l);
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::stageRowValues(int k) {
    const auto& p = *this->problem_;
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    const std::size_t i = static_cast<std::size_t>(k);
    const int r0 = rowBegin(k);
    y_.segment(r0, n) = this->x_sol_[i];
    int r = r0 + n;
    if (k < K) {
        y_.segment(r, m) = this->u_sol_[i];
        r += m;
    }
    const int ng = generalRows_[i];
    if (ng > 0) {
        auto yg = y_.segment(r, ng);
        yg.noalias() = p.C_[i] * this->x_sol_[i];
        if (k < K)
            yg.noalias() += p.D_[i] * this->u_sol_[i];
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::initializeIterate(bool warm) {
    resetPrimalDual(warm);
    for (int k = 0; k <= this->problem_->getNumberOfStages(); ++k)
        initializeStage(k, warm);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::resetPrimalDual(bool warm) {
    if (warm)
        return;
    for (auto& x : this->x_sol_)
        x.setZero();
    for (auto& u : this->u_sol_)
        u.setZero();
    for (auto& pi : pi_)
        pi.setZero();
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::initializeStage(int k, bool warm) {
    if (k == 0)
        this->x_sol_[0] = this->problem_->dx0_;
    stageRowValues(k);
    const double v0 = settings_.initialValue, floor = settings_.warmStartFloor;
    for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const Eigen::VectorXd& active = side == 0 ? hasLower_ : hasUpper_;
        for (Eigen::Index r = rowBegin(k); r < rowBegin(k + 1); ++r) {
            if (active(r) == 0.0) {
                t_[side](r) = 1.0;
                lam_[side](r) = s_[side](r) = ls_[side](r) = 0.0;
                continue;
            }
            const bool soft = isSoft_(r) != 0.0;
            if (warm) {
                t_[side](r) = std::max(t_[side](r), floor);
                lam_[side](r) = std::max(lam_[side](r), floor);
                s_[side](r) = soft ? std::max(s_[side](r), floor) : 0.0;
                ls_[side](r) = soft ? std::max(ls_[side](r), floor) : 0.0;
            } else {
                const double bound = side == 0 ? lb_(r) : -ub_(r);
                s_[side](r) = soft ? v0 : 0.0;
                ls_[side](r) = soft ? v0 : 0.0;
                t_[side](r) = std::max(sign * y_(r) - bound + s_[side](r), v0);
                // lam t = v0^2 for every bound: a far bound starts with a small multiplier.
                lam_[side](r) = v0 * v0 / t_[side](r);
            }
        }
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::condense(bool corrector, double sigmaMu) {
    condenseRows(0, numRows_, corrector, sigmaMu);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::condenseRows(int begin, int end, bool corrector, double sigmaMu) {
    weight_.segment(begin, end - begin).setZero();
    coefficient_.segment(begin, end - begin).setZero();
    for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const Eigen::VectorXd& active = side == 0 ? hasLower_ : hasUpper_;
        for (Eigen::Index r = begin; r < end; ++r) {
            if (active(r) == 0.0)
                continue;
            const double bound = side == 0 ? lb_(r) : -ub_(r);
            const double t = t_[side](r), lam = lam_[side](r);
            const double s = s_[side](r);
            // Complementarity targets: the predictor aims at lam t = 0, the corrector at
            // sigma mu minus the predictor's second-order term (Mehrotra).
            const double rc =
                corrector ? sigmaMu - lam * t - dtAff_[side](r) * dlamAff_[side](r) : -lam * t;
            const double rp = sign * y_(r) - bound + s - t;
            const double W = lam / t;
            // The multiplier step is dlam = beta - W_eff sign G dz; beta enters the gradient.
            double Weff = W, beta;
            rc_[side](r) = rc;
            if (isSoft_(r) != 0.0) {
                const double ls = ls_[side](r);
                const double rcs =
                    corrector ? sigmaMu - ls * s - dsAff_[side](r) * dlsAff_[side](r) : -ls * s;
                rcs_[side](r) = rcs;
                const double Ws = ls / s, Z = softZ_(r);
                const double rs = softz_(r) + Z * s - lam - ls;
                const double D = Z + W + Ws;
                const double a = -rs + rc / t + rcs / s - W * rp;
                Weff = W * (Z + Ws) / D;
                beta = rc / t - W * rp - W * a / D;
            } else {
                beta = rc / t - W * rp;
            }
            weight_(r) += Weff;
            coefficient_(r) -= sign * beta;
        }
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::assembleMatrices() {
    for (int k = 0; k <= this->problem_->getNumberOfStages(); ++k)
        assembleStageMatrices(k);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::assembleStageMatrices(int k) {
    const auto& p = *this->problem_;
    auto& q = *inner_;
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    {
        const std::size_t i = static_cast<std::size_t>(k);
        const int r0 = rowBegin(k), ng = generalRows_[i];
        q.Q_[i] = p.Q_[i];
        q.Q_[i].diagonal() += weight_.segment(r0, n);
        if (k < K) {
            q.R_[i] = p.R_[i];
            q.R_[i].diagonal() += weight_.segment(r0 + n, m);
            q.P_[i] = p.P_[i];
        }
        if (ng > 0) {
            const int rg = r0 + n + (k < K ? m : 0);
            const auto w = weight_.segment(rg, ng);
            // C'W and D'W (n x ng, m x ng) once; the rank-ng updates of Q, P, R are then plain
            // products, which Eigen's blocked GEMM does slowly at these sizes (its packing costs
            // more than the flops): the small-matrix kernels where the Riccati pass uses them,
            // else coefficient-wise lazy products.
            auto CtW = WC_.leftCols(ng);
            CtW.noalias() = p.C_[i].transpose() * w.asDiagonal();
            auto DtW = WD_.leftCols(ng);
            if (k < K)
                DtW.noalias() = p.D_[i].transpose() * w.asDiagonal();
            if (riccati_.usesSmallMatrixKernels()) {
                const int ldw = static_cast<int>(WC_.rows()), ldd = static_cast<int>(WD_.rows());
                const smallkernels::Kernels& kernels = riccati_.smallMatrixKernels();
                kernels.multiply(n, n, ng, CtW.data(), ldw, p.C_[i].data(), ng, q.Q_[i].data(), n,
                                 true, false);
                if (k < K) {
                    kernels.multiply(m, n, ng, DtW.data(), ldd, p.C_[i].data(), ng, q.P_[i].data(),
                                     m, true, false);
                    kernels.multiply(m, m, ng, DtW.data(), ldd, p.D_[i].data(), ng, q.R_[i].data(),
                                     m, true, false);
                }
            } else {
                q.Q_[i].noalias() += CtW.lazyProduct(p.C_[i]);
                if (k < K) {
                    q.P_[i].noalias() += DtW.lazyProduct(p.C_[i]);
                    q.R_[i].noalias() += DtW.lazyProduct(p.D_[i]);
                }
            }
        }
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::assembleVectors() {
    // The Newton step in deviations: gradients are the stationarity residuals (rx_, ru_) plus the
    // bounds' terms, the dynamics' offsets are minus their residuals, dx_0 is what is missing.
    for (int k = 0; k <= this->problem_->getNumberOfStages(); ++k)
        assembleStageVectors(k);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::assembleStageVectors(int k) {
    const auto& p = *this->problem_;
    auto& q = *inner_;
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    if (k == 0)
        q.dx0_ = p.dx0_ - this->x_sol_[0];
    {
        const std::size_t i = static_cast<std::size_t>(k);
        const int r0 = rowBegin(k), ng = generalRows_[i];
        q.qv_[i] = rx_[i] + coefficient_.segment(r0, n);
        if (k < K) {
            q.rv_[i] = ru_[i] + coefficient_.segment(r0 + n, m);
            q.b_[i] = -dynamicsResidual_[i];
        }
        if (ng > 0) {
            const int rg = r0 + n + (k < K ? m : 0);
            const auto c = coefficient_.segment(rg, ng);
            q.qv_[i].noalias() += p.C_[i].transpose() * c;
            if (k < K)
                q.rv_[i].noalias() += p.D_[i].transpose() * c;
        }
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::recoverSteps(bool corrector) {
    const auto& p = *this->problem_;
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    const auto& xs = riccati_.getSolutionState();
    const auto& us = riccati_.getSolutionControl();
    // dy = G dz, the change of every row value along the step.
    for (int k = 0; k <= K; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        const int r0 = rowBegin(k), ng = generalRows_[i];
        dy_.segment(r0, n) = xs[i];
        int r = r0 + n;
        if (k < K) {
            dy_.segment(r, m) = us[i];
            r += m;
        }
        if (ng > 0) {
            auto d = dy_.segment(r, ng);
            d.noalias() = p.C_[i] * xs[i];
            if (k < K)
                d.noalias() += p.D_[i] * us[i];
        }
    }
    for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const Eigen::VectorXd& active = side == 0 ? hasLower_ : hasUpper_;
        Eigen::VectorXd& dt = corrector ? dt_[side] : dtAff_[side];
        Eigen::VectorXd& dlam = corrector ? dlam_[side] : dlamAff_[side];
        Eigen::VectorXd& ds = corrector ? ds_[side] : dsAff_[side];
        Eigen::VectorXd& dls = corrector ? dls_[side] : dlsAff_[side];
        for (Eigen::Index r = 0; r < numRows_; ++r) {
            if (active(r) == 0.0) {
                dt(r) = dlam(r) = ds(r) = dls(r) = 0.0;
                continue;
            }
            const double bound = side == 0 ? lb_(r) : -ub_(r);
            const double t = t_[side](r), lam = lam_[side](r), s = s_[side](r);
            const double rc = rc_[side](r);
            const double rp = sign * y_(r) - bound + s - t;
            const double W = lam / t;
            const double sdy = sign * dy_(r);
            if (isSoft_(r) != 0.0) {
                const double ls = ls_[side](r), Z = softZ_(r), Ws = ls / s;
                const double rs = softz_(r) + Z * s - lam - ls;
                const double rcs = rcs_[side](r);
                const double D = Z + W + Ws;
                const double a = -rs + rc / t + rcs / s - W * rp;
                ds(r) = (a - W * sdy) / D;
                dls(r) = rcs / s - Ws * ds(r);
            } else {
                ds(r) = dls(r) = 0.0;
            }
            dt(r) = sdy + rp + ds(r);
            dlam(r) = rc / t - W * dt(r);
        }
    }
}

template <int N, int M>
double RiccatiIPMSolver<N, M>::maxStep() const {
    // The largest alpha <= 1 keeping t, lam, s, ls >= 0 along the (corrector) step; entries of
    // inactive bounds have zero steps and never limit it.
    double alpha = 1.0;
    auto limit = [&](const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
        for (Eigen::Index r = 0; r < v.size(); ++r)
            if (dv(r) < 0.0)
                alpha = std::min(alpha, -v(r) / dv(r));
    };
    for (int side = 0; side < 2; ++side) {
        limit(t_[side], dt_[side]);
        limit(lam_[side], dlam_[side]);
        limit(s_[side], ds_[side]);
        limit(ls_[side], dls_[side]);
    }
    return alpha;
}

template <int N, int M>
double RiccatiIPMSolver<N, M>::complementarityAfter(double alpha) const {
    if (numPairs_ == 0)
        return 0.0;
    double sum = 0.0;
    for (int side = 0; side < 2; ++side)
        for (Eigen::Index r = 0; r < numRows_; ++r) {
            sum += (t_[side](r) + alpha * dtAff_[side](r)) *
                   (lam_[side](r) + alpha * dlamAff_[side](r));
            sum +=
                (s_[side](r) + alpha * dsAff_[side](r)) * (ls_[side](r) + alpha * dlsAff_[side](r));
        }
    return sum / numPairs_;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::takeStep(double alpha) {
    const int K = this->problem_->getNumberOfStages();
    const auto& dx = riccati_.getSolutionState();
    const auto& du = riccati_.getSolutionControl();
    const auto& S = riccati_.getCostToGoHessians();
    const auto& sv = riccati_.getCostToGoGradients();
    for (int k = 0; k <= K; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        this->x_sol_[i].noalias() += alpha * dx[i];
        if (k < K) {
            this->u_sol_[i].noalias() += alpha * du[i];
            // The Newton system's costate, S_{k+1} dx_{k+1} + s_{k+1}, is the step of the
            // dynamics' multiplier.
            dpi_ = sv[i + 1];
            dpi_.noalias() += S[i + 1] * dx[i + 1];
            pi_[i].noalias() += alpha * dpi_;
        }
    }
    y_ += alpha * dy_;
    for (int side = 0; side < 2; ++side) {
        t_[side] += alpha * dt_[side];
        lam_[side] += alpha * dlam_[side];
        s_[side] += alpha * ds_[side];
        ls_[side] += alpha * dls_[side];
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::computeLinearResiduals() {
    linearStationarity_ = residuals_.equality = 0.0;
    for (int k = 0; k <= this->problem_->getNumberOfStages(); ++k)
        stageLinearResiduals(k);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::stageLinearResiduals(int k) {
    const auto& p = *this->problem_;
    const auto& dyn = *inner_;  // holds A and B while solve() runs
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    const auto& x = this->x_sol_;
    const auto& u = this->u_sol_;
    // The bound multipliers enter the stationarity as -G'(lam_l - lam_u); gtmp_ holds the
    // general rows' differences. rx_, ru_ keep the stationarity residuals of every stage; the
    // maxima accumulate into linearStationarity_ and residuals_.equality.
    double stat = linearStationarity_, eq = residuals_.equality;
    if (k == 0 && n > 0)
        eq = std::max(eq, (x[0] - p.dx0_).cwiseAbs().maxCoeff());
    {
        const std::size_t i = static_cast<std::size_t>(k);
        const int r0 = rowBegin(k), ng = generalRows_[i];
        const int rg = r0 + n + (k < K ? m : 0);
        auto& rx = rx_[i];
        rx = p.qv_[i];
        rx.noalias() += p.Q_[i] * x[i];
        rx -= (lam_[0].segment(r0, n) - lam_[1].segment(r0, n));
        auto g = gtmp_.head(ng);
        if (ng > 0) {
            g = lam_[0].segment(rg, ng) - lam_[1].segment(rg, ng);
            rx.noalias() -= p.C_[i].transpose() * g;
        }
        if (k > 0)
            rx -= pi_[i - 1];
        if (k < K) {
            rx.noalias() += p.P_[i].transpose() * u[i];
            rx.noalias() += dyn.A_[i].transpose() * pi_[i];
            auto& ru = ru_[i];
            ru = p.rv_[i];
            ru.noalias() += p.R_[i] * u[i];
            ru.noalias() += p.P_[i] * x[i];
            ru.noalias() += dyn.B_[i].transpose() * pi_[i];
            ru -= (lam_[0].segment(r0 + n, m) - lam_[1].segment(r0 + n, m));
            if (ng > 0)
                ru.noalias() -= p.D_[i].transpose() * g;
            if (m > 0)
                stat = std::max(stat, ru.cwiseAbs().maxCoeff());
            // Dynamics: x_{k+1} - A x_k - B u_k - b.
            auto& e = dynamicsResidual_[i];
            e = x[i + 1] - p.b_[i];
            e.noalias() -= dyn.A_[i] * x[i];
            e.noalias() -= dyn.B_[i] * u[i];
            if (n > 0)
                eq = std::max(eq, e.cwiseAbs().maxCoeff());
        }
        // Stage 0's state is fixed by dx_0 (whose multiplier absorbs its stationarity).
        if (k > 0 && n > 0)
            stat = std::max(stat, rx.cwiseAbs().maxCoeff());
    }
    linearStationarity_ = stat;
    residuals_.equality = eq;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::scaleLinearResiduals(double factor) {
    // The stationarity and dynamics residuals are linear in the iterate and the Newton step
    // solves them exactly: a step of length alpha leaves (1 - alpha) of them (no matrix products).
    for (auto& r : rx_)
        r *= factor;
    for (auto& r : ru_)
        r *= factor;
    for (auto& e : dynamicsResidual_)
        e *= factor;
    linearStationarity_ *= factor;
    residuals_.equality *= factor;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::computeRowResiduals() {
    double stat = linearStationarity_, ineq = 0.0, comp = 0.0;
    for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const Eigen::VectorXd& active = side == 0 ? hasLower_ : hasUpper_;
        for (Eigen::Index r = 0; r < numRows_; ++r) {
            if (active(r) == 0.0)
                continue;
            const double bound = side == 0 ? lb_(r) : -ub_(r);
            ineq = std::max(ineq, std::abs(sign * y_(r) - bound + s_[side](r) - t_[side](r)));
            comp += lam_[side](r) * t_[side](r);
            if (isSoft_(r) != 0.0) {
                comp += ls_[side](r) * s_[side](r);
                stat = std::max(stat, std::abs(softz_(r) + softZ_(r) * s_[side](r) - lam_[side](r) -
                                               ls_[side](r)));
            }
        }
    }
    residuals_.stationarity = stat;
    residuals_.inequality = ineq;
    residuals_.complementarity = numPairs_ > 0 ? comp / numPairs_ : 0.0;
}

template <int N, int M>
bool RiccatiIPMSolver<N, M>::solveIterations(bool warm) {
    initializeIterate(warm);
    computeLinearResiduals();
    computeRowResiduals();
    return iterate(false);
}

template <int N, int M>
bool RiccatiIPMSolver<N, M>::iterate(bool predictorFactorized) {
    const auto& s = settings_;
    auto converged = [&] {
        return residuals_.stationarity <= s.tolStationarity &&
               residuals_.equality <= s.tolEquality && residuals_.inequality <= s.tolInequality &&
               residuals_.complementarity <= s.tolComplementarity;
    };
    iterations_ = 0;
    int stalled = 0;
    bool explicitResiduals = true;
    while (true) {
        if (converged()) {
            if (explicitResiduals)
                break;
            // The tracked residuals say converged: confirm with the explicit ones (rounding
            // drift), and go on from those if they disagree.
            computeLinearResiduals();
            computeRowResiduals();
            explicitResiduals = true;
            continue;
        }
        if (iterations_ >= s.maxIterations) {
            status_ = IPMStatus::MAX_ITERATIONS;
            return false;
        }
        const double mu = residuals_.complementarity;
        // Predictor (affine scaling): one Riccati factorisation, reused by the corrector. The
        // stage-wise pass (beginBackwardPass ...) has done the first one already.
        if (!predictorFactorized) {
            condense(false, 0.0);
            assembleMatrices();
            assembleVectors();
            try {
                riccati_.solve();
            } catch (const ct::Error& e) {
                fail(IPMStatus::NUMERICAL_FAILURE,
                     std::string("the Newton system failed: ") + e.what());
            }
        }
        predictorFactorized = false;
        riccati_.computeStatesAndControls();
        double sigma = 0.0;
        if (numPairs_ > 0) {
            recoverSteps(false);
            // The affine step's largest alpha, then Mehrotra's centring sigma = (mu_aff / mu)^3.
            std::swap(dt_, dtAff_);
            std::swap(dlam_, dlamAff_);
            std::swap(ds_, dsAff_);
            std::swap(dls_, dlsAff_);
            const double alphaAff = maxStep();
            std::swap(dt_, dtAff_);
            std::swap(dlam_, dlamAff_);
            std::swap(ds_, dsAff_);
            std::swap(dls_, dlsAff_);
            const double muAff = complementarityAfter(alphaAff);
            sigma = mu > 0.0 ? std::pow(std::min(1.0, muAff / mu), 3) : 0.0;
            // Corrector: new right-hand sides only. The centring target stays above a tenth of
            // the complementarity tolerance: below it the barrier weights lam / t only grow,
            // and with them the rounding error of the Newton systems, for no gain.
            condense(true, std::max(sigma * mu, 0.1 * s.tolComplementarity));
            assembleVectors();
            riccati_.backwardVectorPass();
            riccati_.computeStatesAndControls();
            recoverSteps(true);
        } else {
            for (int side = 0; side < 2; ++side) {
                dt_[side].setZero();
                dlam_[side].setZero();
                ds_[side].setZero();
                dls_[side].setZero();
            }
        }
        const double alphaMax = maxStep();
        const double alpha = alphaMax >= 1.0 ? 1.0 : s.fractionToBoundary * alphaMax;
        takeStep(alpha);
        scaleLinearResiduals(1.0 - alpha);
        computeRowResiduals();
        explicitResiduals = false;
        ++iterations_;
        if (s.verbose)
            std::cout << "RiccatiIPMSolver " << iterations_ << ": stat " << residuals_.stationarity
                      << " eq " << residuals_.equality << " ineq " << residuals_.inequality
                      << " mu " << residuals_.complementarity << " alpha " << alpha << " sigma "
                      << sigma << "\n";
        if (!std::isfinite(residuals_.stationarity) || !std::isfinite(residuals_.equality) ||
            !std::isfinite(residuals_.inequality) || !std::isfinite(residuals_.complementarity))
            fail(IPMStatus::NUMERICAL_FAILURE, "the iterate is not finite");
        // Bounds that cannot be met with the dynamics show as a primal residual that stays: in
        // the bounds, or (the slacks absorbing them) in the dynamics.
        const bool primalResidual = residuals_.inequality > std::max(s.tolInequality, 1e-6) ||
                                    residuals_.equality > std::max(s.tolEquality, 1e-6);
        double maxLam = 0.0;
        for (int side = 0; side < 2; ++side)
            maxLam = std::max(maxLam, lam_[side].size() ? lam_[side].maxCoeff() : 0.0);
        if (maxLam > s.infeasibilityMultiplier && primalResidual)
            fail(IPMStatus::INFEASIBLE,
                 "the bounds cannot be met together with the dynamics (multipliers diverge)");
        stalled = alpha < 1e-10 ? stalled + 1 : 0;
        if (stalled >= 5) {
            // The verdict from the explicit residuals, not the tracked (1 - alpha) ones.
            computeLinearResiduals();
            computeRowResiduals();
            const bool unmet = residuals_.inequality > std::max(s.tolInequality, 1e-6) ||
                               residuals_.equality > std::max(s.tolEquality, 1e-6);
            fail(unmet ? IPMStatus::INFEASIBLE : IPMStatus::NUMERICAL_FAILURE,
                 "the step length fell below 1e-10 five times in a row");
        }
    }
    status_ = IPMStatus::CONVERGED;
    return true;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::computePolicy() {
    const int K = this->problem_->getNumberOfStages();
    const auto& L = riccati_.getFeedback();
    for (int k = 0; k < K; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        this->L_[i] = L[i];
        this->lv_[i] = this->u_sol_[i];
        this->lv_[i].noalias() -= L[i] * this->x_sol_[i];
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::startSolve(const char* who, bool verify) {
    if (!this->problem_)
        throw ct::Error(std::string(who) + ": no problem set (call setProblem)");
    auto& p = *this->problem_;
    if (static_cast<int>(this->x_sol_.size()) != p.getNumberOfStages() + 1 ||
        this->x_sol_[0].size() != p.stateDim())
        throw ct::Error(std::string(who) +
                        ": the problem changed size since setProblem; call setProblem again");
    if (structureChanged())
        allocateWorkspace();
    if (verify)
        p.verify();
    status_ = IPMStatus::NOT_SOLVED;
    iterations_ = 0;
    residuals_ = IPMResiduals();
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::solve() {
    if (!this->problem_)
        throw ct::Error("RiccatiIPMSolver::solve: no problem set (call setProblem)");
    startSolve("RiccatiIPMSolver::solve", true);
    auto& p = *this->problem_;
    loadBounds();
    const bool warm = settings_.warmStart && haveSolution_;
    {
        ipm_detail::DynamicsSwap<ProblemT> swap(p, *inner_);
        solveIterations(warm);
    }
    computePolicy();
    solvedDx0_ = p.dx0_;
    haveSolution_ = true;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::beginBackwardPass() {
    startSolve("RiccatiIPMSolver::beginBackwardPass", false);
    pipelineWarm_ = settings_.warmStart && haveSolution_;
    // Nothing of the last solution is kept once the pass has started (a failed pass leaves none).
    haveSolution_ = false;
    nextStage_ = this->problem_->getNumberOfStages();
    resetPrimalDual(pipelineWarm_);
    linearStationarity_ = residuals_.equality = 0.0;
    prepareStageNewtonSystem(this->problem_->getNumberOfStages());
    riccati_.beginBackwardPass();
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::backwardStage(int k) {
    if (!this->problem_ || k != nextStage_)
        throw ct::Error("RiccatiIPMSolver::backwardStage: stage " + std::to_string(k) +
                        " out of turn (expected " + std::to_string(nextStage_) +
                        "; call beginBackwardPass first, then the stages from K-1 down to 0)");
    prepareStageNewtonSystem(k);
    try {
        riccati_.backwardStage(k);
    } catch (const ct::Error& e) {
        fail(IPMStatus::NUMERICAL_FAILURE, std::string("the Newton system failed: ") + e.what());
    }
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::prepareStageNewtonSystem(int k) {
    // Everything the first Newton system of stage k needs is stage k's own data (and the
    // warm start): the stage's bounds, its start, its residuals, the predictor's weights and
    // the condensed stage of the inner problem. A and B are copied rather than swapped in:
    // other threads are still writing the stages below k.
    const std::size_t i = static_cast<std::size_t>(k);
    auto& p = *this->problem_;
    // Stage k's sizes and finiteness before anything reads them (verify(), stage by stage).
    p.verifyStage(k);
    if (k == 0)
        p.verifyInitialState();
    nextStage_ = k - 1;
    if (k < p.getNumberOfStages()) {
        inner_->A_[i] = p.A_[i];
        inner_->B_[i] = p.B_[i];
    }
    loadStageBounds(k);
    initializeStage(k, pipelineWarm_);
    stageLinearResiduals(k);
    condenseRows(rowBegin(k), rowBegin(k + 1), false, 0.0);
    assembleStageMatrices(k);
    assembleStageVectors(k);
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::endBackwardPass() {
    if (!this->problem_ || nextStage_ != -1)
        throw ct::Error(
            "RiccatiIPMSolver::endBackwardPass: the stage-wise pass is not complete (call "
            "beginBackwardPass and backwardStage for every stage first)");
    nextStage_ = -2;
    // Now that every stage is in (each checked as it came): the whole iterate's residuals, and
    // the iteration from the factorised first Newton system on.
    countPairs();
    computeRowResiduals();
    iterate(true);
    computePolicy();
    solvedDx0_ = this->problem_->dx0_;
    haveSolution_ = true;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::computeStatesAndControls() {
    if (!this->problem_ || !haveSolution_)
        throw ct::Error("RiccatiIPMSolver::computeStatesAndControls: call solve() first");
    auto& p = *this->problem_;
    if (p.dx0_ == solvedDx0_)
        return;
    if (!settings_.resolveForNewInitialState) {
        this->rollOutPolicy();
        solvedDx0_ = p.dx0_;
        return;
    }
    // A new initial deviation (the feedback phase of a real-time iteration): the active set may
    // change, so the QP is solved again, from the last solution.
    loadBounds();
    {
        ipm_detail::DynamicsSwap<ProblemT> swap(p, *inner_);
        solveIterations(true);
    }
    computePolicy();
    solvedDx0_ = p.dx0_;
}

template <int N, int M>
void RiccatiIPMSolver<N, M>::shiftWarmStart(int stages) {
    if (!this->problem_ || !haveSolution_ || stages <= 0)
        return;
    const int K = this->problem_->getNumberOfStages();
    if (stages >= K)
        return;
    // Intermediate stages all have the same rows; stage k takes stage k + stages's, the tail the
    // last intermediate stage's. The terminal stage keeps its own.
    const int width = rowBegin(1) - rowBegin(0);
    for (int k = 0; k < K; ++k) {
        const int from = std::min(k + stages, K - 1);
        for (int side = 0; side < 2; ++side)
            for (Eigen::VectorXd* v : {&t_[side], &lam_[side], &s_[side], &ls_[side]})
                v->segment(rowBegin(k), width) = v->segment(rowBegin(from), width);
        pi_[static_cast<std::size_t>(k)] = pi_[static_cast<std::size_t>(from)];
    }
    for (auto& x : this->x_sol_)
        x.setZero();
    for (auto& u : this->u_sol_)
        u.setZero();
}

template <int N, int M>
Eigen::VectorXd RiccatiIPMSolver<N, M>::boundMultipliers(int side, int k) const {
    if (k < 0 || k + 1 >= static_cast<int>(rowBegin_.size()))
        throw ct::Error("RiccatiIPMSolver: no multipliers for stage " + std::to_string(k) +
                        " (call solve first; stages are 0.." +
                        std::to_string(static_cast<int>(rowBegin_.size()) - 2) + ")");
    return lam_[side].segment(rowBegin(k), rowBegin(k + 1) - rowBegin(k));
}

template <int N, int M>
double RiccatiIPMSolver<N, M>::getMaxMultiplier() const {
    double m = 0.0;
    for (int side = 0; side < 2; ++side)
        if (lam_[side].size() > 0)
            m = std::max(m, lam_[side].cwiseAbs().maxCoeff());
    for (const auto& pi : pi_)
        if (pi.size() > 0)
            m = std::max(m, pi.cwiseAbs().maxCoeff());
    return m;
}

template <int N, int M>
std::string RiccatiIPMSolver<N, M>::report() const {
    std::ostringstream os;
    os << "RiccatiIPMSolver: " << toString(status_) << " in " << iterations_
       << " iterations (stationarity " << residuals_.stationarity << ", equality "
       << residuals_.equality << ", inequality " << residuals_.inequality << ", complementarity "
       << residuals_.complementarity << ")";
    return os.str();
}

}  // namespace optcon
}  // namespace ct
