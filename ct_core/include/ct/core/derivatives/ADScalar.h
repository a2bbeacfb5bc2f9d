#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "../common/ScalarTraits.h"

namespace ct {
namespace core {

/**
 * @brief The automatic-differentiation scalar: Eigen's forward-mode AutoDiffScalar.
 *
 * ADScalar carries a run-time number of directional derivatives (any system size);
 * ADScalarN<K> carries K of them at compile time, which is several times faster (no heap).
 * Write systems with unqualified math (`using std::sin; sin(x(0))`) so ADL finds Eigen's
 * overloads. Usage: `MySystem<ct::core::ADScalar> adSystem;`
 */
using ADScalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;

template <int NUM_DIRECTIONS>
using ADScalarN = Eigen::AutoDiffScalar<Eigen::Matrix<double, NUM_DIRECTIONS, 1>>;

//! The branch-free conditional c ? a : b for AD scalars (ADCGScalar records it as a select).
template <typename DerType>
Eigen::AutoDiffScalar<DerType> conditional(bool c, const Eigen::AutoDiffScalar<DerType>& a,
                                           const Eigen::AutoDiffScalar<DerType>& b) {
    return c ? a : b;
}

//! Finite checks and printing use the value part of an AD scalar (nested ones recursively).
template <typename DerType>
struct ScalarTraits<Eigen::AutoDiffScalar<DerType>, void> {
    using S = Eigen::AutoDiffScalar<DerType>;
    using Inner = typename Eigen::internal::remove_all<DerType>::type::Scalar;
    static bool isFinite(const S& s) { return ScalarTraits<Inner>::isFinite(s.value()); }
    static double toDouble(const S& s) { return ScalarTraits<Inner>::toDouble(s.value()); }
};

}  // namespace core
}  // namespace ct
