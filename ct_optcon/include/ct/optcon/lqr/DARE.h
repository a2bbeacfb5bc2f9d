#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace ct {
namespace optcon {

/**
 * @brief The discrete-time algebraic Riccati equation
 * P = Q + A'PA - A'PB (R + B'PB)^-1 B'PA, solved for its stabilising solution.
 *
 * computeSteadyStateRiccatiMatrix iterates the Riccati difference equation from P = Q (or a warm
 * start) until the largest change is below eps (linear convergence); solveDoubling runs the
 * structured doubling algorithm (quadratic convergence, a few iterations). Both write the gain
 * K = -(R + B'PB)^-1 B'PA, so that u = K x (the original toolbox's DARE convention), and throw a
 * ct::Error if they do not converge. Usage: `DARE<2, 1> dare; P = dare.solveDoubling(Q, R, A, B,
 * K);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class DARE {
public:
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;
    using StateControlMatrixT = Eigen::Matrix<double, STATE_DIM, CONTROL_DIM>;
    using FeedbackMatrixT = Eigen::Matrix<double, CONTROL_DIM, STATE_DIM>;

    StateMatrixT computeSteadyStateRiccatiMatrix(const StateMatrixT& Q, const ControlMatrixT& R,
                                                 const StateMatrixT& A,
                                                 const StateControlMatrixT& B, FeedbackMatrixT& K,
                                                 bool verbose = false, double eps = 1e-6,
                                                 int maxIter = 1000) const;
    //! The same iteration from a warm start P.
    StateMatrixT computeSteadyStateRiccatiMatrix(const StateMatrixT& Q, const ControlMatrixT& R,
                                                 const StateMatrixT& A,
                                                 const StateControlMatrixT& B, StateMatrixT P,
                                                 FeedbackMatrixT& K, bool verbose, double eps,
                                                 int maxIter) const;
    //! Structured doubling: stops when the relative change of P is below eps.
    StateMatrixT solveDoubling(const StateMatrixT& Q, const ControlMatrixT& R,
                               const StateMatrixT& A, const StateControlMatrixT& B,
                               FeedbackMatrixT& K, double eps = 1e-14, int maxIter = 60) const;

    //! || Q + A'PA - A'PB (R + B'PB)^-1 B'PA - P ||_max.
    static double residual(const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
                           const StateControlMatrixT& B, const StateMatrixT& P);
    //! K = -(R + B'PB)^-1 B'PA.
    static FeedbackMatrixT gain(const ControlMatrixT& R, const StateMatrixT& A,
                                const StateControlMatrixT& B, const StateMatrixT& P);
};

}  // namespace optcon
}  // namespace ct

#include "DARE-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/Instantiations.cpp).
extern template class DARE<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
