#pragma once

// Small nonlinear programs with known solutions, written as a user of the original toolbox
// writes them: an OptVector, a cost evaluator and constraint terms in a container.

#include <ct/optcon/nlp/nlp.h>

#include <cmath>
#include <functional>
#include <limits>

namespace ct_test {

using ct::optcon::DiscreteConstraintBase;
using ct::optcon::DiscreteConstraintContainerBase;
using ct::optcon::DiscreteCostEvaluatorBase;
using ct::optcon::Nlp;
using ct::optcon::OptVector;

constexpr double kInf = std::numeric_limits<double>::infinity();

//! f(w) with its gradient and (optional) lower-triangle dense Hessian, as callables.
class FunctionCost : public DiscreteCostEvaluatorBase {
public:
    using Value = std::function<double(const Eigen::VectorXd&)>;
    using Gradient = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
    using Hessian = std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>;
    FunctionCost(std::shared_ptr<OptVector> w, Value f, Gradient g, Hessian h = nullptr)
        : w_(std::move(w)), f_(std::move(f)), g_(std::move(g)), h_(std::move(h)) {}
    double eval() override { return f_(w_->getOptimizationVars()); }
    void evalGradient(size_t, MapVecXs& grad) override { grad = g_(w_->getOptimizationVars()); }
    bool hasHessian() const override { return bool(h_); }
    void getSparsityPatternHessian(Eigen::VectorXi& iRow, Eigen::VectorXi& jCol) override {
        lowerTriangle(static_cast<int>(w_->size()), iRow, jCol);
    }
    void sparseHessianValues(const Eigen::VectorXd& w, const Eigen::VectorXd&,
                             Eigen::VectorXd& hes) override {
        hes = lowerValues(h_(w));
    }

    static void lowerTriangle(int n, Eigen::VectorXi& iRow, Eigen::VectorXi& jCol) {
        iRow.resize(n * (n + 1) / 2);
        jCol.resize(n * (n + 1) / 2);
        int k = 0;
        for (int r = 0; r < n; ++r)
            for (int c = 0; c <= r; ++c, ++k) {
                iRow(k) = r;
                jCol(k) = c;
            }
    }
    static Eigen::VectorXd lowerValues(const Eigen::MatrixXd& H) {
        const int n = static_cast<int>(H.rows());
        Eigen::VectorXd v(n * (n + 1) / 2);
        int k = 0;
        for (int r = 0; r < n; ++r)
            for (int c = 0; c <= r; ++c)
                v(k++) = H(r, c);
        return v;
    }

private:
    std::shared_ptr<OptVector> w_;
    Value f_;
    Gradient g_;
    Hessian h_;
};

//! lb <= g(w) <= ub with a dense Jacobian and, optionally, sum_i lambda_i d2g_i/dw2.
class FunctionConstraint : public DiscreteConstraintBase {
public:
    using Values = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
    using Jacobian = std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>;
    using Hessian = std::function<Eigen::MatrixXd(const Eigen::VectorXd&, const Eigen::VectorXd&)>;
    FunctionConstraint(std::shared_ptr<OptVector> w, Eigen::VectorXd lb, Eigen::VectorXd ub,
                       Values g, Jacobian J, Hessian h = nullptr)
        : w_(std::move(w)),
          lb_(std::move(lb)),
          ub_(std::move(ub)),
          g_(std::move(g)),
          J_(std::move(J)),
          h_(std::move(h)) {}
    VectorXs eval() override { return g_(w_->getOptimizationVars()); }
    VectorXs evalSparseJacobian() override {
        const Eigen::MatrixXd J = J_(w_->getOptimizationVars());
        Eigen::VectorXd v(J.size());
        int k = 0;
        for (int r = 0; r < J.rows(); ++r)
            for (int c = 0; c < J.cols(); ++c)
                v(k++) = J(r, c);
        return v;
    }
    size_t getNumNonZerosJacobian() override { return size_t(lb_.size()) * w_->size(); }
    void genSparsityPattern(Eigen::VectorXi& iRow, Eigen::VectorXi& jCol) override {
        genBlockIndices(0, size_t(lb_.size()), w_->size(), iRow, jCol, 0);
    }
    VectorXs getLowerBound() override { return lb_; }
    VectorXs getUpperBound() override { return ub_; }
    size_t getConstraintSize() override { return size_t(lb_.size()); }
    bool hasHessian() const override { return bool(h_); }
    void genSparsityPatternHessian(Eigen::VectorXi& iRow, Eigen::VectorXi& jCol) override {
        FunctionCost::lowerTriangle(static_cast<int>(w_->size()), iRow, jCol);
    }
    void sparseHessianValues(const Eigen::VectorXd& w, const Eigen::VectorXd& lambda,
                             Eigen::VectorXd& hes) override {
        hes = FunctionCost::lowerValues(h_(w, lambda));
    }

private:
    std::shared_ptr<OptVector> w_;
    Eigen::VectorXd lb_, ub_;
    Values g_;
    Jacobian J_;
    Hessian h_;
};

class Constraints : public DiscreteConstraintContainerBase {
public:
    void add(std::shared_ptr<DiscreteConstraintBase> c) { constraints_.push_back(std::move(c)); }
};

//! An Nlp assembled from the parts above.
class FunctionNlp : public Nlp {
public:
    FunctionNlp(std::shared_ptr<OptVector> w, std::shared_ptr<DiscreteCostEvaluatorBase> cost,
                std::shared_ptr<DiscreteConstraintContainerBase> constraints) {
        optVariables_ = std::move(w);
        costEvaluator_ = std::move(cost);
        constraints_ = std::move(constraints);
    }
    void updateProblem() override { ++updates; }
    int updates = 0;
};

inline Eigen::VectorXd vec(std::initializer_list<double> v) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
    Eigen::Index i = 0;
    for (double e : v)
        x(i++) = e;
    return x;
}

/**
 * Hock-Schittkowski problem 71 (Ipopt's documentation example): min w1 w4 (w1 + w2 + w3) + w3
 * s.t. w1 w2 w3 w4 >= 25, w1^2 + w2^2 + w3^2 + w4^2 = 40, 1 <= w <= 5, start (1, 5, 5, 1).
 * Solution (Hock and Schittkowski 1981): w* = (1, 4.74299963, 3.82114998, 1.37940829),
 * f* = 17.0140173. With the exact Hessian unless limitedMemory.
 */
inline std::shared_ptr<FunctionNlp> hs071(bool withHessian = true, double gradientError = 0.0) {
    auto w = std::make_shared<OptVector>(4);
    w->setBounds(Eigen::VectorXd::Constant(4, 1.0), Eigen::VectorXd::Constant(4, 5.0));
    w->setInitGuess(vec({1, 5, 5, 1}));
    auto f = [](const Eigen::VectorXd& x) { return x(0) * x(3) * (x(0) + x(1) + x(2)) + x(2); };
    auto g = [gradientError](const Eigen::VectorXd& x) {
        Eigen::VectorXd d(4);
        d << x(0) * x(3) + x(3) * (x(0) + x(1) + x(2)), x(0) * x(3), x(0) * x(3) + 1.0,
            x(0) * (x(0) + x(1) + x(2));
        d(1) += gradientError;
        return d;
    };
    auto h = [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd H = Eigen::MatrixXd::Zero(4, 4);
        H(0, 0) = 2 * x(3);
        H(1, 0) = H(0, 1) = x(3);
        H(2, 0) = H(0, 2) = x(3);
        H(3, 0) = H(0, 3) = 2 * x(0) + x(1) + x(2);
        H(3, 1) = H(1, 3) = x(0);
        H(3, 2) = H(2, 3) = x(0);
        return H;
    };
    auto cost =
        std::make_shared<FunctionCost>(w, f, g, withHessian ? FunctionCost::Hessian(h) : nullptr);
    auto cv = [](const Eigen::VectorXd& x) { return vec({x.prod(), x.squaredNorm()}); };
    auto cj = [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd J(2, 4);
        J << x(1) * x(2) * x(3), x(0) * x(2) * x(3), x(0) * x(1) * x(3), x(0) * x(1) * x(2),
            2 * x.transpose();
        return J;
    };
    auto ch = [](const Eigen::VectorXd& x, const Eigen::VectorXd& l) {
        Eigen::MatrixXd H = 2.0 * l(1) * Eigen::MatrixXd::Identity(4, 4);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                if (i != j) {
                    double p = 1.0;
                    for (int k = 0; k < 4; ++k)
                        if (k != i && k != j)
                            p *= x(k);
                    H(i, j) += l(0) * p;
                }
        return H;
    };
    auto constraints = std::make_shared<Constraints>();
    constraints->add(std::make_shared<FunctionConstraint>(
        w, vec({25, 40}), vec({kInf, 40}), cv, cj,
        withHessian ? FunctionConstraint::Hessian(ch) : nullptr));
    return std::make_shared<FunctionNlp>(w, cost, constraints);
}

/**
 * Rosenbrock's function in the unit disc: min (1 - x)^2 + 100 (y - x^2)^2 s.t. x^2 + y^2 <= 1.
 * Solution (MATLAB's fmincon documentation; scipy SLSQP at tol 1e-14 agrees):
 * (0.78641515, 0.61769831), f* = 0.045674808719501.
 */
inline std::shared_ptr<FunctionNlp> rosenbrockDisc() {
    auto w = std::make_shared<OptVector>(2);
    w->setInitGuess(vec({0.0, 0.0}));
    auto f = [](const Eigen::VectorXd& x) {
        return std::pow(1 - x(0), 2) + 100 * std::pow(x(1) - x(0) * x(0), 2);
    };
    auto g = [](const Eigen::VectorXd& x) {
        return vec(
            {-2 * (1 - x(0)) - 400 * x(0) * (x(1) - x(0) * x(0)), 200 * (x(1) - x(0) * x(0))});
    };
    auto constraints = std::make_shared<Constraints>();
    constraints->add(std::make_shared<FunctionConstraint>(
        w, vec({-kInf}), vec({1.0}),
        [](const Eigen::VectorXd& x) { return vec({x.squaredNorm()}); },
        [](const Eigen::VectorXd& x) { return Eigen::MatrixXd(2 * x.transpose()); }));
    return std::make_shared<FunctionNlp>(w, std::make_shared<FunctionCost>(w, f, g), constraints);
}

/**
 * The original toolbox's two-variable example in spirit: min (x - 1)^2 + (y - 2)^2 s.t.
 * lb <= x + y <= ub. With ub = 1 the solution is the projection (0, 1), f* = 2.
 */
inline std::shared_ptr<FunctionNlp> nlp2D(double lb = -kInf, double ub = 1.0) {
    auto w = std::make_shared<OptVector>(2);
    w->setInitGuess(vec({3.0, -1.0}));
    auto f = [](const Eigen::VectorXd& x) { return std::pow(x(0) - 1, 2) + std::pow(x(1) - 2, 2); };
    auto g = [](const Eigen::VectorXd& x) { return vec({2 * (x(0) - 1), 2 * (x(1) - 2)}); };
    auto h = [](const Eigen::VectorXd&) {
        return Eigen::MatrixXd(2 * Eigen::MatrixXd::Identity(2, 2));
    };
    auto constraints = std::make_shared<Constraints>();
    constraints->add(std::make_shared<FunctionConstraint>(
        w, vec({lb}), vec({ub}), [](const Eigen::VectorXd& x) { return vec({x.sum()}); },
        [](const Eigen::VectorXd&) { return Eigen::MatrixXd::Ones(1, 2).eval(); },
        [](const Eigen::VectorXd&, const Eigen::VectorXd&) {
            return Eigen::MatrixXd::Zero(2, 2).eval();
        }));
    return std::make_shared<FunctionNlp>(w, std::make_shared<FunctionCost>(w, f, g, h),
                                         constraints);
}

}  // namespace ct_test
