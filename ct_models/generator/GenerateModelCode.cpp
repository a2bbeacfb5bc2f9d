// Build-time generator of ct_models' compiled robot code (see ct_generate_code):
//   ct_models_codegen <name> <folder> <urdf> <what>
// with <what> one of hyq_fd (HyQ's FloatingBaseFDSystem with contacts: f and its Jacobian in
// z = [x; u; t]), aba or rnea (GeneratedDynamics of the floating-base model).
#include <ct/core/linearization/ADCodegenLinearizer.h>
#include <ct/models/HyQ.h>
#include <ct/rbd/rbd.h>
#include <iostream>

int main(int argc, char** argv) {
    if (argc < 5) {
        std::cerr << "usage: " << argv[0] << " <name> <output folder> <urdf> <hyq_fd|aba|rnea>\n";
        return 2;
    }
    try {
        using namespace ct::rbd;
        const std::string name = argv[1], folder = argv[2], urdf = argv[3], what = argv[4];
        const auto model = RigidBodyModel<>::fromUrdfFile(urdf, BaseType::Floating);
        if (what == "hyq_fd") {
            using CG = ct::core::ADCGScalar;
            const RigidBodyModel<CG> traced = model.cast<CG>();
            std::vector<int> feet;
            for (const char* f : ct::models::HyQ::footFrames())
                feet.push_back(traced.frameId(f));
            auto system = std::make_shared<ct::models::HyQ::SystemT<CG>>(
                traced, EEContactModel<CG>(feet, ct::models::HyQ::contactParameters()));
            ct::core::ADCodegenLinearizer<36, 12>(system).generateCode(name, folder);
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
