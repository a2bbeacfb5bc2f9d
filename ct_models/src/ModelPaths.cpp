#include <ct/core/common/Error.h>
#include <ct/models/ModelPaths.h>
#include <cstdlib>
#include <fstream>

namespace ct {
namespace models {

std::string urdfFile(const std::string& fileName) {
    std::string tried;
    const auto exists = [&](const std::string& dir) {
        const std::string path = dir + "/" + fileName;
        tried += " " + path;
        return std::ifstream(path).good() ? path : std::string();
    };
    if (const char* env = std::getenv("CT_MODELS_URDF_DIR"))
        if (auto p = exists(env); !p.empty())
            return p;
    // The source tree first: it is what this build was made from (an older install may differ).
    if (auto p = exists(CT_MODELS_URDF_SOURCE_DIR); !p.empty())
        return p;
    if (auto p = exists(CT_MODELS_URDF_INSTALL_DIR); !p.empty())
        return p;
    throw ct::Error("ct::models::urdfFile: '" + fileName + "' not found; looked at" + tried);
}

}  // namespace models
}  // namespace ct
