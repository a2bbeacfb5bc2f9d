#pragma once

#include <utility>
#include <vector>

#include <ct/core/types/ArrayTypes.h>

#include "MeritFunction.h"

namespace ct {
namespace optcon {

/**
 * @brief One iterate of the shooting solvers over K stages: states x_0..x_K, controls
 * u_0..u_{K-1}, shot defects d_k = F(x_k, u_k) - x_{k+1} (non-zero only at the ends of shots) and
 * the stage costs dt L(x_k, u_k, t_k), with Phi(x_K) last; J = sum of the stage costs.
 * Usage: `ShootingIterate<2, 1> w; w.resize(K, 2, 1); ...; w.sumUp(); double J = w.cost;`
 */
template <int STATE_DIM, int CONTROL_DIM>
struct ShootingIterate {
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;

    core::StateVectorArray<STATE_DIM> x;
    core::ControlVectorArray<CONTROL_DIM> u;
    core::StateVectorArray<STATE_DIM> d;
    std::vector<double> stageCost;       //!< K + 1 entries, the final cost last
    std::vector<double> stageViolation;  //!< K + 1 l1 constraint violations, the terminal last
    double cost = 0.0;                   //!< J, set by sumUp()
    double defectNorm = 0.0;             //!< sum_k ||d_k||_1, set by sumUp()
    double constraintViolation = 0.0;    //!< sum of stageViolation, set by sumUp()

    //! K stages of zeros (allocates).
    void resize(int K, int n, int m) {
        const std::size_t k = static_cast<std::size_t>(K);
        x.assign(k + 1, StateVectorT::Zero(n));
        u.assign(k, ControlVectorT::Zero(m));
        d.assign(k, StateVectorT::Zero(n));
        stageCost.assign(k + 1, 0.0);
        stageViolation.assign(k + 1, 0.0);
        cost = defectNorm = constraintViolation = 0.0;
    }
    //! cost and defectNorm from the stages.
    void sumUp() {
        cost = 0.0;
        for (double c : stageCost)
            cost += c;
        defectNorm = 0.0;
        for (const auto& dk : d)
            defectNorm += dk.template lpNorm<1>();
        constraintViolation = 0.0;
        for (double v : stageViolation)
            constraintViolation += v;
    }
    //! sum_k ||x_k||_1: the scale of the states, for the rounding level of the defects.
    double stateNorm() const {
        double s = 0.0;
        for (const auto& xk : x)
            s += xk.template lpNorm<1>();
        return s;
    }
    //! The terms of the merit function.
    MeritTerms meritTerms() const {
        MeritTerms t;
        t.cost = cost;
        t.defectNorm = defectNorm;
        t.constraintViolation = constraintViolation;
        return t;
    }
    //! Exchanges the storage of two iterates (no allocation).
    void swap(ShootingIterate& other) {
        x.swap(other.x);
        u.swap(other.u);
        d.swap(other.d);
        stageCost.swap(other.stageCost);
        stageViolation.swap(other.stageViolation);
        std::swap(cost, other.cost);
        std::swap(defectNorm, other.defectNorm);
        std::swap(constraintViolation, other.constraintViolation);
    }
};

}  // namespace optcon
}  // namespace ct
