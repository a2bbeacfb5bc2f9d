#pragma once

#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include <ct/core/common/Error.h>

namespace ct {
namespace optcon {
namespace detail {

inline std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

/**
 * @brief Typed reading of settings blocks (INFO or JSON, see readConfigFile) with errors that
 * name the file, the block and the key: numbers, integers, booleans and named choices.
 * Usage: `Reader r(file, "mpc"); s.coldStart_ = r.boolean("coldStart_", text);`
 */
class Reader {
public:
    Reader(std::string file, std::string block)
        : file_(std::move(file)), block_(std::move(block)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw ct::Error("settings file '" + file_ + "', block '" + block_ + "', key '" + key +
                        "': " + what);
    }
    double number(const std::string& key, const std::string& text) const {
        try {
            std::size_t used = 0;
            const double v = std::stod(text, &used);
            if (used != text.size() || !std::isfinite(v))
                throw std::invalid_argument(text);
            return v;
        } catch (const std::exception&) {
            fail(key, "expected a finite number, got '" + text + "'");
        }
    }
    int integer(const std::string& key, const std::string& text) const {
        const double v = number(key, text);
        if (v != std::floor(v) || std::abs(v) > 1e9)
            fail(key, "expected an integer, got '" + text + "'");
        return static_cast<int>(v);
    }
    bool boolean(const std::string& key, const std::string& text) const {
        const std::string t = lower(text);
        if (t == "true" || t == "1")
            return true;
        if (t == "false" || t == "0")
            return false;
        fail(key, "expected true or false, got '" + text + "'");
    }
    template <typename E>
    E choice(const std::string& key, const std::string& text,
             const std::map<std::string, E>& options) const {
        const auto it = options.find(lower(text));
        if (it != options.end())
            return it->second;
        std::string known;
        for (const auto& o : options)
            known += (known.empty() ? "" : ", ") + o.first;
        fail(key, "unknown value '" + text + "' (expected one of: " + known + ")");
    }

private:
    std::string file_, block_;
};

using Handlers = std::map<std::string, std::function<void(const std::string&)>>;

inline void apply(
    const boost::property_tree::ptree& block, const Handlers& handlers, const Reader& reader,
    const std::map<std::string, std::function<void(const boost::property_tree::ptree&)>>&
        subBlocks = {}) {
    for (const auto& entry : block) {
        const std::string& key = entry.first;
        const auto sub = subBlocks.find(key);
        if (sub != subBlocks.end()) {
            sub->second(entry.second);
            continue;
        }
        const auto h = handlers.find(key);
        if (h == handlers.end())
            reader.fail(key, "unknown key");
        if (!entry.second.empty())
            reader.fail(key, "expected a value, got a block");
        h->second(entry.second.data());
    }
}

//! Validates settings read from a file (an error names the file and the block), then stores them:
//! a failed load leaves the target as it was.
template <typename Settings>
void acceptLoaded(Settings& target, const Settings& loaded, const std::string& file,
                  const std::string& block) {
    try {
        loaded.validate();
    } catch (const ct::Error& e) {
        throw ct::Error("settings file '" + file + "', block '" + block + "': " + e.what());
    }
    target = loaded;
}

}  // namespace detail
}  // namespace optcon
}  // namespace ct
