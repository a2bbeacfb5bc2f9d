#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#include <ct/core/common/Checks.h>
#include <ct/core/derivatives/codegen/ADCGScalar.h>

namespace ct {
namespace optcon {

/**
 * @brief One term of a constraint container: a vector-valued function g(x, u, t) in R^k with
 * bounds lb <= g(x, u, t) <= ub (an infinite bound is no bound; lb = ub is an equality).
 *
 * A term gives its value, its Jacobians dg/dx (k x n) and dg/du (k x m), their structural
 * non-zeros, and, for the code-generating ConstraintContainerAD, a value traced on
 * ct::core::ADCGScalar. The built-in terms write g once as a template on the scalar, use it for
 * the plain and the traced value, and give analytic Jacobians and exact sparsity patterns
 * (AnalyticConstraintBase). A user's term must give evaluate(); its Jacobians then default to
 * central differences and its pattern to dense. The `...Into` variants write into a caller's
 * buffer: the containers use them so that an evaluation allocates nothing. Bounds are checked
 * when set: NaN, lb > ub, lb = +inf or ub = -inf throw a ct::Error naming the term, the index
 * and both values.
 * Usage: `constraints.addIntermediateConstraint(std::make_shared<ControlInputConstraint<2, 1>>(
 * u_lb, u_ub), false);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class ConstraintBase {
public:
    using StateVectorT = Eigen::Matrix<SCALAR, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<SCALAR, CONTROL_DIM, 1>;
    using VectorXs = Eigen::Matrix<SCALAR, Eigen::Dynamic, 1>;
    using MatrixXs = Eigen::Matrix<SCALAR, Eigen::Dynamic, Eigen::Dynamic>;
    using state_vector_t = StateVectorT;  //!< the original toolbox's name
    using control_vector_t = ControlVectorT;
    using TracedState = Eigen::Matrix<core::ADCGScalar, STATE_DIM, 1>;
    using TracedControl = Eigen::Matrix<core::ADCGScalar, CONTROL_DIM, 1>;
    using TracedVector = Eigen::Matrix<core::ADCGScalar, Eigen::Dynamic, 1>;

    //! stateDim and controlDim are checked against the template sizes (Eigen::Dynamic: any).
    ConstraintBase(int stateDim, int controlDim, std::string name)
        : stateDim_(stateDim), controlDim_(controlDim), name_(std::move(name)) {
        core::checkDimensionArgument(STATE_DIM, stateDim, name_.c_str(), "state dimension");
        core::checkDimensionArgument(CONTROL_DIM, controlDim, name_.c_str(), "control dimension");
    }
    ConstraintBase(const ConstraintBase& other) = default;
    ConstraintBase& operator=(const ConstraintBase&) = delete;
    virtual ~ConstraintBase() = default;

    virtual ConstraintBase* clone() const = 0;

    //! g(x, u, t), of size getConstraintSize().
    virtual VectorXs evaluate(const StateVectorT& x, const ControlVectorT& u, SCALAR t) = 0;
    //! Writes g(x, u, t) into g (of size getConstraintSize()). Default: a copy of evaluate().
    virtual void evaluateInto(const StateVectorT& x, const ControlVectorT& u, SCALAR t,
                              Eigen::Ref<VectorXs> g) {
        const VectorXs v = evaluate(x, u, t);
        if (v.size() != g.size()) {
            std::ostringstream os;
            os << "constraint '" << name_ << "': evaluate() returned " << v.size()
               << " values, getConstraintSize() is " << g.size();
            throw ct::Error(os.str());
        }
        g = v;
    }

    //! dg/dx, k x n. Default: central differences of evaluate() (built-in terms are analytic).
    virtual MatrixXs jacobianState(const StateVectorT& x, const ControlVectorT& u, SCALAR t) {
        return centralDifferences(x, stateDim_,
                                  [&](const StateVectorT& xp) { return evaluate(xp, u, t); });
    }
    //! dg/du, k x m. Default: central differences of evaluate() (built-in terms are analytic).
    virtual MatrixXs jacobianInput(const StateVectorT& x, const ControlVectorT& u, SCALAR t) {
        return centralDifferences(u, controlDim_,
                                  [&](const ControlVectorT& up) { return evaluate(x, up, t); });
    }
    //! Writes dg/dx into J (k x n). Default: a copy of jacobianState().
    virtual void jacobianStateInto(const StateVectorT& x, const ControlVectorT& u, SCALAR t,
                                   Eigen::Ref<MatrixXs> J) {
        copyJacobian(jacobianState(x, u, t), J, "jacobianState");
    }
    //! Writes dg/du into J (k x m). Default: a copy of jacobianInput().
    virtual void jacobianInputInto(const StateVectorT& x, const ControlVectorT& u, SCALAR t,
                                   Eigen::Ref<MatrixXs> J) {
        copyJacobian(jacobianInput(x, u, t), J, "jacobianInput");
    }
    //! The values of dg/dx at the entries of sparsityPatternState(), in its order.
    VectorXs jacobianStateSparse(const StateVectorT& x, const ControlVectorT& u, SCALAR t) {
        Eigen::VectorXi rows, cols;
        sparsityPatternState(rows, cols);
        return gather(jacobianState(x, u, t), rows, cols);
    }
    //! The values of dg/du at the entries of sparsityPatternInput(), in its order.
    VectorXs jacobianInputSparse(const StateVectorT& x, const ControlVectorT& u, SCALAR t) {
        Eigen::VectorXi rows, cols;
        sparsityPatternInput(rows, cols);
        return gather(jacobianInput(x, u, t), rows, cols);
    }

    //! k, the number of rows of g.
    virtual size_t getConstraintSize() const { return static_cast<size_t>(lb_.size()); }
    const VectorXs& getLowerBound() const { return lb_; }
    const VectorXs& getUpperBound() const { return ub_; }

    //! The number of structural non-zeros of dg/dx (default: dense, k n).
    virtual size_t getNumNonZerosJacobianState() const {
        return getConstraintSize() * static_cast<size_t>(stateDim_);
    }
    //! The number of structural non-zeros of dg/du (default: dense, k m).
    virtual size_t getNumNonZerosJacobianInput() const {
        return getConstraintSize() * static_cast<size_t>(controlDim_);
    }
    //! Row and column of each structural non-zero of dg/dx (default: dense, row by row).
    virtual void sparsityPatternState(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
        genDenseIndices(static_cast<int>(getConstraintSize()), stateDim_, rows, cols);
    }
    //! Row and column of each structural non-zero of dg/du (default: dense, row by row).
    virtual void sparsityPatternInput(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
        genDenseIndices(static_cast<int>(getConstraintSize()), controlDim_, rows, cols);
    }

    //! g(x, u, t) recorded on the tracing scalar (for ConstraintContainerAD).
    virtual TracedVector evaluateTraced(const TracedState& /*x*/, const TracedControl& /*u*/,
                                        core::ADCGScalar /*t*/) const {
        throw ct::Error("constraint '" + name_ +
                        "' cannot be traced for code generation; use it in a "
                        "ConstraintContainerAnalytical");
    }
    virtual bool isTraceable() const { return false; }

    void setName(const std::string& name) { name_ = name; }
    const std::string& getName() const { return name_; }
    //! The original toolbox's form of getName().
    void getName(std::string& name) const { name = name_; }
    int stateDim() const { return stateDim_; }
    int controlDim() const { return controlDim_; }

protected:
    /**
     * @brief Sets the bounds after checking them: equal sizes, no NaN, lb <= ub, lb != +inf and
     * ub != -inf; a ct::Error names this term, the index and both values.
     */
    void setBounds(const VectorXs& lb, const VectorXs& ub) {
        if (lb.size() != ub.size()) {
            std::ostringstream os;
            os << name_ << ": the lower bound has size " << lb.size() << ", the upper bound "
               << ub.size();
            throw ct::Error(os.str());
        }
        for (Eigen::Index i = 0; i < lb.size(); ++i) {
            const double l = core::ScalarTraits<SCALAR>::toDouble(lb(i));
            const double u = core::ScalarTraits<SCALAR>::toDouble(ub(i));
            const char* problem = nullptr;
            if (std::isnan(l) || std::isnan(u))
                problem = "a NaN bound";
            else if (l > u)
                problem = "lower bound > upper bound";
            else if (l == std::numeric_limits<double>::infinity() ||
                     u == -std::numeric_limits<double>::infinity())
                problem = "an infeasible infinite bound";
            if (problem) {
                std::ostringstream os;
                os << name_ << ": " << problem << " at index " << i << ": lb = " << l
                   << ", ub = " << u;
                throw ct::Error(os.str());
            }
        }
        lb_ = lb;
        ub_ = ub;
    }

    //! A coefficient of the term as a value of scalar T (the traced scalar takes it as a double).
    template <typename T>
    static T lift(const SCALAR& v) {
        if constexpr (std::is_same<T, core::ADCGScalar>::value)
            return T(core::ScalarTraits<SCALAR>::toDouble(v));
        else
            return T(v);
    }
    //! Whether evaluateTraced can take this term's coefficients as doubles.
    static constexpr bool kTraceableScalar = std::is_floating_point<SCALAR>::value;

    //! The rows x cols dense pattern, row by row.
    static void genDenseIndices(int rows, int cols, Eigen::VectorXi& iRows,
                                Eigen::VectorXi& jCols) {
        iRows.resize(rows * cols);
        jCols.resize(rows * cols);
        int k = 0;
        for (int i = 0; i < rows; ++i)
            for (int j = 0; j < cols; ++j, ++k) {
                iRows(k) = i;
                jCols(k) = j;
            }
    }

    int stateDim_, controlDim_;
    VectorXs lb_, ub_;
    std::string name_;

private:
    //! d g / d v by central differences over the first dim entries of v, g(v) giving k values.
    template <typename V, typename G>
    MatrixXs centralDifferences(const V& v, int dim, G&& g) const {
        MatrixXs J(getConstraintSize(), dim);
        V vp = v;
        for (int i = 0; i < dim; ++i) {
            const SCALAR h = step(v(i));
            vp(i) = v(i) + h;
            const VectorXs gp = g(vp);
            vp(i) = v(i) - h;
            const VectorXs gm = g(vp);
            vp(i) = v(i);
            J.col(i) = (gp - gm) / (SCALAR(2) * h);
        }
        return J;
    }
    static SCALAR step(const SCALAR& v) {
        using std::abs;
        using std::cbrt;
        const SCALAR eps = SCALAR(cbrt(std::numeric_limits<double>::epsilon()));
        return eps * (SCALAR(1) + abs(v));
    }
    void copyJacobian(const MatrixXs& from, Eigen::Ref<MatrixXs> to, const char* which) const {
        if (from.rows() != to.rows() || from.cols() != to.cols()) {
            std::ostringstream os;
            os << "constraint '" << name_ << "': " << which << "() returned a " << from.rows()
               << "x" << from.cols() << " matrix, expected " << to.rows() << "x" << to.cols();
            throw ct::Error(os.str());
        }
        to = from;
    }
    static VectorXs gather(const MatrixXs& J, const Eigen::VectorXi& rows,
                           const Eigen::VectorXi& cols) {
        VectorXs v(rows.size());
        for (Eigen::Index k = 0; k < rows.size(); ++k)
            v(k) = J(rows(k), cols(k));
        return v;
    }
};

}  // namespace optcon
}  // namespace ct
