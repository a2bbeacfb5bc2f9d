// ct::rbd through find_package(ct): a point-mass pendulum from URDF text falls as
// theta'' = -(g / l) sin(theta).
#include <ct/rbd/rbd.h>

#include <cmath>
#include <iostream>

int main() {
    const std::string urdf = R"(<robot name="pendulum">
      <link name="base"/>
      <joint name="hinge" type="continuous"><parent link="base"/><child link="bob"/>
        <axis xyz="0 1 0"/></joint>
      <link name="bob"><inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
        <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/></inertial></link>
    </robot>)";
    using namespace ct::rbd;
    const auto model = RigidBodyModel<>::fromUrdfString(urdf, BaseType::Fixed);
    RigidBodyData<> data(model);
    Eigen::VectorXd q(1), v(1), tau(1);
    q << 0.3;
    v << 0.0;
    tau << 0.0;
    const double qdd = aba(model, data, q, v, tau)(0);
    // Rotating about +y by theta moves the bob towards -x: gravity pulls theta back.
    const double expected = -(9.81 / 0.5) * std::sin(0.3);
    std::cout << "downstream rbd: qdd = " << qdd << ", expected " << expected << "\n";
    return std::abs(qdd - expected) < 1e-6 ? 0 : 1;
}
