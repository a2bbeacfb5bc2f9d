#pragma once

#include <memory>
#include <string>

#include "../derivatives/DerivativesCodegen.h"
#include "../systems/ControlledSystem.h"
#include "../types/Dimensions.h"
#include "LinearizerBase.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a ControlledSystem written on the tracing scalar ADCGScalar by generated
 * code: A = df/dx and B = df/du from one compiled function, exact to rounding.
 *
 * The dynamics are traced once with z = [x; u; t]; the Jacobian is built on the graph (only its
 * structurally non-zero entries) and compiled by compileJIT(), cached on disk. Before that the
 * graph is interpreted. Clones share the compiled code, including clones made before compileJIT
 * (see DerivativesCodegen). Usage:
 * `ADCodegenLinearizer<2, 1> lin(std::make_shared<Pendulum<ADCGScalar>>());
 * lin.compileJIT("pendulum");`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ADCodegenLinearizer : public LinearizerBase<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = LinearizerBase<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using typename Base::time_t;
    using TracedSystemT = ControlledSystem<STATE_DIM, CONTROL_DIM, ADCGScalar>;
    static constexpr int Z_DIM = addDimensions(addDimensions(STATE_DIM, CONTROL_DIM), 1);
    using DerivativesT = DerivativesCodegen<Z_DIM, STATE_DIM>;

    explicit ADCodegenLinearizer(
        const std::shared_ptr<TracedSystemT>& system,
        codegen::DifferentiationMode mode = codegen::DifferentiationMode::Auto)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim(), "ADCodegenLinearizer"),
          derivatives_(std::make_shared<DerivativesT>(
              makeFunction(std::shared_ptr<TracedSystemT>(system->clone())),
              system->stateDim() + system->controlDim() + 1, system->stateDim(), mode, false)) {
        z_.setZero(this->stateDim() + this->controlDim() + 1);
    }
    //! Copies share the traced graph and the compiled code; each has its own buffers.
    ADCodegenLinearizer(const ADCodegenLinearizer& other)
        : Base(other), derivatives_(other.derivatives_->clone()), z_(other.z_) {}
    ADCodegenLinearizer* clone() const override { return new ADCodegenLinearizer(*this); }

    void compileJIT(const std::string& name = "ct_linearizer",
                    const codegen::JitSettings& settings = codegen::JitSettings()) {
        derivatives_->compileJIT(name, settings);
    }
    bool isCompiled() const { return derivatives_->isCompiled(); }
    std::string source(const std::string& name) const { return derivatives_->source(name); }
    //! Writes `<outDir>/<name>.h/.c` for a project to compile in (see DerivativesCodegen); the
    //! input is z = [x; u; t] and the Jacobian's columns are in that order.
    void generateCode(const std::string& name, const std::string& outDir) const {
        derivatives_->generateCode(name, outDir);
    }

    //! The nonlinear dynamics f(x, u, t), from the same generated code.
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        pack(x, u, t);
        dx = derivatives_->forwardZero(z_);
    }

private:
    static const TracedSystemT& nonNull(const std::shared_ptr<TracedSystemT>& system) {
        if (!system)
            throw ct::Error("ADCodegenLinearizer: the system is null");
        return *system;
    }

    static auto makeFunction(std::shared_ptr<TracedSystemT> system) {
        return [system](const auto& z, auto& y) {
            const Eigen::Index n = system->stateDim(), m = system->controlDim();
            StateVector<STATE_DIM, ADCGScalar> x = z.head(n);
            ControlVector<CONTROL_DIM, ADCGScalar> u = z.segment(n, m);
            StateVector<STATE_DIM, ADCGScalar> dx(n);
            system->computeControlledDynamics(x, z(n + m), u, dx);
            y = dx;
        };
    }

    void pack(const StateVectorT& x, const ControlVectorT& u, const time_t& t) {
        const char* where = "ADCodegenLinearizer";
        checkSize(x, this->stateDim(), where, "state x");
        checkSize(u, this->controlDim(), where, "control u");
        const Eigen::Index n = x.size(), m = u.size();
        z_.head(n) = x;
        z_.segment(n, m) = u;
        z_(n + m) = t;
    }

    void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) override {
        pack(x, u, t);
        const auto& J = derivatives_->jacobian(z_);
        this->A_ = J.leftCols(x.size());
        this->B_ = J.middleCols(x.size(), u.size());
    }

    std::shared_ptr<DerivativesT> derivatives_;
    typename DerivativesT::InVectorT z_;
};

}  // namespace core
}  // namespace ct
