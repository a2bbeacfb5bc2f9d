#include <ct/core/common/Error.h>
#include <ct/optcon/common/ConfigFile.h>
#include <ct/optcon/common/MatrixChecks.h>
#include <ct/optcon/costfunction/term/QuadraticWeights.h>

namespace ct {
namespace optcon {

QuadraticWeights readQuadraticWeights(const boost::property_tree::ptree& weights, int n, int m,
                                      const std::string& where, const std::string& kind) {
    auto fail = [&](const std::string& key, const std::string& what) {
        return ct::Error(where + ", key 'weights." + key + "': " + what);
    };
    for (const auto& entry : weights)
        if (entry.first != "Q" && entry.first != "R" && entry.first != "x_des" &&
            entry.first != "u_des")
            throw fail(entry.first, "unknown key");
    auto matrix = [&](const std::string& key, int rows, int cols, bool required) {
        const auto child = weights.get_child_optional(key);
        if (!child) {
            if (required)
                throw fail(key, "missing required key");
            return Eigen::MatrixXd::Zero(rows, cols).eval();
        }
        return readSparseMatrix(*child, rows, cols, where + ", key 'weights." + key + "'");
    };
    QuadraticWeights w;
    w.Q = matrix("Q", n, n, true);
    w.R = matrix("R", m, m, true);
    // Checked here, so that the error names the matrix's key.
    for (const auto& [key, W] : {std::make_pair("Q", &w.Q), std::make_pair("R", &w.R)}) {
        try {
            checkWeight(*W, 0.0, kind + " term", key);
        } catch (const ct::Error& e) {
            throw fail(key, e.what());
        }
    }
    w.x_des = matrix("x_des", n, 1, false);
    w.u_des = matrix("u_des", m, 1, false);
    return w;
}

}  // namespace optcon
}  // namespace ct
