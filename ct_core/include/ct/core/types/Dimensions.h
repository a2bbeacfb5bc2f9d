#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

//! a + b for compile-time dimensions, Eigen::Dynamic if either one is dynamic.
constexpr int addDimensions(int a, int b) {
    return (a == Eigen::Dynamic || b == Eigen::Dynamic) ? int(Eigen::Dynamic) : a + b;
}

}  // namespace core
}  // namespace ct
