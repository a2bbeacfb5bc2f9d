#pragma once

#include <cmath>
#include <limits>

namespace ct {
namespace core {

/**
 * @brief Finite-difference step for a coordinate of value x: eps^(1/2) max(1, |x|) for forward
 * differences, eps^(1/3) max(1, |x|) for central ones (the error-balancing choices), rounded so
 * that x + h - x == h exactly.
 *
 * Usage: `const double h = numDiffStep(x(i), central);`
 */
inline double numDiffStep(double x, bool central) {
    const double eps = std::numeric_limits<double>::epsilon();
    const double base = central ? std::cbrt(eps) : std::sqrt(eps);
    volatile double shifted = x + base * std::max(1.0, std::abs(x));
    return shifted - x;
}

//! The step for second differences (Hessians): eps^(1/4) max(1, |x|).
inline double numDiffStepSecondOrder(double x) {
    const double eps = std::numeric_limits<double>::epsilon();
    volatile double shifted = x + std::pow(eps, 0.25) * std::max(1.0, std::abs(x));
    return shifted - x;
}

}  // namespace core
}  // namespace ct
