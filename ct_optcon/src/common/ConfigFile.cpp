#include <ct/core/common/Error.h>
#include <ct/optcon/common/ConfigFile.h>

#include <boost/property_tree/info_parser.hpp>
#include <boost/property_tree/json_parser.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ct {
namespace optcon {

boost::property_tree::ptree readConfigFile(const std::string& filename) {
    std::ifstream probe(filename);
    if (!probe)
        throw ct::Error("cannot open settings file '" + filename + "'");
    std::string suffix = filename.size() >= 5 ? filename.substr(filename.size() - 5) : "";
    std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    boost::property_tree::ptree tree;
    try {
        if (suffix == ".json")
            boost::property_tree::read_json(filename, tree);
        else
            boost::property_tree::read_info(filename, tree);
    } catch (const boost::property_tree::file_parser_error& e) {
        std::ostringstream os;
        os << "malformed settings file '" << filename << "' at line " << e.line() << ": "
           << e.message();
        throw ct::Error(os.str());
    }
    return tree;
}

double parseNumber(const std::string& text, const std::string& where) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v))
            return v;
    } catch (const std::exception&) {
    }
    throw ct::Error(where + ": expected a finite number, got '" + text + "'");
}

Eigen::MatrixXd readSparseMatrix(const boost::property_tree::ptree& block, int rows, int cols,
                                 const std::string& where) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
    double scaling = 1.0;
    for (const auto& entry : block) {
        const std::string& key = entry.first;
        const std::string at = where + ", key '" + key + "'";
        if (!entry.second.empty())
            throw ct::Error(at + ": expected a value, got a block");
        if (key == "scaling") {
            scaling = parseNumber(entry.second.data(), at);
            continue;
        }
        int r = -1, c = -1;
        char open = 0, comma = 0, close = 0;
        std::istringstream is(key);
        if (!(is >> open >> r >> comma >> c >> close) || open != '(' || comma != ',' ||
            close != ')' || (is >> std::ws, !is.eof()))
            throw ct::Error(at + ": unknown key (expected 'scaling' or an entry '(row,col)')");
        if (r < 0 || r >= rows || c < 0 || c >= cols) {
            std::ostringstream os;
            os << at << ": entry outside the " << rows << " x " << cols << " matrix";
            throw ct::Error(os.str());
        }
        M(r, c) = parseNumber(entry.second.data(), at);
    }
    return scaling * M;
}

}  // namespace optcon
}  // namespace ct
