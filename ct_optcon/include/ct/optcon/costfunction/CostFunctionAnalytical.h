#pragma once

#include <string>

#include "CostFunctionLoader.h"
#include "CostFunctionQuadratic.h"

namespace ct {
namespace optcon {

/**
 * @brief A cost function whose derivatives are the sums of its terms' analytic derivatives:
 * dL/dx = sum_i a_i(t) dl_i/dx, and likewise for every other block.
 * Loadable from an INFO or JSON file (see loadCostFunctionTerms in CostFunctionLoader.h).
 * Usage: `CostFunctionAnalytical<2, 1> cost("cost.info");` or `cost.addIntermediateTerm(term);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class CostFunctionAnalytical : public CostFunctionQuadratic<STATE_DIM, CONTROL_DIM> {
public:
    using Base = CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;

    explicit CostFunctionAnalytical(int stateDim = STATE_DIM, int controlDim = CONTROL_DIM)
        : Base(stateDim, controlDim) {}
    //! Loads every `termN` block of an INFO or .json file.
    explicit CostFunctionAnalytical(const std::string& filename, bool verbose = false,
                                    int stateDim = STATE_DIM, int controlDim = CONTROL_DIM)
        : Base(stateDim, controlDim) {
        loadCostFunctionTerms(filename, *this, verbose);
    }
    //! Adds the `termN` blocks of a file to the terms already present.
    void loadFromConfigFile(const std::string& filename, bool verbose = false) {
        loadCostFunctionTerms(filename, *this, verbose);
    }
    CostFunctionAnalytical* clone() const override { return new CostFunctionAnalytical(*this); }

protected:
    void computeApproximation(bool terminal, ApproximationT& out) override {
        out.setZero(this->stateDim_, this->controlDim_);
        for (const auto& term : terminal ? this->finalTerms_ : this->intermediateTerms_) {
            if (!term->isActiveAt(this->t_))
                continue;
            const double a = term->activation(this->t_);
            if (a != 0.0)
                term->addQuadraticApproximation(this->x_, this->u_, this->t_, a, out);
        }
    }
};

}  // namespace optcon
}  // namespace ct
