#pragma once

#include <Eigen/Core>

namespace ct_test {

// The function whose derivative code the test suite generates at build time.
struct AotFunction {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 3, 1>& x, Eigen::Matrix<T, 2, 1>& y) const {
        using std::cos;
        using std::exp;
        using std::sin;
        y(0) = sin(x(0)) * exp(x(1)) + x(2) * x(2);
        y(1) = cos(x(0) * x(2)) - 3.0 * x(1);
    }
};

}  // namespace ct_test
