#include <ct/core/common/Error.h>
#include <ct/core/common/ReadFile.h>
#include <ct/optcon/common/ConfigFile.h>

#include <boost/property_tree/info_parser.hpp>
#include <boost/property_tree/json_parser.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace ct {
namespace optcon {

namespace {

using boost::property_tree::ptree;

// Settings files are a few kilobytes; the bounds keep hostile input (a huge file, an include of
// a device, a file nested 10^5 levels deep for Boost's recursive parser) to a clear error.
constexpr std::size_t kMaxFileBytes = 4u << 20;
constexpr std::size_t kMaxTotalBytes = 16u << 20;
constexpr int kMaxIncludeDepth = 8;

//! Where the lines of the text handed to Boost came from (includes are expanded before parsing):
//! runs of consecutive lines of one file.
class LineOrigins {
public:
    void add(const std::string& file, int line) {
        if (runs_.empty() || runs_.back().file != file ||
            runs_.back().firstLine + (lines_ - runs_.back().start) != line)
            runs_.push_back({lines_, line, file});
        ++lines_;
    }
    //! "'<file>', line <n>" for line `index` (0-based) of the expanded text.
    std::pair<std::string, int> at(int index, const std::string& fallback) const {
        if (runs_.empty() || index < 0)
            return {fallback, index + 1};
        index = std::min(index, lines_ - 1);  // an error at the end of the text: its last line
        auto run = std::upper_bound(runs_.begin(), runs_.end(), index,
                                    [](int i, const Run& r) { return i < r.start; });
        --run;
        return {run->file, run->firstLine + (index - run->start)};
    }

private:
    struct Run {
        int start, firstLine;
        std::string file;
    };
    std::vector<Run> runs_;
    int lines_ = 0;
};

std::string readSettingsFile(const std::string& filename, const std::string& where) {
    return core::readRegularFile(filename, kMaxFileBytes, where);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool endsWithJson(const std::string& filename) {
    return filename.size() >= 5 && lower(filename.substr(filename.size() - 5)) == ".json";
}

// The file name of an INFO `#include "name"` (or `#include name`) line, or "" if the line is not
// an include.
bool parseInclude(const std::string& line, std::string& name) {
    std::size_t i = line.find_first_not_of(" \t\r");
    if (i == std::string::npos || line.compare(i, 8, "#include") != 0)
        return false;
    i = line.find_first_not_of(" \t\r", i + 8);
    name.clear();
    if (i == std::string::npos)
        return true;
    if (line[i] == '"') {
        const std::size_t end = line.find('"', i + 1);
        name = line.substr(i + 1, end == std::string::npos ? std::string::npos : end - i - 1);
    } else {
        const std::size_t end = line.find_first_of(" \t\r;", i);
        name = line.substr(i, end == std::string::npos ? std::string::npos : end - i);
    }
    return true;
}

// Expands INFO includes ourselves (Boost's parser would follow `#include "/dev/zero"` for ever).
void expandInfo(const std::string& text, const std::string& name, int depth, std::string& out,
                LineOrigins& origins) {
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
        ++number;
        std::string included;
        if (parseInclude(line, included)) {
            const std::string at =
                "settings file '" + name + "', line " + std::to_string(number) + ": ";
            if (included.empty())
                throw ct::Error(at + "#include without a file name");
            if (depth + 1 > kMaxIncludeDepth)
                throw ct::Error(at + "includes nested deeper than " +
                                std::to_string(kMaxIncludeDepth) + " (a recursive include?)");
            expandInfo(readSettingsFile(included, at + "#include"), included, depth + 1, out,
                       origins);
            continue;
        }
        out += line;
        out += '\n';
        origins.add(name, number);
        if (out.size() > kMaxTotalBytes)
            throw ct::Error("settings file '" + name + "' with its includes is larger than " +
                            std::to_string(kMaxTotalBytes >> 20) + " MB");
    }
}

// Boost's parsers and ptree's destructor recurse once per level: refuse deep nesting up front.
void checkNesting(const std::string& text, bool json, const LineOrigins& origins,
                  const std::string& name) {
    int depth = 0, line = 0;
    bool inString = false, inComment = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            inComment = false;
            if (!json)
                inString = false;  // INFO strings end with their line
            continue;
        }
        if (inComment)
            continue;
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (!json && c == ';') {
            inComment = true;
        } else if (c == '{' || (json && c == '[')) {
            if (++depth > kMaxConfigNesting) {
                const auto [file, number] = origins.at(line, name);
                throw ct::Error("settings file '" + file + "', line " + std::to_string(number) +
                                ": blocks nested deeper than " + std::to_string(kMaxConfigNesting) +
                                " levels");
            }
        } else if (c == '}' || (json && c == ']')) {
            depth = std::max(0, depth - 1);
        }
    }
}

// A key given twice in one block is a mistake (Boost keeps both and readers see the first);
// JSON arrays have empty keys, which may repeat.
void checkDuplicates(const ptree& node, const std::string& path, const std::string& name) {
    std::vector<std::string> keys;
    for (const auto& child : node)
        if (!child.first.empty())
            keys.push_back(child.first);
    std::sort(keys.begin(), keys.end());
    const auto twice = std::adjacent_find(keys.begin(), keys.end());
    if (twice != keys.end())
        throw ct::Error("settings file '" + name + "': key '" + path + *twice +
                        "' is given more than once");
    for (const auto& child : node)
        checkDuplicates(child.second, path + (child.first.empty() ? "[]" : child.first) + ".",
                        name);
}

}  // namespace

ptree parseConfigText(const std::string& text, bool json, const std::string& name) {
    if (text.size() > kMaxFileBytes)
        throw ct::Error("settings file '" + name + "' is larger than " +
                        std::to_string(kMaxFileBytes >> 20) + " MB");
    std::string expanded;
    LineOrigins origins;
    if (json)
        expanded = text;  // no includes: lines are the text's own
    else
        expandInfo(text, name, 0, expanded, origins);
    checkNesting(expanded, json, origins, name);
    ptree tree;
    try {
        std::istringstream is(expanded);
        if (json)
            boost::property_tree::read_json(is, tree);
        else
            boost::property_tree::read_info(is, tree);
    } catch (const boost::property_tree::file_parser_error& e) {
        const auto [file, line] = origins.at(static_cast<int>(e.line()) - 1, name);
        std::ostringstream os;
        os << "malformed settings file '" << file << "' at line " << line << ": " << e.message();
        throw ct::Error(os.str());
    }
    checkDuplicates(tree, "", name);
    return tree;
}

ptree readConfigFile(const std::string& filename) {
    return parseConfigText(readSettingsFile(filename, "settings file"), endsWithJson(filename),
                           filename);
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

Eigen::MatrixXd readSparseMatrix(const ptree& block, int rows, int cols, const std::string& where) {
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
