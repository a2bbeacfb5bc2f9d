#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>

#include <ct/core/common/Error.h>

namespace ct {
namespace optcon {

/**
 * @brief The variables w of a nonlinear program with their bounds w_lb <= w <= w_ub, the initial
 * guess, and the multipliers an NLP solver returns (bounds: zLow_, zUpper_; constraints:
 * lambda_). Unbounded entries hold -/+infinity.
 * Usage: `auto w = std::make_shared<OptVector>(2); w->setInitGuess(Eigen::Vector2d(1, 1));`
 */
class OptVector {
public:
    using VectorXs = Eigen::VectorXd;
    using MapVecXs = Eigen::Map<VectorXs>;
    using MapConstVecXs = Eigen::Map<const VectorXs>;

    explicit OptVector(size_t n = 0) { resizeOptimizationVars(n); }
    virtual ~OptVector() = default;

    //! n variables, all zero and unbounded, no guess.
    void resizeOptimizationVars(size_t n) {
        const Eigen::Index s = static_cast<Eigen::Index>(n);
        x_.setZero(s);
        xInit_.setZero(s);
        zLow_.setZero(s);
        zUpper_.setZero(s);
        xLb_.setConstant(s, -std::numeric_limits<double>::infinity());
        xUb_.setConstant(s, std::numeric_limits<double>::infinity());
        initialGuess_ = false;
    }
    //! All variables (and the guess) zero.
    void setZero() {
        x_.setZero();
        xInit_.setZero();
    }
    size_t size() const { return static_cast<size_t>(x_.size()); }

    //! The point the solver starts from; must have size() finite entries.
    void setInitGuess(const VectorXs& x) {
        if (x.size() != x_.size())
            throw ct::Error("OptVector::setInitGuess: the guess has " + std::to_string(x.size()) +
                            " entries, the program " + std::to_string(x_.size()) + " variables");
        if (!x.allFinite())
            throw ct::Error("OptVector::setInitGuess: the guess is not finite");
        xInit_ = x;
        x_ = x;
        initialGuess_ = true;
    }
    bool isInitialGuess() const { return initialGuess_; }
    void getInitialGuess(size_t n, MapVecXs& x) const {
        checkLength(n, "getInitialGuess");
        x = initialGuess_ ? xInit_ : x_;
    }

    //! Bounds on the variables (size() entries each, lb <= ub, no NaN).
    void setBounds(const VectorXs& lb, const VectorXs& ub) {
        if (lb.size() != x_.size() || ub.size() != x_.size())
            throw ct::Error("OptVector::setBounds: the bounds have " + std::to_string(lb.size()) +
                            " and " + std::to_string(ub.size()) + " entries, expected " +
                            std::to_string(x_.size()));
        for (Eigen::Index i = 0; i < lb.size(); ++i)
            if (std::isnan(lb(i)) || std::isnan(ub(i)) || lb(i) > ub(i))
                throw ct::Error("OptVector::setBounds: variable " + std::to_string(i) +
                                " has lower bound " + std::to_string(lb(i)) + " > upper bound " +
                                std::to_string(ub(i)) + " (or NaN)");
        xLb_ = lb;
        xUb_ = ub;
    }
    void getLowerBounds(MapVecXs& lb) const { lb = xLb_; }
    void getUpperBounds(MapVecXs& ub) const { ub = xUb_; }
    const VectorXs& getLowerBounds() const { return xLb_; }
    const VectorXs& getUpperBounds() const { return xUb_; }

    //! The current point (the solver's latest, or the guess).
    const VectorXs& getOptimizationVars() const { return x_; }
    void setOptimizationVars(const VectorXs& x) {
        checkLength(static_cast<size_t>(x.size()), "setOptimizationVars");
        x_ = x;
    }
    void setOptimizationVars(size_t n, const double* x) {
        checkLength(n, "setOptimizationVars");
        x_ = MapConstVecXs(x, static_cast<Eigen::Index>(n));
    }

    //! The solver's final point and multipliers.
    void setNewIpoptSolution(const MapConstVecXs& x, const MapConstVecXs& zL,
                             const MapConstVecXs& zU, const MapConstVecXs& lambda) {
        x_ = x;
        zLow_ = zL;
        zUpper_ = zU;
        lambda_ = lambda;
    }
    const VectorXs& getLowerBoundMultipliers() const { return zLow_; }
    const VectorXs& getUpperBoundMultipliers() const { return zUpper_; }
    //! The constraints' multipliers of the last solve (empty before).
    const VectorXs& getConstraintMultipliers() const { return lambda_; }

protected:
    void checkLength(size_t n, const char* where) const {
        if (n != size())
            throw ct::Error(std::string("OptVector::") + where + ": got " + std::to_string(n) +
                            " entries, the program has " + std::to_string(size()) + " variables");
    }

    VectorXs x_, xInit_, xLb_, xUb_, zLow_, zUpper_, lambda_;
    bool initialGuess_ = false;
};

}  // namespace optcon
}  // namespace ct
