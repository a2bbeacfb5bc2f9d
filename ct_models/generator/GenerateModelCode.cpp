// Build-time generator of ct_models' compiled robot code (see ct_generate_code):
//   ct_models_codegen <name> <folder> <urdf> <what>
// with <what> one of hyq_fd (HyQ's FloatingBaseFDSystem with contacts: f and its Jacobian in
// z = [x; u; t]), hyq_contact (HyQ's four foot contact forces, world frame, as a function of the
// 36 states, and their Jacobian), aba or rnea (GeneratedDynamics of the floating-base model).
#include <ct/core/derivatives/DerivativesCodegen.h>
#include <ct/core/linearization/ADCodegenLinearizer.h>
#include <ct/models/HyQ.h>
#include <ct/rbd/rbd.h>
#include <iostream>

int main(int argc, char** argv) {
    if (argc < 5) {
        std::cerr << "usage: " << argv[0]
                  << " <name> <output folder> <urdf> <hyq_fd|hyq_contact|aba|rnea>\n";
        return 2;
    }
    try {
        using namespace ct::rbd;
        const std::string name = argv[1], folder = argv[2], urdf = argv[3], what = argv[4];
        const auto model = RigidBodyModel<>::fromUrdfFile(urdf, BaseType::Floating);
        using CG = ct::core::ADCGScalar;
        const RigidBodyModel<CG> traced = model.cast<CG>();
        std::vector<int> feet;
        for (const char* f : ct::models::HyQ::footFrames())
            feet.push_back(traced.frameId(f));
        const EEContactModel<CG> contact(feet, ct::models::HyQ::contactParameters());
        if (what == "hyq_fd") {
            auto system = std::make_shared<ct::models::HyQ::SystemT<CG>>(traced, contact);
            ct::core::ADCodegenLinearizer<36, 12>(system).generateCode(name, folder);
        } else if (what == "hyq_contact") {
            // Only the kinematics the forces need (no dynamics): the friction cone's constraint.
            const ct::models::HyQ::SystemT<CG> system(traced, contact);
            auto forces = [&](const Eigen::Matrix<CG, 36, 1>& x, Eigen::Matrix<CG, 12, 1>& y) {
                RigidBodyData<CG> data(traced);
                const VectorX<CG> q = x.segment<12>(6), v = x.segment<12>(24);
                forwardKinematics(traced, data, system.basePose(x), system.baseTwist(x), q, v);
                std::vector<Vector3<CG>> f;
                contact.apply(traced, data, &f);
                for (int i = 0; i < 4; ++i)
                    y.segment<3>(3 * i) = f[static_cast<std::size_t>(i)];
            };
            ct::core::DerivativesCodegen<36, 12>(
                forces, 36, 12, ct::core::codegen::DifferentiationMode::Auto, false)
                .generateCode(name, folder);
        } else if (what == "aba" || what == "rnea") {
            GeneratedDynamics(model, what == "aba" ? GeneratedDynamics::ForwardDynamics
                                                   : GeneratedDynamics::InverseDynamics)
                .generateCode(name, folder);
        } else {
            std::cerr << "ct_models_codegen: unknown function '" << what << "'\n";
            return 2;
        }
    } catch (const std::exception& e) {
        std::cerr << "ct_models_codegen: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
