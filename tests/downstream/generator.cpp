// Writes derivative code for a pendulum's dynamics f(theta, omega, u) at build time.
#include <ct/core/core.h>

int main(int argc, char** argv) {
    if (argc < 3)
        return 2;
    auto f = [](const auto& z, auto& dz) {
        using std::sin;
        dz(0) = z(1);
        dz(1) = -9.81 * sin(z(0)) - 0.1 * z(1) + z(2);
    };
    ct::core::DerivativesCodegen<3, 2> d(f);
    d.generateCode(argv[1], argv[2]);
    return 0;
}
