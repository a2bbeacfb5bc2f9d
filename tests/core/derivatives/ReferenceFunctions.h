#pragma once

// Reference functions for the derivative engines, shared by tests/core/derivatives and
// benchmarks/core/DerivativesBenchmark.cpp.

#include <Eigen/Core>
#include <cmath>

namespace ct_test {

// Quadrotor: z = [position, ZYX Euler angles (roll, pitch, yaw), velocity, body rates, u], with
// u = [thrust, roll/pitch/yaw moments]; mass 1 kg, inertia diag(0.03, 0.03, 0.05).
struct Quadrotor {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 16, 1>& z, Eigen::Matrix<T, 12, 1>& dz) const {
        using std::cos;
        using std::sin;
        const T phi = z(3), theta = z(4), psi = z(5);
        const T cphi = cos(phi), sphi = sin(phi), cth = cos(theta), sth = sin(theta);
        const T cpsi = cos(psi), spsi = sin(psi);
        const T p = z(9), q = z(10), r = z(11);
        const T thrust = z(12);
        for (int i = 0; i < 3; ++i)
            dz(i) = z(6 + i);
        // Euler-angle rates from body rates.
        dz(3) = p + sphi * sth / cth * q + cphi * sth / cth * r;
        dz(4) = cphi * q - sphi * r;
        dz(5) = sphi / cth * q + cphi / cth * r;
        // Acceleration: R(phi, theta, psi) [0, 0, thrust] / m - g.
        dz(6) = (cphi * sth * cpsi + sphi * spsi) * thrust;
        dz(7) = (cphi * sth * spsi - sphi * cpsi) * thrust;
        dz(8) = cphi * cth * thrust - 9.81;
        const double Jx = 0.03, Jy = 0.03, Jz = 0.05;
        dz(9) = (z(13) - (Jz - Jy) * q * r) / Jx;
        dz(10) = (z(14) - (Jx - Jz) * p * r) / Jy;
        dz(11) = (z(15) - (Jy - Jx) * p * q) / Jz;
    }
};

// 36 states, 12 inputs: a chain of coupled links, each depending on its predecessor, as in a
// recursive rigid-body pass: c_i = sin(c_{i-1} + x_i) * cos(x_{i+18}) + u_{i mod 12} c_{i-1}.
struct LongChain {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 48, 1>& z, Eigen::Matrix<T, 36, 1>& y) const {
        using std::cos;
        using std::sin;
        T c = z(0);
        for (int i = 0; i < 18; ++i) {
            c = sin(c + z(i)) * cos(z(i + 18)) + z(36 + i % 12) * c;
            y(i) = c;
        }
        T d = z(35);
        for (int i = 0; i < 18; ++i) {
            d = cos(d * z(18 + i)) + sin(z(i)) * z(36 + (i + 5) % 12) + c;
            y(18 + i) = d;
        }
    }
};

}  // namespace ct_test
