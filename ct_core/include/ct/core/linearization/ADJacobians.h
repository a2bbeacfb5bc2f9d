#pragma once

#include <sstream>

#include "../common/Error.h"
#include "../derivatives/ADScalar.h"
#include "../types/ControlVector.h"
#include "../types/StateControlMatrix.h"
#include "../types/StateMatrix.h"
#include "../types/StateVector.h"

namespace ct {
namespace core {

/**
 * @brief Seeds x and u as AD variables (n + m directions) and reads A = dy/dx, B = dy/du off the
 * AD result of y = f(x, u); shared by the continuous and the discrete AD linearizers.
 *
 * Usage: `ad.seed(x, u); f(ad.x(), ad.u(), y); ad.extract(y, A, B);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename AD_SCALAR>
class ADJacobians {
public:
    using DerivativeT = typename AD_SCALAR::DerType;

    //! Throws unless the AD scalar can carry n + m directions.
    ADJacobians(int stateDim, int controlDim, const char* owner) {
        constexpr int K = DerivativeT::RowsAtCompileTime;
        if (K != Eigen::Dynamic && K != stateDim + controlDim) {
            std::ostringstream os;
            os << owner << ": the AD scalar carries " << K << " directions, the system needs "
               << stateDim + controlDim << " (state + control); use ADScalarN<"
               << stateDim + controlDim << "> or ADScalar";
            throw ct::Error(os.str());
        }
        x_.resize(stateDim);
        u_.resize(controlDim);
    }

    //! x_i and u_j become AD variables with unit directions e_i and e_{n+j}.
    void seed(const StateVector<STATE_DIM>& x, const ControlVector<CONTROL_DIM>& u) {
        const Eigen::Index n = x.size(), m = u.size();
        for (Eigen::Index i = 0; i < n; ++i) {
            x_(i).value() = x(i);
            x_(i).derivatives() = DerivativeT::Unit(n + m, i);
        }
        for (Eigen::Index j = 0; j < m; ++j) {
            u_(j).value() = u(j);
            u_(j).derivatives() = DerivativeT::Unit(n + m, n + j);
        }
    }
    //! x and u as AD constants (no directions), to evaluate the function value only.
    void seedValues(const StateVector<STATE_DIM>& x, const ControlVector<CONTROL_DIM>& u) {
        for (Eigen::Index i = 0; i < x.size(); ++i)
            x_(i) = AD_SCALAR(x(i));
        for (Eigen::Index j = 0; j < u.size(); ++j)
            u_(j) = AD_SCALAR(u(j));
    }
    //! A constant (e.g. the time) with as many zero directions as the seeded variables.
    AD_SCALAR constant(double value) const {
        return AD_SCALAR(value, DerivativeT::Zero(x_.size() + u_.size()));
    }

    void extract(const StateVector<STATE_DIM, AD_SCALAR>& y, StateMatrix<STATE_DIM>& A,
                 StateControlMatrix<STATE_DIM, CONTROL_DIM>& B) const {
        const Eigen::Index n = x_.size(), m = u_.size();
        A.resize(y.size(), n);
        B.resize(y.size(), m);
        for (Eigen::Index k = 0; k < y.size(); ++k) {
            const auto& d = y(k).derivatives();
            if (d.size() == n + m) {
                A.row(k) = d.head(n).transpose();
                B.row(k) = d.tail(m).transpose();
            } else {  // this output depends on neither x nor u
                A.row(k).setZero();
                B.row(k).setZero();
            }
        }
    }
    //! The values of an AD result.
    static void values(const StateVector<STATE_DIM, AD_SCALAR>& y, StateVector<STATE_DIM>& out) {
        out.resize(y.size());
        for (Eigen::Index k = 0; k < y.size(); ++k)
            out(k) = y(k).value();
    }

    const StateVector<STATE_DIM, AD_SCALAR>& x() const { return x_; }
    const ControlVector<CONTROL_DIM, AD_SCALAR>& u() const { return u_; }

private:
    StateVector<STATE_DIM, AD_SCALAR> x_;
    ControlVector<CONTROL_DIM, AD_SCALAR> u_;
};

}  // namespace core
}  // namespace ct
