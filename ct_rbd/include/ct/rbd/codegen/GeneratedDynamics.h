#pragma once

#include <ct/core/derivatives/DerivativesCodegen.h>
#include <memory>
#include <string>

#include "../model/RigidBodyModel.h"

namespace ct {
namespace rbd {

/**
 * @brief Robot-specific code for a model's forward dynamics (ABA) or inverse dynamics (RNEA) and
 * their Jacobians, from ct's own codegen engine: traced once through the templated algorithms,
 * compiled JIT, or written out for an ahead-of-time build (ct_generate_code).
 *
 * Inputs and outputs (n joints):
 * - fixed base: ABA (q, v, tau) -> qdd; RNEA (q, v, a) -> tau.
 * - floating base: ABA (euler XYZ, p, q, w_B, v_B, v, tau) -> (base acceleration, qdd);
 *   RNEA (euler XYZ, p, q, w_B, v_B, v, base acceleration, a) -> (base wrench, tau)
 *   (conventions of Kinematics.h; the first 12 + 2n inputs are a FloatingBaseFDSystem state).
 * Usage: `GeneratedDynamics aba(model, GeneratedDynamics::ForwardDynamics);
 * aba.compileJIT("hyq_aba");`
 */
class GeneratedDynamics {
public:
    enum Function { ForwardDynamics, InverseDynamics };
    using Engine = core::DerivativesCodegen<Eigen::Dynamic, Eigen::Dynamic>;

    GeneratedDynamics(
        const RigidBodyModel<double>& model, Function function,
        core::codegen::DifferentiationMode mode = core::codegen::DifferentiationMode::Auto);
    GeneratedDynamics(const GeneratedDynamics& other);

    void compileJIT(const std::string& name,
                    const core::codegen::JitSettings& settings = core::codegen::JitSettings());
    bool isCompiled() const { return engine_->isCompiled(); }
    //! Writes <outDir>/<name>.h and .c for an ahead-of-time build.
    void generateCode(const std::string& name, const std::string& outDir) const;

    int inputDim() const { return engine_->inputDim(); }
    int outputDim() const { return engine_->outputDim(); }
    const Eigen::VectorXd& evaluate(const Eigen::VectorXd& in);
    const Eigen::MatrixXd& jacobian(const Eigen::VectorXd& in);
    Engine& engine() { return *engine_; }

    //! The input size of `function` for `model`.
    static int inputDimFor(const RigidBodyModel<double>& model, Function function);

private:
    std::unique_ptr<Engine> engine_;
};

}  // namespace rbd
}  // namespace ct
