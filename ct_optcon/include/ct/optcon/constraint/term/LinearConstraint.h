#pragma once

#include <vector>

#include "AnalyticConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A general linear constraint lb <= C x + D u <= ub, with C (k x n) and D (k x m).
 *
 * Its sparsity patterns are the non-zeros of C and D (row by row), and its traced value holds
 * only those products. Usage: `auto c = std::make_shared<LinearConstraint<4, 2>>(C, D, lb, ub);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class LinearConstraint
    : public AnalyticConstraintBase<LinearConstraint<STATE_DIM, CONTROL_DIM, SCALAR>, STATE_DIM,
                                    CONTROL_DIM, SCALAR> {
public:
    using Base = AnalyticConstraintBase<LinearConstraint, STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::MatrixXs;
    using typename Base::VectorXs;

    //! C has n columns and D m; C, D, lb and ub have one row per constraint; C, D finite.
    LinearConstraint(const MatrixXs& C, const MatrixXs& D, const VectorXs& lb, const VectorXs& ub)
        : Base(checkedDims(C, D, lb, ub), static_cast<int>(D.cols()), "LinearConstraint"),
          C_(C),
          D_(D) {
        this->setBounds(lb, ub);
        compress(C_, cRowStart_, cCols_, cValues_);
        compress(D_, dRowStart_, dCols_, dValues_);
    }
    LinearConstraint* clone() const override { return new LinearConstraint(*this); }

    size_t getNumNonZerosJacobianState() const override { return cCols_.size(); }
    size_t getNumNonZerosJacobianInput() const override { return dCols_.size(); }
    void sparsityPatternState(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override {
        pattern(cRowStart_, cCols_, rows, cols);
    }
    void sparsityPatternInput(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override {
        pattern(dRowStart_, dCols_, rows, cols);
    }

    const MatrixXs& C() const { return C_; }
    const MatrixXs& D() const { return D_; }

private:
    friend Base;
    static int checkedDims(const MatrixXs& C, const MatrixXs& D, const VectorXs& lb,
                           const VectorXs& ub) {
        const char* where = "LinearConstraint";
        std::ostringstream os;
        if (STATE_DIM != Eigen::Dynamic && C.cols() != STATE_DIM)
            os << "C has " << C.cols() << " columns, expected " << STATE_DIM
               << " (the number of states)";
        else if (CONTROL_DIM != Eigen::Dynamic && D.cols() != CONTROL_DIM)
            os << "D has " << D.cols() << " columns, expected " << CONTROL_DIM
               << " (the number of inputs)";
        else if (D.rows() != C.rows())
            os << "D has " << D.rows() << " rows, expected " << C.rows() << " (the rows of C)";
        else if (lb.size() != C.rows())
            os << "the lower bound has size " << lb.size() << ", expected " << C.rows()
               << " (the rows of C)";
        else if (ub.size() != C.rows())
            os << "the upper bound has size " << ub.size() << ", expected " << C.rows()
               << " (the rows of C)";
        if (!os.str().empty())
            throw ct::Error(std::string(where) + ": " + os.str());
        core::checkFinite(C, where, "C");
        core::checkFinite(D, where, "D");
        return static_cast<int>(C.cols());
    }
    // The non-zeros of M row by row (compressed rows).
    static void compress(const MatrixXs& M, std::vector<int>& rowStart, std::vector<int>& cols,
                         std::vector<SCALAR>& values) {
        rowStart.assign(1, 0);
        for (Eigen::Index i = 0; i < M.rows(); ++i) {
            for (Eigen::Index j = 0; j < M.cols(); ++j)
                if (M(i, j) != SCALAR(0)) {
                    cols.push_back(static_cast<int>(j));
                    values.push_back(M(i, j));
                }
            rowStart.push_back(static_cast<int>(cols.size()));
        }
    }
    static void pattern(const std::vector<int>& rowStart, const std::vector<int>& colsIn,
                        Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
        rows.resize(static_cast<Eigen::Index>(colsIn.size()));
        cols.resize(static_cast<Eigen::Index>(colsIn.size()));
        for (std::size_t i = 0; i + 1 < rowStart.size(); ++i)
            for (int e = rowStart[i]; e < rowStart[i + 1]; ++e) {
                rows(e) = static_cast<int>(i);
                cols(e) = colsIn[static_cast<std::size_t>(e)];
            }
    }
    template <typename T, typename X, typename U, typename Out>
    void value(const X& x, const U& u, Out&& g) const {
        for (std::size_t i = 0; i + 1 < cRowStart_.size(); ++i) {
            T sum(0.0);
            for (int e = cRowStart_[i]; e < cRowStart_[i + 1]; ++e) {
                const auto k = static_cast<std::size_t>(e);
                sum += Base::template lift<T>(cValues_[k]) * x(cCols_[k]);
            }
            for (int e = dRowStart_[i]; e < dRowStart_[i + 1]; ++e) {
                const auto k = static_cast<std::size_t>(e);
                sum += Base::template lift<T>(dValues_[k]) * u(dCols_[k]);
            }
            g(static_cast<Eigen::Index>(i)) = sum;
        }
    }
    template <typename X, typename U, typename J>
    void stateJacobian(const X&, const U&, J& jacobian) const {
        jacobian = C_;
    }
    template <typename X, typename U, typename J>
    void inputJacobian(const X&, const U&, J& jacobian) const {
        jacobian = D_;
    }

    MatrixXs C_, D_;
    std::vector<int> cRowStart_, cCols_, dRowStart_, dCols_;
    std::vector<SCALAR> cValues_, dValues_;
};

}  // namespace optcon
}  // namespace ct
