#pragma once

#include <chrono>
#include <limits>
#include <map>
#include <sstream>

namespace ct {
namespace optcon {

template <int N, int M>
DmsNlp<N, M>::DmsNlp(const ProblemT& problem, const DmsSettings& settings)
    : problem_(problem),
      settings_(settings),
      n_(problem.stateDim()),
      m_(problem.controlDim()),
      N_(static_cast<int>(settings.N_)),
      Nu_(settings.splineType_ == DmsSettings::PIECEWISE_LINEAR ? N_ + 1 : N_),
      h_(problem.getTimeHorizon() / double(settings.N_)),
      fullCost_(settings.costEvaluationType_ == DmsSettings::FULL) {
    settings_.validate();
    problem_.verify();
    if (problem_.hasSoftGeneralConstraints())
        throw ct::Error(
            "DmsSolver: soft general constraints are not supported by DMS; make the rows hard "
            "or use NLOptConSolver");
    x0_ = problem_.getInitialState();
    uZero_.setZero(m_);
    xTmp_.setZero(n_);
    uTmp_.setZero(m_);
    cost_.reset(problem_.getCostFunction()->clone());
    if (problem_.getGeneralConstraints()) {
        general_.reset(problem_.getGeneralConstraints()->clone());
        general_->initialize();
        ngI_ = static_cast<int>(general_->getIntermediateConstraintsCount());
        ngT_ = static_cast<int>(general_->getTerminalConstraintsCount());
    }
    const int threads = static_cast<int>(settings_.nThreads_);
    for (int w = 0; w < threads; ++w)
        workers_.push_back(std::make_unique<ShotIntegrator<N, M>>(problem_, settings_));
    pool_ = std::make_unique<ParallelFor>(threads);
    const int p = workers_.front()->parameterCount();
    xEnd_.assign(static_cast<size_t>(N_), StateVectorT::Zero(n_));
    S_.assign(static_cast<size_t>(N_), Eigen::Matrix<double, N, Eigen::Dynamic>::Zero(n_, p));
    J_.assign(static_cast<size_t>(N_), 0.0);
    gJ_.assign(static_cast<size_t>(N_), Eigen::VectorXd::Zero(p));

    optVariables_ =
        std::make_shared<OptVector>(static_cast<size_t>(N_ * (n_ + m_) + n_ + (Nu_ > N_ ? m_ : 0)));
    buildStructure();
    buildHessianStructure();
    updateVariableBounds();
    Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(optVariables_->size()));
    for (int i = 0; i <= N_; ++i)
        w.segment(xIndex(i), n_) = x0_;
    optVariables_->setOptimizationVars(w);
}

template <int N, int M>
DmsNlp<N, M>::~DmsNlp() = default;

template <int N, int M>
void DmsNlp<N, M>::buildStructure() {
    const int rows = n_ + N_ * n_ + N_ * ngI_ + ngT_;
    gLb_.setZero(rows);
    gUb_.setZero(rows);
    std::vector<int> r, c;
    auto add = [&](int row, int col) {
        r.push_back(row);
        c.push_back(col);
    };
    // x_0 = x0.
    for (int i = 0; i < n_; ++i)
        add(i, xIndex(0) + i);
    // Continuity of each shot: [S_x S_u0 (S_u1)] on the shot's variables, -I on x_{i+1};
    // column-major within each block.
    const int p = workers_.front()->parameterCount();
    for (int s = 0; s < N_; ++s) {
        const int row0 = n_ + s * n_;
        for (int col = 0; col < p; ++col) {
            const int var =
                col < n_ ? xIndex(s) + col
                         : (col < n_ + m_ ? uIndex(s) + col - n_ : uIndex(s + 1) + col - n_ - m_);
            for (int i = 0; i < n_; ++i)
                add(row0 + i, var);
        }
        for (int i = 0; i < n_; ++i)
            add(row0 + i, xIndex(s + 1) + i);
    }
    // General constraints at the nodes, with the container's own patterns.
    if (general_) {
        general_->sparsityPatternStateIntermediate(gxRows_, gxCols_);
        general_->sparsityPatternInputIntermediate(guRows_, guCols_);
        general_->sparsityPatternStateTerminal(gtRows_, gtCols_);
        const Eigen::VectorXd& lb = general_->getLowerBoundsIntermediate();
        const Eigen::VectorXd& ub = general_->getUpperBoundsIntermediate();
        for (int s = 0; s < N_; ++s) {
            const int row0 = n_ + N_ * n_ + s * ngI_;
            gLb_.segment(row0, ngI_) = lb;
            gUb_.segment(row0, ngI_) = ub;
            for (Eigen::Index e = 0; e < gxRows_.size(); ++e)
                add(row0 + gxRows_(e), xIndex(s) + gxCols_(e));
            for (Eigen::Index e = 0; e < guRows_.size(); ++e)
                add(row0 + guRows_(e), uIndex(s) + guCols_(e));
        }
        const int rowT = n_ + N_ * n_ + N_ * ngI_;
        gLb_.segment(rowT, ngT_) = general_->getLowerBoundsTerminal();
        gUb_.segment(rowT, ngT_) = general_->getUpperBoundsTerminal();
        for (Eigen::Index e = 0; e < gtRows_.size(); ++e)
            add(rowT + gtRows_(e), xIndex(N_) + gtCols_(e));
    }
    jRow_ = Eigen::Map<Eigen::VectorXi>(r.data(), static_cast<Eigen::Index>(r.size()));
    jCol_ = Eigen::Map<Eigen::VectorXi>(c.data(), static_cast<Eigen::Index>(c.size()));
}

template <int N, int M>
void DmsNlp<N, M>::buildHessianStructure() {
    const int p = workers_.front()->parameterCount();
    blockVars_.assign(static_cast<size_t>(N_ + 1), {});
    for (int s = 0; s < N_; ++s) {
        std::vector<int>& v = blockVars_[static_cast<size_t>(s)];
        for (int i = 0; i < n_; ++i)
            v.push_back(xIndex(s) + i);
        for (int j = 0; j < p - n_; ++j)  // u_s, then u_{s+1} (linear spline)
            v.push_back(j < m_ ? uIndex(s) + j : uIndex(s + 1) + j - m_);
    }
    std::vector<int>& last = blockVars_.back();
    for (int i = 0; i < n_; ++i)
        last.push_back(xIndex(N_) + i);
    if (Nu_ > N_)
        for (int j = 0; j < m_; ++j)
            last.push_back(uIndex(N_) + j);
    std::map<std::pair<int, int>, int> slots;
    blockSlots_.assign(blockVars_.size(), {});
    blockH_.resize(blockVars_.size());
    for (size_t b = 0; b < blockVars_.size(); ++b) {
        const std::vector<int>& v = blockVars_[b];
        for (size_t a = 0; a < v.size(); ++a)
            for (size_t c = 0; c <= a; ++c) {
                const auto key = std::make_pair(std::max(v[a], v[c]), std::min(v[a], v[c]));
                blockSlots_[b].push_back(
                    slots.emplace(key, static_cast<int>(slots.size())).first->second);
            }
        blockH_[b].setZero(static_cast<Eigen::Index>(v.size()),
                           static_cast<Eigen::Index>(v.size()));
    }
    hRow_.resize(static_cast<Eigen::Index>(slots.size()));
    hCol_.resize(static_cast<Eigen::Index>(slots.size()));
    for (const auto& e : slots) {
        hRow_(e.second) = e.first.first;
        hCol_(e.second) = e.first.second;
    }
    hessianWork_.resize(workers_.size());
    for (HessianWork& w : hessianWork_) {
        w.v.setZero(p);
        w.vp.setZero(p);
        w.colP.setZero(p);
        w.colM.setZero(p);
    }
}

template <int N, int M>
void DmsNlp<N, M>::getSparsityPatternHessian(const int nele_hes, MapVecXi& iRow, MapVecXi& jCol) {
    if (nele_hes != hRow_.size())
        throw ct::Error("DmsNlp::getSparsityPatternHessian: wrong number of entries");
    iRow = hRow_;
    jCol = hCol_;
}

template <int N, int M>
void DmsNlp<N, M>::gatherLocal(int block, Eigen::VectorXd& v) const {
    const std::vector<int>& vars = blockVars_[static_cast<size_t>(block)];
    const Eigen::VectorXd& w = optVariables_->getOptimizationVars();
    for (size_t i = 0; i < vars.size(); ++i)
        v(static_cast<Eigen::Index>(i)) = w(vars[i]);
}

template <int N, int M>
void DmsNlp<N, M>::addConstraintHessian(int node, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                        Eigen::MatrixXd& block) {
    const bool terminal = node == N_;
    const int q = terminal ? n_ : n_ + m_;
    ConstraintHessianWork& w = constraintWork_;
    w.v.resize(q);  // no allocation after the first call of each size
    w.vp.resize(q);
    w.colP.resize(q);
    w.colM.resize(q);
    w.v.head(n_) = xNode(node);
    if (!terminal)
        w.v.tail(m_) = uNode(node);
    auto gradient = [&](Eigen::VectorXd& out) {
        xTmp_ = w.vp.head(n_);
        if (terminal)
            uTmp_ = uZero_;
        else
            uTmp_ = w.vp.tail(m_);
        general_->setCurrentStateAndControl(xTmp_, uTmp_, node * h_);
        if (terminal) {
            out.noalias() = general_->jacobianStateTerminal().transpose() * lambda;
        } else {
            out.head(n_).noalias() = general_->jacobianStateIntermediate().transpose() * lambda;
            out.tail(m_).noalias() = general_->jacobianInputIntermediate().transpose() * lambda;
        }
    };
    for (int k = 0; k < q; ++k) {
        const double e = 1e-6 * std::max(1.0, std::abs(w.v(k)));
        w.vp = w.v;
        w.vp(k) += e;
        gradient(w.colP);
        w.vp(k) = w.v(k) - e;
        gradient(w.colM);
        // Column k and row k each get half: the block stays symmetric.
        for (int i = 0; i < q; ++i) {
            const double d = 0.25 * (w.colP(i) - w.colM(i)) / e;
            block(i, k) += d;
            block(k, i) += d;
        }
    }
}

template <int N, int M>
void DmsNlp<N, M>::evaluateHessian(const int nele_hes, MapVecXs& hes, const double obj_fac,
                                   MapConstVecXs& lambda) {
    if (nele_hes != hRow_.size() || lambda.size() != gLb_.size())
        throw ct::Error("DmsNlp::evaluateHessian: wrong number of entries or multipliers");
    const auto start = std::chrono::steady_clock::now();
    // Shot blocks: central differences of S' lambda_s (+ obj_fac dJ_s) in each local variable.
    auto task = [&](int s, int worker) {
        ShotIntegrator<N, M>& shot = *workers_[static_cast<size_t>(worker)];
        HessianWork& w = hessianWork_[static_cast<size_t>(worker)];
        Eigen::MatrixXd& H = blockH_[static_cast<size_t>(s)];
        const auto lambdaS = lambda.segment(n_ + s * n_, n_);
        gatherLocal(s, w.v);
        const int p = static_cast<int>(w.v.size());
        auto column = [&](Eigen::VectorXd& out) {
            shot.integrate(w.vp.head(n_), w.vp.segment(n_, m_),
                           p > n_ + m_ ? w.vp.tail(m_) : w.vp.segment(n_, m_), s * h_, h_, true,
                           fullCost_, costTimeOffset_);
            out.noalias() = shot.sensitivities().transpose() * lambdaS;
            if (fullCost_)
                out += obj_fac * shot.costGradient();
        };
        for (int k = 0; k < p; ++k) {
            const double e = 1e-5 * std::max(1.0, std::abs(w.v(k)));
            w.vp = w.v;
            w.vp(k) += e;
            column(w.colP);
            w.vp(k) = w.v(k) - e;
            column(w.colM);
            H.col(k) = (w.colP - w.colM) / (2 * e);
        }
        for (int a = 0; a < p; ++a)  // symmetric part, in place
            for (int c = 0; c < a; ++c)
                H(a, c) = H(c, a) = 0.5 * (H(a, c) + H(c, a));
    };
    pool_->run(N_, task);
    blockH_.back().setZero();
    // The costs' own second derivatives at the nodes (SIMPLE), and the final cost's.
    if (!fullCost_) {
        const int last = settings_.splineType_ == DmsSettings::PIECEWISE_LINEAR ? N_ : N_ - 1;
        for (int i = 0; i <= last; ++i) {
            xTmp_ = xNode(i);
            uTmp_ = uNode(i);
            cost_->setCurrentStateAndControl(xTmp_, uTmp_, i * h_ + costTimeOffset_);
            const double w = obj_fac * nodeWeight(i);
            Eigen::MatrixXd& H = blockH_[static_cast<size_t>(std::min(i, N_))];
            H.topLeftCorner(n_, n_) += w * cost_->stateSecondDerivativeIntermediate();
            H.block(n_, n_, m_, m_) += w * cost_->controlSecondDerivativeIntermediate();
            H.block(n_, 0, m_, n_) += w * cost_->stateControlDerivativeIntermediate();
            H.block(0, n_, n_, m_) += w * cost_->stateControlDerivativeIntermediate().transpose();
        }
    }
    xTmp_ = xNode(N_);
    cost_->setCurrentStateAndControl(xTmp_, uZero_, N_ * h_ + costTimeOffset_);
    blockH_.back().topLeftCorner(n_, n_) += obj_fac * cost_->stateSecondDerivativeTerminal();
    if (general_) {
        for (int i = 0; i < N_ && ngI_ > 0; ++i)
            addConstraintHessian(i, lambda.segment(n_ + N_ * n_ + i * ngI_, ngI_),
                                 blockH_[static_cast<size_t>(i)]);
        if (ngT_ > 0)
            addConstraintHessian(N_, lambda.tail(ngT_), blockH_.back());
    }
    hes.setZero();
    for (size_t b = 0; b < blockH_.size(); ++b) {
        const Eigen::MatrixXd& H = blockH_[b];
        size_t k = 0;
        for (Eigen::Index a = 0; a < H.rows(); ++a)
            for (Eigen::Index c = 0; c <= a; ++c)
                hes(blockSlots_[b][k++]) += H(a, c);
    }
    hessianSeconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++hessianEvaluations_;
    if (!hes.allFinite())
        throw ct::Error("DmsSolver: the Hessian of the Lagrangian is not finite");
}

template <int N, int M>
void DmsNlp<N, M>::updateVariableBounds() {
    Eigen::VectorXd lb, ub;
    computeVariableBounds(h_, lb, ub);
    optVariables_->setBounds(lb, ub);
}

template <int N, int M>
void DmsNlp<N, M>::computeVariableBounds(double h, Eigen::VectorXd& lb, Eigen::VectorXd& ub) {
    const double inf = std::numeric_limits<double>::infinity();
    const Eigen::Index size = static_cast<Eigen::Index>(optVariables_->size());
    lb = Eigen::VectorXd::Constant(size, -inf);
    ub = Eigen::VectorXd::Constant(size, inf);
    // Box rows select one entry with coefficient 1: g = x_j + offset, so the bound on x_j is
    // [lb - offset, ub - offset], the offset read at zero. Rows on one entry intersect.
    auto box = [&](const std::shared_ptr<ContainerT>& shared, bool input, bool terminal, int node,
                   int first) {
        if (!shared)
            return;
        std::unique_ptr<ContainerT> c(shared->clone());
        c->initialize();
        Eigen::VectorXi rows, cols;
        if (input)
            c->sparsityPatternInputIntermediate(rows, cols);
        else if (terminal)
            c->sparsityPatternStateTerminal(rows, cols);
        else
            c->sparsityPatternStateIntermediate(rows, cols);
        xTmp_.setZero();
        c->setCurrentStateAndControl(xTmp_, uZero_, node * h);
        const Eigen::VectorXd& g = terminal ? c->evaluateTerminal() : c->evaluateIntermediate();
        const Eigen::VectorXd& lo =
            terminal ? c->getLowerBoundsTerminal() : c->getLowerBoundsIntermediate();
        const Eigen::VectorXd& hi =
            terminal ? c->getUpperBoundsTerminal() : c->getUpperBoundsIntermediate();
        for (Eigen::Index e = 0; e < rows.size(); ++e) {
            const Eigen::Index row = rows(e), var = first + cols(e);
            lb(var) = std::max(lb(var), lo(row) - g(row));
            ub(var) = std::min(ub(var), hi(row) - g(row));
        }
    };
    for (int i = 0; i < Nu_; ++i)
        box(problem_.getInputBoxConstraints(), true, false, i, uIndex(i));
    for (int i = 1; i <= N_; ++i)  // x_0 is given
        box(problem_.getStateBoxConstraints(), false, i == N_, i, xIndex(i));
    for (Eigen::Index j = 0; j < size; ++j)
        if (lb(j) > ub(j)) {
            std::ostringstream os;
            os << "DmsSolver: infeasible box constraints on variable " << j << " (node "
               << j / (n_ + m_) << "): lower bound " << lb(j) << " > upper bound " << ub(j);
            throw ct::Error(os.str());
        }
}

template <int N, int M>
Eigen::Ref<const Eigen::VectorXd> DmsNlp<N, M>::xNode(int i) const {
    return optVariables_->getOptimizationVars().segment(xIndex(i), n_);
}
template <int N, int M>
Eigen::Ref<const Eigen::VectorXd> DmsNlp<N, M>::uNode(int i) const {
    return optVariables_->getOptimizationVars().segment(uIndex(std::min(i, Nu_ - 1)), m_);
}

template <int N, int M>
void DmsNlp<N, M>::updateProblem() {
    valuesValid_ = sensitivitiesValid_ = false;
}

template <int N, int M>
void DmsNlp<N, M>::integrateShots(bool sensitivities) {
    if (valuesValid_ && (!sensitivities || sensitivitiesValid_))
        return;
    const auto start = std::chrono::steady_clock::now();
    auto task = [&](int s, int w) {
        ShotIntegrator<N, M>& shot = *workers_[static_cast<size_t>(w)];
        shot.integrate(xNode(s), uNode(s), uNode(s + 1), s * h_, h_, sensitivities, fullCost_,
                       costTimeOffset_);
        const size_t i = static_cast<size_t>(s);
        xEnd_[i] = shot.xEnd();
        if (fullCost_)
            J_[i] = shot.costIntegral();
        if (sensitivities) {
            S_[i] = shot.sensitivities();
            if (fullCost_)
                gJ_[i] = shot.costGradient();
        }
    };
    pool_->run(N_, task);
    integrationSeconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    shotIntegrations_ += N_;
    valuesValid_ = true;
    sensitivitiesValid_ = sensitivities;
}

template <int N, int M>
const typename DmsNlp<N, M>::StateVectorT& DmsNlp<N, M>::shotEnd(int i) {
    integrateShots(false);
    return xEnd_[static_cast<size_t>(i)];
}

template <int N, int M>
double DmsNlp<N, M>::nodeWeight(int i) const {
    if (settings_.splineType_ == DmsSettings::PIECEWISE_LINEAR)
        return (i == 0 || i == N_) ? 0.5 * h_ : h_;
    return i < N_ ? h_ : 0.0;
}

template <int N, int M>
double DmsNlp<N, M>::evaluateCostFun() {
    double J = 0.0;
    if (fullCost_) {
        integrateShots(false);
        for (int s = 0; s < N_; ++s)
            J += J_[static_cast<size_t>(s)];
    } else {
        const int last = settings_.splineType_ == DmsSettings::PIECEWISE_LINEAR ? N_ : N_ - 1;
        for (int i = 0; i <= last; ++i) {
            xTmp_ = xNode(i);
            uTmp_ = uNode(i);
            cost_->setCurrentStateAndControl(xTmp_, uTmp_, i * h_ + costTimeOffset_);
            J += nodeWeight(i) * cost_->evaluateIntermediate();
        }
    }
    xTmp_ = xNode(N_);
    cost_->setCurrentStateAndControl(xTmp_, uZero_, N_ * h_ + costTimeOffset_);
    J += cost_->evaluateTerminal();
    if (!std::isfinite(J))
        throw ct::Error("DmsSolver: the cost is not finite");
    return J;
}

template <int N, int M>
void DmsNlp<N, M>::evaluateCostGradient(const size_t n, MapVecXs& grad) {
    if (n != optVariables_->size())
        throw ct::Error("DmsNlp::evaluateCostGradient: wrong gradient length");
    grad.setZero();
    if (fullCost_) {
        integrateShots(true);
        for (int s = 0; s < N_; ++s) {
            const Eigen::VectorXd& g = gJ_[static_cast<size_t>(s)];
            grad.segment(xIndex(s), n_) += g.head(n_);
            grad.segment(uIndex(s), m_) += g.segment(n_, m_);
            if (Nu_ > N_)
                grad.segment(uIndex(s + 1), m_) += g.tail(m_);
        }
    } else {
        const int last = settings_.splineType_ == DmsSettings::PIECEWISE_LINEAR ? N_ : N_ - 1;
        for (int i = 0; i <= last; ++i) {
            xTmp_ = xNode(i);
            uTmp_ = uNode(i);
            cost_->setCurrentStateAndControl(xTmp_, uTmp_, i * h_ + costTimeOffset_);
            const double w = nodeWeight(i);
            grad.segment(xIndex(i), n_) += w * cost_->stateDerivativeIntermediate();
            grad.segment(uIndex(i), m_) += w * cost_->controlDerivativeIntermediate();
        }
    }
    xTmp_ = xNode(N_);
    cost_->setCurrentStateAndControl(xTmp_, uZero_, N_ * h_ + costTimeOffset_);
    grad.segment(xIndex(N_), n_) += cost_->stateDerivativeTerminal();
    if (!grad.allFinite())
        throw ct::Error("DmsSolver: the cost gradient is not finite");
}

template <int N, int M>
void DmsNlp<N, M>::evaluateConstraints(MapVecXs& values) {
    if (values.size() != gLb_.size())
        throw ct::Error("DmsNlp::evaluateConstraints: wrong number of constraints");
    integrateShots(false);
    values.head(n_) = xNode(0) - x0_;
    for (int s = 0; s < N_; ++s)
        values.segment(n_ + s * n_, n_) = xEnd_[static_cast<size_t>(s)] - xNode(s + 1);
    if (general_) {
        for (int s = 0; s < N_ && ngI_ > 0; ++s) {
            xTmp_ = xNode(s);
            uTmp_ = uNode(s);
            general_->setCurrentStateAndControl(xTmp_, uTmp_, s * h_);
            values.segment(n_ + N_ * n_ + s * ngI_, ngI_) = general_->evaluateIntermediate();
        }
        if (ngT_ > 0) {
            xTmp_ = xNode(N_);
            general_->setCurrentStateAndControl(xTmp_, uZero_, N_ * h_);
            values.tail(ngT_) = general_->evaluateTerminal();
        }
    }
}

template <int N, int M>
void DmsNlp<N, M>::evaluateConstraintJacobian(const int nele_jac, MapVecXs& jac) {
    if (nele_jac != jRow_.size())
        throw ct::Error("DmsNlp::evaluateConstraintJacobian: wrong number of non-zeros");
    integrateShots(true);
    Eigen::Index k = 0;
    for (int i = 0; i < n_; ++i)
        jac(k++) = 1.0;
    for (int s = 0; s < N_; ++s) {
        const auto& S = S_[static_cast<size_t>(s)];
        for (Eigen::Index col = 0; col < S.cols(); ++col)
            for (int i = 0; i < n_; ++i)
                jac(k++) = S(i, col);
        for (int i = 0; i < n_; ++i)
            jac(k++) = -1.0;
    }
    if (general_) {
        for (int s = 0; s < N_ && ngI_ > 0; ++s) {
            xTmp_ = xNode(s);
            uTmp_ = uNode(s);
            general_->setCurrentStateAndControl(xTmp_, uTmp_, s * h_);
            const Eigen::VectorXd& sx = general_->jacobianStateSparseIntermediate();
            const Eigen::VectorXd& su = general_->jacobianInputSparseIntermediate();
            jac.segment(k, sx.size()) = sx;
            k += sx.size();
            jac.segment(k, su.size()) = su;
            k += su.size();
        }
        if (ngT_ > 0) {
            xTmp_ = xNode(N_);
            general_->setCurrentStateAndControl(xTmp_, uZero_, N_ * h_);
            const Eigen::VectorXd& sx = general_->jacobianStateSparseTerminal();
            jac.segment(k, sx.size()) = sx;
            k += sx.size();
        }
    }
}

template <int N, int M>
void DmsNlp<N, M>::getSparsityPatternJacobian(const int nele_jac, MapVecXi& iRow, MapVecXi& jCol) {
    if (nele_jac != jRow_.size())
        throw ct::Error("DmsNlp::getSparsityPatternJacobian: wrong number of non-zeros");
    iRow = jRow_;
    jCol = jCol_;
}

template <int N, int M>
void DmsNlp<N, M>::getConstraintBounds(MapVecXs& lowerBound, MapVecXs& upperBound, const size_t m) {
    if (m != static_cast<size_t>(gLb_.size()))
        throw ct::Error("DmsNlp::getConstraintBounds: wrong number of constraints");
    lowerBound = gLb_;
    upperBound = gUb_;
}

template <int N, int M>
void DmsNlp<N, M>::setGuess(const StateArrayT& x, const ControlArrayT& u) {
    if (x.size() != static_cast<size_t>(N_ + 1) ||
        (u.size() != static_cast<size_t>(Nu_) && u.size() != static_cast<size_t>(N_))) {
        std::ostringstream os;
        os << "DmsSolver::setInitialGuess: the guess has " << x.size() << " states and " << u.size()
           << " controls, the " << N_ << " shots need " << N_ + 1 << " and " << N_
           << (Nu_ > N_ ? " (or " + std::to_string(Nu_) + ")" : "");
        throw ct::Error(os.str());
    }
    Eigen::VectorXd w(static_cast<Eigen::Index>(optVariables_->size()));
    for (int i = 0; i <= N_; ++i) {
        core::checkSize(x[static_cast<size_t>(i)], n_, "DmsSolver::setInitialGuess", "state");
        w.segment(xIndex(i), n_) = x[static_cast<size_t>(i)];
    }
    for (int i = 0; i < Nu_; ++i) {
        const auto& ui = u[std::min(static_cast<size_t>(i), u.size() - 1)];
        core::checkSize(ui, m_, "DmsSolver::setInitialGuess", "control");
        w.segment(uIndex(i), m_) = ui;
    }
    if (!w.allFinite())
        throw ct::Error("DmsSolver::setInitialGuess: the guess contains non-finite values");
    optVariables_->setInitGuess(w);
    updateProblem();
}

template <int N, int M>
void DmsNlp<N, M>::getNodes(StateArrayT& x, ControlArrayT& u) const {
    x.resize(static_cast<size_t>(N_ + 1));
    u.resize(static_cast<size_t>(Nu_));
    for (int i = 0; i <= N_; ++i)
        x[static_cast<size_t>(i)] = xNode(i);
    for (int i = 0; i < Nu_; ++i)
        u[static_cast<size_t>(i)] = uNode(i);
}

template <int N, int M>
void DmsNlp<N, M>::changeTimeHorizon(double tf) {
    if (!(tf > 0.0) || !std::isfinite(tf))
        throw ct::Error("DmsSolver::changeTimeHorizon: tf must be finite and > 0, got " +
                        std::to_string(tf));
    // Everything for the new horizon first; committed only when all of it succeeded.
    Eigen::VectorXd lb, ub;
    computeVariableBounds(tf / N_, lb, ub);
    problem_.setTimeHorizon(tf);
    h_ = tf / N_;
    optVariables_->setBounds(lb, ub);
    updateProblem();
}

template <int N, int M>
void DmsNlp<N, M>::changeInitialState(const StateVectorT& x0) {
    core::checkSize(x0, n_, "DmsSolver::changeInitialState", "x0");
    core::checkFinite(x0, "DmsSolver::changeInitialState", "x0");
    x0_ = x0;
    problem_.setInitialState(x0);
}

template <int N, int M>
void DmsNlp<N, M>::changeCostFunction(const typename ProblemT::CostPtr& cost) {
    problem_.setCostFunction(cost);
    cost_.reset(cost->clone());
    forEachWorker([&](ShotIntegrator<N, M>& w) { w.setCostFunction(cost); });
}

template <int N, int M>
void DmsNlp<N, M>::changeNonlinearSystem(const typename ProblemT::SystemPtr& system) {
    problem_.setNonlinearSystem(system);
    forEachWorker([&](ShotIntegrator<N, M>& w) { w.setNonlinearSystem(system); });
}

template <int N, int M>
void DmsNlp<N, M>::changeLinearSystem(const typename ProblemT::LinearPtr& linear) {
    problem_.setLinearSystem(linear);
    forEachWorker([&](ShotIntegrator<N, M>& w) { w.setLinearSystem(linear); });
}

}  // namespace optcon
}  // namespace ct
