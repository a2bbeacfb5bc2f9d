#pragma once

#include <string>

namespace ct {
namespace models {

/**
 * @brief The path of one of ct_models' URDF files.
 *
 * Looks in $CT_MODELS_URDF_DIR, then in the source tree ct was built from, then in the installed
 * share folder; throws ct::Error naming the places it looked.
 * Usage: `auto model = RigidBodyModel<>::fromUrdfFile(urdfFile("hyq.urdf"), BaseType::Floating);`
 */
std::string urdfFile(const std::string& fileName);

}  // namespace models
}  // namespace ct
