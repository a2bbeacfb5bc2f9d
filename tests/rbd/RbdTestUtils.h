#pragma once

#include <ct/rbd/rbd.h>
#include <random>
#include <string>

namespace rbd_test {

//! A test robot's URDF path; "models/<file>" names one of ct_models' robots.
inline std::string urdf(const std::string& file) {
    if (file.rfind("models/", 0) == 0)
        return std::string(CT_MODELS_URDF_DIR) + "/" + file.substr(7);
    return std::string(CT_RBD_TEST_URDF_DIR) + "/" + file;
}

inline Eigen::VectorXd randomVector(int n, std::mt19937& rng, double scale) {
    std::uniform_real_distribution<double> d(-scale, scale);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i)
        v(i) = d(rng);
    return v;
}

inline ct::rbd::Isometry3<double> randomPose(std::mt19937& rng) {
    ct::rbd::Isometry3<double> T = ct::rbd::Isometry3<double>::Identity();
    T.linear() = ct::rbd::rotationFromEulerXYZ(ct::rbd::Vector3<double>(randomVector(3, rng, 1.2)));
    T.translation() = randomVector(3, rng, 2.0);
    return T;
}

//! The world position of body i's centre of mass, after forward kinematics.
inline Eigen::Vector3d comWorld(const ct::rbd::RigidBodyModel<>& model,
                                const ct::rbd::RigidBodyData<>& data, int i) {
    const ct::rbd::Isometry3<double> T = data.X0[i].pose();
    return T * model.inertia(i).com();
}

}  // namespace rbd_test
