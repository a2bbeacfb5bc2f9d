#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

//! The largest fixed size (rows, depth, columns) at which ct's hot loops multiply coefficient-wise.
constexpr int kLazyProductMaxSize = 16;

/**
 * @brief Products of the small matrices in ct's hot loops: dst = lhs rhs (assignProduct),
 * dst += lhs rhs (addProduct), dst -= lhs rhs (subtractProduct).
 *
 * Where rows, depth and columns are all fixed at compile time and at most kLazyProductMaxSize, a
 * coefficient-based (lazy) product, which Eigen unrolls for the size; otherwise Eigen's blocked
 * GEMM. Eigen itself takes the lazy product only while rows + depth + columns < 20: a 12 x 12
 * times 12 x 12 product then goes through GEMM, whose operand packing costs more than the
 * arithmetic (1.7x slower than the lazy product, SSE2 and AVX2 alike; see docs/benchmarks.md).
 * For dynamic sizes GEMM stays (there the lazy product is the slower one). dst must not alias lhs
 * or rhs, as with noalias(). A small fixed product does not instantiate GEMM at all.
 * Usage: `ct::core::assignProduct(Jx, A, Phi);`
 */
template <typename Lhs, typename Rhs>
constexpr bool isSmallFixedProduct();

template <typename Dst, typename Lhs, typename Rhs>
void assignProduct(Dst&& dst, const Eigen::MatrixBase<Lhs>& lhs, const Eigen::MatrixBase<Rhs>& rhs);

template <typename Dst, typename Lhs, typename Rhs>
void addProduct(Dst&& dst, const Eigen::MatrixBase<Lhs>& lhs, const Eigen::MatrixBase<Rhs>& rhs);

template <typename Dst, typename Lhs, typename Rhs>
void subtractProduct(Dst&& dst, const Eigen::MatrixBase<Lhs>& lhs,
                     const Eigen::MatrixBase<Rhs>& rhs);

}  // namespace core
}  // namespace ct

#include "SmallProducts-impl.h"
