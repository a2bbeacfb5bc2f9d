// libFuzzer target: RigidBodyModel::fromUrdfString (a floating base when the first byte is odd).
// A model that loads is also run through forward kinematics and the mass matrix at q = 0.
#include <ct/rbd/rbd.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    const auto base = (data[0] & 1) != 0 ? ct::rbd::BaseType::Floating : ct::rbd::BaseType::Fixed;
    const std::string xml(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        const auto model = ct::rbd::RigidBodyModel<>::fromUrdfString(xml, base);
        ct::rbd::RigidBodyData<> d(model);
        (void)ct::rbd::crba(model, d, Eigen::VectorXd(Eigen::VectorXd::Zero(model.nJoints())));
    } catch (const ct::Error&) {
    }
    return 0;
}
