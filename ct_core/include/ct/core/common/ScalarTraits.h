#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

namespace ct {
namespace core {

/**
 * @brief Scalar-generic helpers, so that checks written once work on double and on AD scalars.
 *
 * `isFinite(s)` is std::isfinite for floating-point types. Other scalars (AD, tracing) specialise
 * ScalarTraits; the default treats them as finite, since their value may not be known yet.
 * Usage: `if (!ScalarTraits<S>::isFinite(t)) throw ...;`
 */
template <typename SCALAR, typename Enable = void>
struct ScalarTraits {
    static bool isFinite(const SCALAR&) { return true; }
    static double toDouble(const SCALAR&) { return 0.0; }
};

template <typename SCALAR>
struct ScalarTraits<SCALAR, std::enable_if_t<std::is_arithmetic<SCALAR>::value>> {
    static bool isFinite(const SCALAR& s) { return std::isfinite(s); }
    static double toDouble(const SCALAR& s) { return static_cast<double>(s); }
};

//! True if every coefficient of an Eigen object is finite.
template <typename Derived>
bool allFinite(const Derived& m) {
    using S = typename Derived::Scalar;
    if constexpr (std::is_floating_point<S>::value) {
        // x * 0 is 0 for finite x and NaN for NaN or Inf; Eigen vectorises the reduction.
        return (m.array() * S(0)).sum() == S(0);
    }
    for (Eigen::Index j = 0; j < m.cols(); ++j)
        for (Eigen::Index i = 0; i < m.rows(); ++i)
            if (!ScalarTraits<S>::isFinite(m(i, j)))
                return false;
    return true;
}

}  // namespace core
}  // namespace ct
