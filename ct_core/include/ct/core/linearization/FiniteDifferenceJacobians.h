#pragma once

#include "../derivatives/NumDiffStep.h"
#include "../types/ControlVector.h"
#include "../types/StateControlMatrix.h"
#include "../types/StateMatrix.h"
#include "../types/StateVector.h"

namespace ct {
namespace core {

/**
 * @brief A = dy/dx and B = dy/du of y = f(x, u) by forward or central differences, with the
 * workspaces kept between calls (no allocation once sized).
 *
 * Shared by the continuous and the discrete numerical linearizers.
 * Usage: `fd.compute([&](const auto& x, const auto& u, auto& y) { ... }, x, u, true, A, B);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class FiniteDifferenceJacobians {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using ControlVectorT = ControlVector<CONTROL_DIM, SCALAR>;

    template <typename F>
    void compute(F&& f, const StateVectorT& x, const ControlVectorT& u, bool central,
                 StateMatrix<STATE_DIM, SCALAR>& A,
                 StateControlMatrix<STATE_DIM, CONTROL_DIM, SCALAR>& B) {
        A.resize(x.size(), x.size());
        B.resize(x.size(), u.size());
        if (!central)
            f(x, u, y0_);
        xTmp_ = x;
        uTmp_ = u;
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            const SCALAR h = numDiffStep(x(i), central);
            xTmp_(i) = x(i) + h;
            f(xTmp_, u, yPlus_);
            if (central) {
                xTmp_(i) = x(i) - h;
                f(xTmp_, u, yMinus_);
                A.col(i) = (yPlus_ - yMinus_) / (SCALAR(2) * h);
            } else {
                A.col(i) = (yPlus_ - y0_) / h;
            }
            xTmp_(i) = x(i);
        }
        for (Eigen::Index j = 0; j < u.size(); ++j) {
            const SCALAR h = numDiffStep(u(j), central);
            uTmp_(j) = u(j) + h;
            f(x, uTmp_, yPlus_);
            if (central) {
                uTmp_(j) = u(j) - h;
                f(x, uTmp_, yMinus_);
                B.col(j) = (yPlus_ - yMinus_) / (SCALAR(2) * h);
            } else {
                B.col(j) = (yPlus_ - y0_) / h;
            }
            uTmp_(j) = u(j);
        }
    }

private:
    StateVectorT xTmp_, y0_, yPlus_, yMinus_;
    ControlVectorT uTmp_;
};

}  // namespace core
}  // namespace ct
