#pragma once

#include <Eigen/Core>
#include <sstream>
#include <string>

#include "Error.h"
#include "ScalarTraits.h"

namespace ct {
namespace core {

/**
 * @brief Input checks that throw a ct::Error naming the caller, the expected and the received
 * value.
 *
 * Checks of fixed-size Eigen dimensions compile away; dynamic sizes are compared at run time.
 * Usage: `checkSize(x, stateDim_, "Integrator::integrate_const", "state x");`
 */
template <typename Derived>
void checkSize(const Eigen::MatrixBase<Derived>& v, Eigen::Index expectedRows, const char* where,
               const char* what) {
    if (Derived::RowsAtCompileTime == Eigen::Dynamic ||
        Derived::ColsAtCompileTime == Eigen::Dynamic) {
        if (v.rows() != expectedRows || v.cols() != 1) {
            std::ostringstream os;
            os << where << ": " << what << " has size " << v.rows() << "x" << v.cols()
               << ", expected " << expectedRows << "x1";
            throw ct::Error(os.str());
        }
    }
}

//! Throws unless m is rows x cols.
template <typename Derived>
void checkShape(const Eigen::MatrixBase<Derived>& m, Eigen::Index rows, Eigen::Index cols,
                const char* where, const char* what) {
    if (m.rows() != rows || m.cols() != cols) {
        std::ostringstream os;
        os << where << ": " << what << " has shape " << m.rows() << "x" << m.cols() << ", expected "
           << rows << "x" << cols;
        throw ct::Error(os.str());
    }
}

//! Throws unless every coefficient of m is finite.
template <typename Derived>
void checkFinite(const Eigen::MatrixBase<Derived>& m, const char* where, const char* what) {
    if (!allFinite(m.derived())) {
        std::ostringstream os;
        os << where << ": " << what << " contains a non-finite value (NaN or Inf)";
        throw ct::Error(os.str());
    }
}

//! Throws unless the scalar is finite and strictly positive (time steps, horizons, gains).
template <typename SCALAR>
void checkPositiveFinite(const SCALAR& value, const char* where, const char* what) {
    if (!ScalarTraits<SCALAR>::isFinite(value) || !(value > SCALAR(0))) {
        std::ostringstream os;
        os << where << ": " << what << " must be finite and > 0, got "
           << ScalarTraits<SCALAR>::toDouble(value);
        throw ct::Error(os.str());
    }
}

//! Throws unless A is n x n, B is n x m and both are finite (linear models x' = A x + B u).
template <typename DerivedA, typename DerivedB>
void checkLinearModel(const Eigen::MatrixBase<DerivedA>& A, const Eigen::MatrixBase<DerivedB>& B,
                      Eigen::Index n, Eigen::Index m, const char* where) {
    checkShape(A, n, n, where, "A");
    checkShape(B, n, m, where, "B");
    checkFinite(A, where, "A");
    checkFinite(B, where, "B");
}

//! Throws unless a controller returned as many inputs as the system has.
template <typename Derived>
void checkControllerOutput(const Eigen::MatrixBase<Derived>& u, Eigen::Index controlDim,
                           const char* where) {
    if (Derived::RowsAtCompileTime == Eigen::Dynamic && u.size() != controlDim) {
        std::ostringstream os;
        os << where << ": the controller returned " << u.size() << " inputs, the system has "
           << controlDim;
        throw ct::Error(os.str());
    }
}

//! Throws unless a run-time dimension given to a constructor fits the compile-time one.
inline void checkDimensionArgument(int compileTimeDim, int runTimeDim, const char* where,
                                   const char* what) {
    if (runTimeDim < 0 || (compileTimeDim != Eigen::Dynamic && runTimeDim != compileTimeDim)) {
        std::ostringstream os;
        os << where << ": " << what << " is " << runTimeDim << ", expected "
           << (compileTimeDim == Eigen::Dynamic ? std::string(">= 0")
                                                : std::to_string(compileTimeDim));
        throw ct::Error(os.str());
    }
}

}  // namespace core
}  // namespace ct
