// Build-time generator: writes <name>.h/.c for ct_test::AotFunction (see ct_generate_code).
#include <ct/core/core.h>

#include <iostream>

#include "TestFunctions.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "usage: " << argv[0] << " <name> <output folder>\n";
        return 2;
    }
    try {
        ct::core::DerivativesCodegen<3, 2> d(ct_test::AotFunction{});
        d.generateCode(argv[1], argv[2]);
    } catch (const std::exception& e) {
        std::cerr << "generator: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
