#pragma once

namespace ct {
namespace core {

template <typename Lhs, typename Rhs>
constexpr bool isSmallFixedProduct() {
    constexpr int rows = Lhs::RowsAtCompileTime, depth = Lhs::ColsAtCompileTime,
                  cols = Rhs::ColsAtCompileTime;
    return rows != Eigen::Dynamic && depth != Eigen::Dynamic && cols != Eigen::Dynamic &&
           rows <= kLazyProductMaxSize && depth <= kLazyProductMaxSize &&
           cols <= kLazyProductMaxSize;
}

template <typename Dst, typename Lhs, typename Rhs>
inline void assignProduct(Dst&& dst, const Eigen::MatrixBase<Lhs>& lhs,
                          const Eigen::MatrixBase<Rhs>& rhs) {
    if constexpr (isSmallFixedProduct<Lhs, Rhs>())
        dst.noalias() = lhs.lazyProduct(rhs);
    else
        dst.noalias() = lhs * rhs;
}

template <typename Dst, typename Lhs, typename Rhs>
inline void addProduct(Dst&& dst, const Eigen::MatrixBase<Lhs>& lhs,
                       const Eigen::MatrixBase<Rhs>& rhs) {
    if constexpr (isSmallFixedProduct<Lhs, Rhs>())
        dst.noalias() += lhs.lazyProduct(rhs);
    else
        dst.noalias() += lhs * rhs;
}

template <typename Dst, typename Lhs, typename Rhs>
inline void subtractProduct(Dst&& dst, const Eigen::MatrixBase<Lhs>& lhs,
                            const Eigen::MatrixBase<Rhs>& rhs) {
    if constexpr (isSmallFixedProduct<Lhs, Rhs>())
        dst.noalias() -= lhs.lazyProduct(rhs);
    else
        dst.noalias() -= lhs * rhs;
}

}  // namespace core
}  // namespace ct
