#pragma once

#include <memory>
#include <string>

#include "../derivatives/DerivativesCodegen.h"
#include "../systems/discrete/DiscreteControlledSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"
#include "../types/Dimensions.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a DiscreteControlledSystem written on ADCGScalar by generated code:
 * A_n = df/dx_n and B_n = df/du_n of x_{n+1} = f(x_n, u_n, n), exact to rounding.
 *
 * The map is traced once with z = [x; u]; it must not depend on the stage index n (checked at
 * construction by tracing it for two stages; a map that does throws). compileJIT() compiles the
 * code, cached on disk, and clones share it, including clones made before compileJIT (see
 * DerivativesCodegen). Usage:
 * `DiscreteSystemLinearizerADCG<2, 1> lin(std::make_shared<MyMap<ADCGScalar>>());
 * lin.compileJIT("map");`
 */
template <int STATE_DIM, int CONTROL_DIM>
class DiscreteSystemLinearizerADCG : public DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using TracedSystemT = DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, ADCGScalar>;
    static constexpr int Z_DIM = addDimensions(STATE_DIM, CONTROL_DIM);
    using DerivativesT = DerivativesCodegen<Z_DIM, STATE_DIM>;

    explicit DiscreteSystemLinearizerADCG(
        const std::shared_ptr<TracedSystemT>& system,
        codegen::DifferentiationMode mode = codegen::DifferentiationMode::Auto)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim()),
          derivatives_(std::make_shared<DerivativesT>(
              makeFunction(std::shared_ptr<TracedSystemT>(system->clone()), 0),
              system->stateDim() + system->controlDim(), system->stateDim(), mode, false)) {
        const DerivativesT other(makeFunction(std::shared_ptr<TracedSystemT>(system->clone()), 1),
                                 this->stateDim() + this->controlDim(), this->stateDim(), mode,
                                 false);
        if (other.source("probe") != derivatives_->source("probe"))
            throw ct::Error(
                "DiscreteSystemLinearizerADCG: the map depends on the stage index n, which one "
                "generated function cannot follow; use DiscreteSystemLinearizerAD");
        z_.setZero(this->stateDim() + this->controlDim());
    }
    DiscreteSystemLinearizerADCG(const DiscreteSystemLinearizerADCG& other)
        : Base(other), derivatives_(other.derivatives_->clone()), z_(other.z_) {}
    DiscreteSystemLinearizerADCG* clone() const override {
        return new DiscreteSystemLinearizerADCG(*this);
    }

    void compileJIT(const std::string& name = "ct_discrete_linearizer",
                    const codegen::JitSettings& settings = codegen::JitSettings()) {
        derivatives_->compileJIT(name, settings);
    }
    bool isCompiled() const { return derivatives_->isCompiled(); }
    void generateCode(const std::string& name, const std::string& outDir) const {
        derivatives_->generateCode(name, outDir);
    }

    void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n, StateMatrixT& A,
                  StateControlMatrixT& B) override {
        (void)n;
        pack(x, u);
        const auto& J = derivatives_->jacobian(z_);
        A = J.leftCols(x.size());
        B = J.middleCols(x.size(), u.size());
    }
    //! The nonlinear map itself, from the same generated code.
    void propagateControlledDynamics(const StateVectorT& x, const int n, const ControlVectorT& u,
                                     StateVectorT& xNext) override {
        (void)n;
        pack(x, u);
        xNext = derivatives_->forwardZero(z_);
    }

private:
    static const TracedSystemT& nonNull(const std::shared_ptr<TracedSystemT>& system) {
        if (!system)
            throw ct::Error("DiscreteSystemLinearizerADCG: the system is null");
        return *system;
    }

    static auto makeFunction(std::shared_ptr<TracedSystemT> system, int n) {
        return [system, n](const auto& z, auto& y) {
            const Eigen::Index nx = system->stateDim(), nu = system->controlDim();
            StateVector<STATE_DIM, ADCGScalar> x = z.head(nx);
            ControlVector<CONTROL_DIM, ADCGScalar> u = z.segment(nx, nu);
            StateVector<STATE_DIM, ADCGScalar> xNext(nx);
            system->propagateControlledDynamics(x, n, u, xNext);
            y = xNext;
        };
    }

    void pack(const StateVectorT& x, const ControlVectorT& u) {
        const char* where = "DiscreteSystemLinearizerADCG";
        checkSize(x, this->stateDim(), where, "state x");
        checkSize(u, this->controlDim(), where, "control u");
        z_.head(x.size()) = x;
        z_.segment(x.size(), u.size()) = u;
    }

    std::shared_ptr<DerivativesT> derivatives_;
    typename DerivativesT::InVectorT z_;
};

}  // namespace core
}  // namespace ct
