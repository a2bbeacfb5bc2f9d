#pragma once

#include <cstddef>
#include <string>

namespace ct {
namespace core {

/**
 * @brief The contents of the regular file at `path`, at most `maxBytes` long. The file is opened
 * without blocking and checked through the opened descriptor, so a device (`/dev/zero`), a FIFO or
 * a folder gives a ct::Error instead of a read that never ends; so do a missing file and a file
 * over the bound. Errors start with `where`: "<where>: cannot open '<path>'".
 * Usage: `const std::string xml = readRegularFile(path, 32u << 20, "fromUrdfFile");`
 */
std::string readRegularFile(const std::string& path, std::size_t maxBytes,
                            const std::string& where);

}  // namespace core
}  // namespace ct
