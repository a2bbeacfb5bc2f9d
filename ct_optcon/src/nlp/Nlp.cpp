#include <ct/core/common/Error.h>
#include <ct/optcon/nlp/Nlp.h>

#include <map>
#include <string>
#include <utility>

namespace ct {
namespace optcon {

namespace {

std::string count(size_t n) {
    return std::to_string(n);
}

void checkFiniteResult(const Eigen::Ref<const Eigen::VectorXd>& v, const std::string& where) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if (!std::isfinite(v(i)))
            throw ct::Error(where + ": entry " + std::to_string(i) + " is not finite (" +
                            std::to_string(v(i)) + ")");
}

// The term's result size against what it declared.
void checkTermSize(Eigen::Index got, size_t declared, size_t term, const char* what) {
    if (got != static_cast<Eigen::Index>(declared))
        throw ct::Error("DiscreteConstraintContainerBase: constraint term " + count(term) +
                        " returned " + std::to_string(got) + " " + what + ", it declared " +
                        count(declared));
}

}  // namespace

// ---- DiscreteConstraintContainerBase -----------------------------------------------------------

size_t DiscreteConstraintContainerBase::getConstraintsCount() const {
    size_t n = 0;
    for (const auto& c : constraints_)
        n += c->getConstraintSize();
    return n;
}

size_t DiscreteConstraintContainerBase::getNonZerosJacobianCount() const {
    size_t n = 0;
    for (const auto& c : constraints_)
        n += c->getNumNonZerosJacobian();
    return n;
}

void DiscreteConstraintContainerBase::evalConstraints(MapVecXs& c_nlp) {
    prepareEvaluation();
    Eigen::Index row = 0;
    for (size_t t = 0; t < constraints_.size(); ++t) {
        const VectorXs v = constraints_[t]->eval();
        checkTermSize(v.size(), constraints_[t]->getConstraintSize(), t, "values");
        if (row + v.size() > c_nlp.size())
            throw ct::Error("DiscreteConstraintContainerBase::evalConstraints: the output has " +
                            std::to_string(c_nlp.size()) + " entries, the terms more");
        c_nlp.segment(row, v.size()) = v;
        row += v.size();
    }
}

void DiscreteConstraintContainerBase::evalSparseJacobian(MapVecXs& jac_nlp, const int nzz) {
    prepareJacobianEvaluation();
    Eigen::Index pos = 0;
    for (size_t t = 0; t < constraints_.size(); ++t) {
        const VectorXs v = constraints_[t]->evalSparseJacobian();
        checkTermSize(v.size(), constraints_[t]->getNumNonZerosJacobian(), t, "Jacobian non-zeros");
        if (pos + v.size() > nzz || pos + v.size() > jac_nlp.size())
            throw ct::Error("DiscreteConstraintContainerBase::evalSparseJacobian: room for " +
                            std::to_string(nzz) + " non-zeros, the terms have more");
        jac_nlp.segment(pos, v.size()) = v;
        pos += v.size();
    }
}

void DiscreteConstraintContainerBase::getSparsityPattern(MapVecXi& iRow_nlp, MapVecXi& jCol_nlp,
                                                         const int nnz_jac_g) {
    Eigen::Index pos = 0;
    int row = 0;
    for (size_t t = 0; t < constraints_.size(); ++t) {
        const size_t nnz = constraints_[t]->getNumNonZerosJacobian();
        Eigen::VectorXi r(static_cast<Eigen::Index>(nnz)), c(static_cast<Eigen::Index>(nnz));
        constraints_[t]->genSparsityPattern(r, c);
        checkTermSize(r.size(), nnz, t, "pattern rows");
        checkTermSize(c.size(), nnz, t, "pattern columns");
        if (pos + r.size() > nnz_jac_g)
            throw ct::Error("DiscreteConstraintContainerBase::getSparsityPattern: room for " +
                            std::to_string(nnz_jac_g) + " non-zeros, the terms have more");
        const int size = static_cast<int>(constraints_[t]->getConstraintSize());
        for (Eigen::Index i = 0; i < r.size(); ++i) {
            if (r(i) < 0 || r(i) >= size)
                throw ct::Error("DiscreteConstraintContainerBase: constraint term " + count(t) +
                                " has a non-zero in row " + std::to_string(r(i)) + " of " +
                                std::to_string(size));
            iRow_nlp(pos + i) = row + r(i);
            jCol_nlp(pos + i) = c(i);
        }
        pos += r.size();
        row += size;
    }
}

void DiscreteConstraintContainerBase::getBounds(MapVecXs& lowerBound, MapVecXs& upperBound) {
    Eigen::Index row = 0;
    for (size_t t = 0; t < constraints_.size(); ++t) {
        const VectorXs lb = constraints_[t]->getLowerBound();
        const VectorXs ub = constraints_[t]->getUpperBound();
        checkTermSize(lb.size(), constraints_[t]->getConstraintSize(), t, "lower bounds");
        checkTermSize(ub.size(), constraints_[t]->getConstraintSize(), t, "upper bounds");
        lowerBound.segment(row, lb.size()) = lb;
        upperBound.segment(row, ub.size()) = ub;
        row += lb.size();
    }
}

bool DiscreteConstraintContainerBase::hasHessian() const {
    for (const auto& c : constraints_)
        if (!c->hasHessian())
            return false;
    return true;
}

void DiscreteConstraintContainerBase::getSparsityPatternHessian(Eigen::VectorXi& iRow,
                                                                Eigen::VectorXi& jCol) {
    std::vector<int> rows, cols;
    for (const auto& c : constraints_) {
        Eigen::VectorXi r, k;
        c->genSparsityPatternHessian(r, k);
        if (r.size() != k.size())
            throw ct::Error("DiscreteConstraintContainerBase: a Hessian pattern has " +
                            std::to_string(r.size()) + " rows and " + std::to_string(k.size()) +
                            " columns");
        rows.insert(rows.end(), r.data(), r.data() + r.size());
        cols.insert(cols.end(), k.data(), k.data() + k.size());
    }
    iRow = Eigen::Map<Eigen::VectorXi>(rows.data(), static_cast<Eigen::Index>(rows.size()));
    jCol = Eigen::Map<Eigen::VectorXi>(cols.data(), static_cast<Eigen::Index>(cols.size()));
}

void DiscreteConstraintContainerBase::sparseHessianValues(const VectorXs& optVec,
                                                          const VectorXs& lambda,
                                                          VectorXs& sparseHes) {
    std::vector<double> values;
    Eigen::Index row = 0;
    for (const auto& c : constraints_) {
        const Eigen::Index size = static_cast<Eigen::Index>(c->getConstraintSize());
        VectorXs h;
        c->sparseHessianValues(optVec, lambda.segment(row, size), h);
        values.insert(values.end(), h.data(), h.data() + h.size());
        row += size;
    }
    sparseHes = Eigen::Map<VectorXs>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// ---- Nlp ---------------------------------------------------------------------------------------

void Nlp::requireVariables(const char* where) const {
    if (!optVariables_)
        throw ct::Error(std::string("Nlp::") + where + ": the program has no variables " +
                        "(set optVariables_ in its constructor)");
}

size_t Nlp::getVarCount() const {
    requireVariables("getVarCount");
    return optVariables_->size();
}

double Nlp::evaluateCostFun() {
    if (!costEvaluator_)
        throw ct::Error("Nlp::evaluateCostFun: the program has no objective (costEvaluator_)");
    const double f = costEvaluator_->eval();
    if (!std::isfinite(f))
        throw ct::Error("Nlp::evaluateCostFun: the objective is not finite (" + std::to_string(f) +
                        ")");
    return f;
}

void Nlp::evaluateCostGradient(const size_t n, MapVecXs& grad) {
    if (!costEvaluator_)
        throw ct::Error("Nlp::evaluateCostGradient: the program has no objective");
    if (n != getVarCount() || grad.size() != static_cast<Eigen::Index>(n))
        throw ct::Error("Nlp::evaluateCostGradient: the gradient has " + count(n) +
                        " entries, the program " + count(getVarCount()) + " variables");
    costEvaluator_->evalGradient(n, grad);
    checkFiniteResult(grad, "Nlp::evaluateCostGradient");
}

size_t Nlp::getConstraintsCount() const {
    return constraints_ ? constraints_->getConstraintsCount() : 0;
}

size_t Nlp::getNonZeroJacobianCount() const {
    return constraints_ ? constraints_->getNonZerosJacobianCount() : 0;
}

void Nlp::evaluateConstraints(MapVecXs& values) {
    if (values.size() != static_cast<Eigen::Index>(getConstraintsCount()))
        throw ct::Error("Nlp::evaluateConstraints: room for " + std::to_string(values.size()) +
                        " values, the program has " + count(getConstraintsCount()) +
                        " constraints");
    if (constraints_)
        constraints_->evalConstraints(values);
    checkFiniteResult(values, "Nlp::evaluateConstraints");
}

void Nlp::evaluateConstraintJacobian(const int nele_jac, MapVecXs& jac) {
    if (nele_jac != static_cast<int>(getNonZeroJacobianCount()) || jac.size() != nele_jac)
        throw ct::Error("Nlp::evaluateConstraintJacobian: room for " + std::to_string(nele_jac) +
                        " non-zeros, the program has " + count(getNonZeroJacobianCount()));
    if (constraints_)
        constraints_->evalSparseJacobian(jac, nele_jac);
    checkFiniteResult(jac, "Nlp::evaluateConstraintJacobian");
}

void Nlp::getSparsityPatternJacobian(const int nele_jac, MapVecXi& iRow, MapVecXi& jCol) {
    if (nele_jac != static_cast<int>(getNonZeroJacobianCount()))
        throw ct::Error("Nlp::getSparsityPatternJacobian: room for " + std::to_string(nele_jac) +
                        " non-zeros, the program has " + count(getNonZeroJacobianCount()));
    if (constraints_)
        constraints_->getSparsityPattern(iRow, jCol, nele_jac);
    const int m = static_cast<int>(getConstraintsCount()), n = static_cast<int>(getVarCount());
    for (int i = 0; i < nele_jac; ++i)
        if (iRow(i) < 0 || iRow(i) >= m || jCol(i) < 0 || jCol(i) >= n)
            throw ct::Error("Nlp::getSparsityPatternJacobian: non-zero " + std::to_string(i) +
                            " at (" + std::to_string(iRow(i)) + ", " + std::to_string(jCol(i)) +
                            ") lies outside the " + std::to_string(m) + " x " + std::to_string(n) +
                            " Jacobian");
}

void Nlp::getConstraintBounds(MapVecXs& lowerBound, MapVecXs& upperBound, const size_t m) {
    if (m != getConstraintsCount())
        throw ct::Error("Nlp::getConstraintBounds: room for " + count(m) +
                        " bounds, the program has " + count(getConstraintsCount()) +
                        " constraints");
    if (constraints_)
        constraints_->getBounds(lowerBound, upperBound);
    for (Eigen::Index i = 0; i < lowerBound.size(); ++i)
        if (std::isnan(lowerBound(i)) || std::isnan(upperBound(i)) || lowerBound(i) > upperBound(i))
            throw ct::Error("Nlp: constraint " + std::to_string(i) + " has lower bound " +
                            std::to_string(lowerBound(i)) + " above its upper bound " +
                            std::to_string(upperBound(i)) + " (or NaN): infeasible bounds");
}

void Nlp::getVariableBounds(MapVecXs& lowerBound, MapVecXs& upperBound, const size_t n) const {
    if (n != getVarCount())
        throw ct::Error("Nlp::getVariableBounds: room for " + count(n) +
                        " bounds, the program has " + count(getVarCount()) + " variables");
    optVariables_->getLowerBounds(lowerBound);
    optVariables_->getUpperBounds(upperBound);
}

void Nlp::extractOptimizationVars(const MapConstVecXs& x, bool isNew) {
    requireVariables("extractOptimizationVars");
    if (!x.allFinite())
        throw ct::Error("Nlp::extractOptimizationVars: the solver's point is not finite");
    if (isNew) {
        optVariables_->setOptimizationVars(static_cast<size_t>(x.size()), x.data());
        updateProblem();
    }
}

void Nlp::getInitialGuess(const size_t n, MapVecXs& x) const {
    requireVariables("getInitialGuess");
    optVariables_->getInitialGuess(n, x);
}

void Nlp::extractIpoptSolution(const MapConstVecXs& x, const MapConstVecXs& zL,
                               const MapConstVecXs& zU, const MapConstVecXs& lambda) {
    requireVariables("extractIpoptSolution");
    optVariables_->setNewIpoptSolution(x, zL, zU, lambda);
}

const Nlp::VectorXs& Nlp::getOptimizationVars() const {
    requireVariables("getOptimizationVars");
    return optVariables_->getOptimizationVars();
}

bool Nlp::hasHessian() const {
    return costEvaluator_ && costEvaluator_->hasHessian() &&
           (!constraints_ || constraints_->hasHessian());
}

void Nlp::buildHessianStructure() {
    if (hessianBuilt_)
        return;
    if (!hasHessian())
        throw ct::Error("Nlp: the exact Hessian needs the objective's and every constraint's " +
                        std::string("Hessian; use hessian_approximation_ limited-memory"));
    Eigen::VectorXi cr, cc, gr, gc;
    costEvaluator_->getSparsityPatternHessian(cr, cc);
    if (constraints_)
        constraints_->getSparsityPatternHessian(gr, gc);
    const int n = static_cast<int>(getVarCount());
    std::map<std::pair<int, int>, int> slots;
    auto slotOf = [&](int r, int c) {
        if (r < 0 || c < 0 || r >= n || c >= n)
            throw ct::Error("Nlp: a Hessian entry at (" + std::to_string(r) + ", " +
                            std::to_string(c) + ") lies outside the " + std::to_string(n) + " x " +
                            std::to_string(n) + " matrix");
        if (r < c)
            std::swap(r, c);  // the symmetric partner in the lower triangle
        const auto it = slots.emplace(std::make_pair(r, c), static_cast<int>(slots.size()));
        return it.first->second;
    };
    costSlot_.clear();
    constraintSlot_.clear();
    if (cr.size() != cc.size() || gr.size() != gc.size())
        throw ct::Error("Nlp: a Hessian pattern has different numbers of rows and columns");
    for (Eigen::Index i = 0; i < cr.size(); ++i)
        costSlot_.push_back(slotOf(cr(i), cc(i)));
    for (Eigen::Index i = 0; i < gr.size(); ++i)
        constraintSlot_.push_back(slotOf(gr(i), gc(i)));
    hesRows_.resize(static_cast<Eigen::Index>(slots.size()));
    hesCols_.resize(static_cast<Eigen::Index>(slots.size()));
    for (const auto& s : slots) {
        hesRows_(s.second) = s.first.first;
        hesCols_(s.second) = s.first.second;
    }
    hessianBuilt_ = true;
}

size_t Nlp::getNonZeroHessianCount() {
    if (!hasHessian())
        return 0;
    buildHessianStructure();
    return static_cast<size_t>(hesRows_.size());
}

void Nlp::getSparsityPatternHessian(const int nele_hes, MapVecXi& iRow, MapVecXi& jCol) {
    buildHessianStructure();
    if (nele_hes != hesRows_.size())
        throw ct::Error("Nlp::getSparsityPatternHessian: room for " + std::to_string(nele_hes) +
                        " entries, the Hessian has " + std::to_string(hesRows_.size()));
    iRow = hesRows_;
    jCol = hesCols_;
}

void Nlp::evaluateHessian(const int nele_hes, MapVecXs& hes, const double obj_fac,
                          MapConstVecXs& lambda) {
    buildHessianStructure();
    if (nele_hes != hesRows_.size())
        throw ct::Error("Nlp::evaluateHessian: room for " + std::to_string(nele_hes) +
                        " entries, the Hessian has " + std::to_string(hesRows_.size()));
    hes.setZero();
    const VectorXs& w = getOptimizationVars();
    lambdaBuf_ = lambda;
    costEvaluator_->sparseHessianValues(w, lambdaBuf_, costHes_);
    if (costHes_.size() != static_cast<Eigen::Index>(costSlot_.size()))
        throw ct::Error("Nlp::evaluateHessian: the objective gave " +
                        std::to_string(costHes_.size()) + " Hessian values for a pattern of " +
                        count(costSlot_.size()));
    for (size_t i = 0; i < costSlot_.size(); ++i)
        hes(costSlot_[i]) += obj_fac * costHes_(static_cast<Eigen::Index>(i));
    if (constraints_) {
        constraints_->sparseHessianValues(w, lambdaBuf_, constraintHes_);
        if (constraintHes_.size() != static_cast<Eigen::Index>(constraintSlot_.size()))
            throw ct::Error("Nlp::evaluateHessian: the constraints gave " +
                            std::to_string(constraintHes_.size()) +
                            " Hessian values for a pattern of " + count(constraintSlot_.size()));
        for (size_t i = 0; i < constraintSlot_.size(); ++i)
            hes(constraintSlot_[i]) += constraintHes_(static_cast<Eigen::Index>(i));
    }
    checkFiniteResult(hes, "Nlp::evaluateHessian");
}

}  // namespace optcon
}  // namespace ct
