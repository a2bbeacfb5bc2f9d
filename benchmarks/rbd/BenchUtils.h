#pragma once

#include <Eigen/Core>
#include <random>

namespace rbd_bench {
//! A reproducible random vector with entries in [-scale, scale].
inline Eigen::VectorXd randomVector(int n, unsigned seed, double scale = 1.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-scale, scale);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i)
        v(i) = d(rng);
    return v;
}
}  // namespace rbd_bench
