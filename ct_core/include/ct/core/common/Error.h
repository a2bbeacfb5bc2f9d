#pragma once

#include <stdexcept>
#include <string>

namespace ct {

/**
 * @brief The exception ct throws for bad input and failed computations.
 *
 * Every message names the object that complained, what it expected and what it received, so
 * that a user can fix the call without a debugger.
 * Usage: `throw ct::Error("Integrator::integrate_const: dt must be > 0, got -0.1");`
 */
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ct
