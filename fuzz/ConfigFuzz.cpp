// libFuzzer target: the settings reader (INFO, or JSON when the first byte is odd). Any input may
// be refused with a ct::Error; anything else (a crash, another exception, a hang) is a finding.
#include <ct/core/common/Error.h>
#include <ct/optcon/common/ConfigFile.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    const bool json = (data[0] & 1) != 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        ct::optcon::parseConfigText(text, json, "<fuzz input>");
    } catch (const ct::Error&) {
    }
    return 0;
}
