#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace ct {
namespace optcon {

/**
 * @brief The continuous-time algebraic Riccati equation A'P + PA - P B R^-1 B' P + Q = 0, solved
 * for its stabilising solution P (A - B R^-1 B' P Hurwitz).
 *
 * Direct method: the stable invariant subspace [U11; U21] of the Hamiltonian
 * [A, -B R^-1 B'; -Q, -A'] from an ordered real Schur form (LAPACK dgees), P = U21 U11^-1.
 * Iterative method: the matrix sign function of the Hamiltonian by the scaled Newton iteration
 * Z <- (Z/c + c Z^-1)/2, c = |det Z|^(1/2n), stopped when the relative 1-norm change is below
 * 1e-13 (the Riccati residual is then at the level of the direct method's; tests check 1e-9).
 * Both throw a ct::Error when no stabilising solution exists.
 * Usage: `CARE<2, 1> care; Eigen::Matrix2d P = care.computeSteadyStateRiccatiMatrix(Q, R, A, B);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class CARE {
public:
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;
    using StateControlMatrixT = Eigen::Matrix<double, STATE_DIM, CONTROL_DIM>;

    //! Writes P and R^-1; returns true on success (failures throw).
    bool solve(const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
               const StateControlMatrixT& B, StateMatrixT& P, bool RisDiagonal,
               ControlMatrixT& R_inverse, bool useIterativeSolver = false) const;

    StateMatrixT computeSteadyStateRiccatiMatrix(const StateMatrixT& Q, const ControlMatrixT& R,
                                                 const StateMatrixT& A,
                                                 const StateControlMatrixT& B,
                                                 bool RisDiagonal = false,
                                                 bool useIterativeSolver = false) const;

    //! || A'P + PA - P B R^-1 B' P + Q ||_max, for checking a solution.
    static double residual(const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
                           const StateControlMatrixT& B, const StateMatrixT& P);
};

}  // namespace optcon
}  // namespace ct

#include "CARE-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/Instantiations.cpp).
extern template class CARE<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
