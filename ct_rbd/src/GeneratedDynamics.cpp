#include <ct/rbd/algorithm/Aba.h>
#include <ct/rbd/algorithm/Rnea.h>
#include <ct/rbd/codegen/GeneratedDynamics.h>
#include <ct/rbd/spatial/Rotations.h>

namespace ct {
namespace rbd {
namespace {

using core::ADCGScalar;
using TracedVector = Eigen::Matrix<ADCGScalar, Eigen::Dynamic, 1>;

// y = ABA or RNEA of the traced model, with the input layout documented in the header.
auto tracedFunction(const RigidBodyModel<double>& model, GeneratedDynamics::Function function) {
    auto traced = std::make_shared<RigidBodyModel<ADCGScalar>>(model.cast<ADCGScalar>());
    return [traced, function](const TracedVector& in, TracedVector& out) {
        const RigidBodyModel<ADCGScalar>& m = *traced;
        RigidBodyData<ADCGScalar> data(m);
        const int n = m.nJoints();
        if (!m.floatingBase()) {
            const VectorX<ADCGScalar> q = in.head(n), v = in.segment(n, n),
                                      w = in.segment(2 * n, n);
            out = function == GeneratedDynamics::ForwardDynamics ? aba(m, data, q, v, w)
                                                                 : rnea(m, data, q, v, w);
            return;
        }
        Isometry3<ADCGScalar> pose = Isometry3<ADCGScalar>::Identity();
        pose.linear() = rotationFromEulerXYZ(Vector3<ADCGScalar>(in.head<3>()));
        pose.translation() = in.segment<3>(3);
        const VectorX<ADCGScalar> q = in.segment(6, n), v = in.segment(12 + n, n);
        const MotionVector<ADCGScalar> twist = in.segment<6>(6 + n);
        if (function == GeneratedDynamics::ForwardDynamics) {
            const VectorX<ADCGScalar> tau = in.segment(12 + 2 * n, n);
            out = aba(m, data, pose, twist, q, v, tau);
        } else {
            const MotionVector<ADCGScalar> baseAcc = in.segment<6>(12 + 2 * n);
            const VectorX<ADCGScalar> a = in.segment(18 + 2 * n, n);
            out = rnea(m, data, pose, twist, baseAcc, q, v, a);
        }
    };
}

}  // namespace

int GeneratedDynamics::inputDimFor(const RigidBodyModel<double>& model, Function function) {
    const int n = model.nJoints();
    if (!model.floatingBase())
        return 3 * n;
    return function == ForwardDynamics ? 12 + 3 * n : 18 + 3 * n;
}

GeneratedDynamics::GeneratedDynamics(const RigidBodyModel<double>& model, Function function,
                                     core::codegen::DifferentiationMode mode)
    : engine_(std::make_unique<Engine>(tracedFunction(model, function),
                                       inputDimFor(model, function), model.nv(), mode, false)) {}

GeneratedDynamics::GeneratedDynamics(const GeneratedDynamics& other)
    : engine_(other.engine_->clone()) {}

void GeneratedDynamics::compileJIT(const std::string& name,
                                   const core::codegen::JitSettings& settings) {
    engine_->compileJIT(name, settings);
}

void GeneratedDynamics::generateCode(const std::string& name, const std::string& outDir) const {
    engine_->generateCode(name, outDir);
}

const Eigen::VectorXd& GeneratedDynamics::evaluate(const Eigen::VectorXd& in) {
    return engine_->forwardZero(in);
}

const Eigen::MatrixXd& GeneratedDynamics::jacobian(const Eigen::VectorXd& in) {
    return engine_->jacobian(in);
}

}  // namespace rbd
}  // namespace ct
