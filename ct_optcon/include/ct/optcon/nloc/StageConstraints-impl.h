#pragma once

#include <algorithm>
#include <limits>

namespace ct {
namespace optcon {

template <int N, int M>
std::unique_ptr<typename StageConstraints<N, M>::ContainerT> StageConstraints<N, M>::cloneOf(
    const std::shared_ptr<ContainerT>& c) {
    if (!c)
        return nullptr;
    std::unique_ptr<ContainerT> copy(c->clone());
    copy->initialize();
    return copy;
}

template <int N, int M>
StageConstraints<N, M>::StageConstraints(const ProblemT& problem, int K)
    : K_(K),
      inputBox_(cloneOf(problem.getInputBoxConstraints())),
      stateBox_(cloneOf(problem.getStateBoxConstraints())),
      general_(cloneOf(problem.getGeneralConstraints())),
      soft_(problem.getSoftGeneralConstraints()) {
    zeroControl_ = ControlVectorT::Zero(problem.controlDim());
    indexRows();
}

template <int N, int M>
StageConstraints<N, M>::StageConstraints(const StageConstraints& other)
    : K_(other.K_),
      inputBox_(other.inputBox_ ? other.inputBox_->clone() : nullptr),
      stateBox_(other.stateBox_ ? other.stateBox_->clone() : nullptr),
      general_(other.general_ ? other.general_->clone() : nullptr),
      inputColumn_(other.inputColumn_),
      stateColumn_(other.stateColumn_),
      stateColumnTerminal_(other.stateColumnTerminal_),
      ngIntermediate_(other.ngIntermediate_),
      ngTerminal_(other.ngTerminal_),
      soft_(other.soft_),
      zeroControl_(other.zeroControl_) {}

template <int N, int M>
void StageConstraints<N, M>::indexRows() {
    Eigen::VectorXi rows, cols;
    auto columns = [&](std::size_t count, std::vector<int>& out) {
        out.assign(count, -1);
        for (Eigen::Index e = 0; e < rows.size(); ++e)
            out[static_cast<std::size_t>(rows(e))] = cols(e);
    };
    if (inputBox_) {
        inputBox_->sparsityPatternInputIntermediate(rows, cols);
        columns(inputBox_->getIntermediateConstraintsCount(), inputColumn_);
    }
    if (stateBox_) {
        stateBox_->sparsityPatternStateIntermediate(rows, cols);
        columns(stateBox_->getIntermediateConstraintsCount(), stateColumn_);
        stateBox_->sparsityPatternStateTerminal(rows, cols);
        columns(stateBox_->getTerminalConstraintsCount(), stateColumnTerminal_);
    }
    if (general_) {
        ngIntermediate_ = static_cast<int>(general_->getIntermediateConstraintsCount());
        ngTerminal_ = static_cast<int>(general_->getTerminalConstraintsCount());
    }
}

template <int N, int M>
void StageConstraints<N, M>::enable(LQOCProblem<N, M>& lq) const {
    if (hasBox())
        lq.enableBoxConstraints();
    if (general_) {
        lq.enableGeneralConstraints(ngIntermediate_, ngTerminal_);
        if (hasSoft())
            lq.setSoftGeneralConstraints(soft_.Z, soft_.z, soft_.Z_f, soft_.z_f);
    }
}

template <int N, int M>
void StageConstraints<N, M>::linearize(int k, double t, const StateVectorT& x,
                                       const ControlVectorT& u, LQOCProblem<N, M>& lq) {
    const std::size_t i = static_cast<std::size_t>(k);
    const bool terminal = k == K_;
    const double inf = std::numeric_limits<double>::infinity();
    // Rows on one entry combine to the tightest bounds.
    auto box = [&](ContainerT& c, const std::vector<int>& column, bool terminalRows, auto& lb,
                   auto& ub) {
        c.setCurrentStateAndControl(x, terminalRows ? zeroControl_ : u, t);
        const Eigen::VectorXd& g = terminalRows ? c.evaluateTerminal() : c.evaluateIntermediate();
        const Eigen::VectorXd& lo =
            terminalRows ? c.getLowerBoundsTerminal() : c.getLowerBoundsIntermediate();
        const Eigen::VectorXd& hi =
            terminalRows ? c.getUpperBoundsTerminal() : c.getUpperBoundsIntermediate();
        for (std::size_t r = 0; r < column.size(); ++r) {
            const Eigen::Index j = column[r], ri = static_cast<Eigen::Index>(r);
            lb(j) = std::max(lb(j), lo(ri) - g(ri));
            ub(j) = std::min(ub(j), hi(ri) - g(ri));
        }
    };
    if (hasBox()) {
        lq.x_lb_[i].setConstant(-inf);
        lq.x_ub_[i].setConstant(inf);
        if (stateBox_)
            box(*stateBox_, terminal ? stateColumnTerminal_ : stateColumn_, terminal, lq.x_lb_[i],
                lq.x_ub_[i]);
        if (!terminal) {
            lq.u_lb_[i].setConstant(-inf);
            lq.u_ub_[i].setConstant(inf);
            if (inputBox_)
                box(*inputBox_, inputColumn_, false, lq.u_lb_[i], lq.u_ub_[i]);
        }
    }
    if (general_ && (terminal ? ngTerminal_ : ngIntermediate_) > 0) {
        ContainerT& c = *general_;
        c.setCurrentStateAndControl(x, terminal ? zeroControl_ : u, t);
        if (terminal) {
            const Eigen::VectorXd& g = c.evaluateTerminal();
            lq.C_[i] = c.jacobianStateTerminal();
            lq.D_[i].setZero();
            lq.d_lb_[i] = c.getLowerBoundsTerminal() - g;
            lq.d_ub_[i] = c.getUpperBoundsTerminal() - g;
        } else {
            const Eigen::VectorXd& g = c.evaluateIntermediate();
            lq.C_[i] = c.jacobianStateIntermediate();
            lq.D_[i] = c.jacobianInputIntermediate();
            lq.d_lb_[i] = c.getLowerBoundsIntermediate() - g;
            lq.d_ub_[i] = c.getUpperBoundsIntermediate() - g;
        }
    }
}

template <int N, int M>
double StageConstraints<N, M>::rowsViolation(const Eigen::VectorXd& g, const Eigen::VectorXd& lb,
                                             const Eigen::VectorXd& ub, const Eigen::VectorXd& soft,
                                             const Eigen::VectorXd& softLinear) {
    double v = 0.0;
    const bool any = soft.size() > 0;
    for (Eigen::Index r = 0; r < g.size(); ++r)
        if (!any || (soft(r) == 0.0 && softLinear(r) == 0.0))
            v += std::max(0.0, std::max(g(r) - ub(r), lb(r) - g(r)));
    return v;
}

template <int N, int M>
double StageConstraints<N, M>::softPenalty(int k, double t, const StateVectorT& x,
                                           const ControlVectorT& u) {
    const bool terminal = k == K_;
    const Eigen::VectorXd &Z = softQuadratic(terminal), &z = softLinear(terminal);
    if (!general_ || Z.size() == 0)
        return 0.0;
    ContainerT& c = *general_;
    c.setCurrentStateAndControl(x, terminal ? zeroControl_ : u, t);
    const Eigen::VectorXd& g = terminal ? c.evaluateTerminal() : c.evaluateIntermediate();
    const Eigen::VectorXd& lb =
        terminal ? c.getLowerBoundsTerminal() : c.getLowerBoundsIntermediate();
    const Eigen::VectorXd& ub =
        terminal ? c.getUpperBoundsTerminal() : c.getUpperBoundsIntermediate();
    double penalty = 0.0;
    for (Eigen::Index r = 0; r < g.size(); ++r) {
        const double v = std::max(0.0, std::max(g(r) - ub(r), lb(r) - g(r)));
        penalty += z(r) * v + 0.5 * Z(r) * v * v;
    }
    return penalty;
}

template <int N, int M>
double StageConstraints<N, M>::violation(int k, double t, const StateVectorT& x,
                                         const ControlVectorT& u) {
    const bool terminal = k == K_;
    double v = 0.0;
    auto add = [&](ContainerT& c) {
        c.setCurrentStateAndControl(x, terminal ? zeroControl_ : u, t);
        if (terminal)
            v += rowsViolation(c.evaluateTerminal(), c.getLowerBoundsTerminal(),
                               c.getUpperBoundsTerminal());
        else
            v += rowsViolation(c.evaluateIntermediate(), c.getLowerBoundsIntermediate(),
                               c.getUpperBoundsIntermediate());
    };
    if (inputBox_ && !terminal)
        add(*inputBox_);
    if (stateBox_ && k > 0)  // x_0 is given
        add(*stateBox_);
    if (general_) {
        ContainerT& c = *general_;
        c.setCurrentStateAndControl(x, terminal ? zeroControl_ : u, t);
        if (terminal)
            v += rowsViolation(c.evaluateTerminal(), c.getLowerBoundsTerminal(),
                               c.getUpperBoundsTerminal(), softQuadratic(true), softLinear(true));
        else
            v += rowsViolation(c.evaluateIntermediate(), c.getLowerBoundsIntermediate(),
                               c.getUpperBoundsIntermediate(), softQuadratic(false),
                               softLinear(false));
    }
    return v;
}

}  // namespace optcon
}  // namespace ct
