#pragma once

// Random points in a box around a centre, for the HyQ tests.

#include <Eigen/Core>
#include <random>

namespace ct_test {

//! center + a uniform sample of [-scale, scale] in every entry.
inline Eigen::VectorXd randomNear(const Eigen::VectorXd& center, double scale, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-scale, scale);
    Eigen::VectorXd x = center;
    for (int i = 0; i < x.size(); ++i)
        x(i) += d(rng);
    return x;
}

}  // namespace ct_test
