#pragma once

// Hand-written Jacobians of the reference functions in ReferenceFunctions.h: the independent check
// of the derivative engines and the baseline the benchmark compares them with. Written the way one
// would by hand for speed: shared trigonometric terms, only the structurally non-zero partials,
// and for the chain a recurrence on the derivative row of the running value.

#include <Eigen/Core>
#include <cmath>

namespace ct_test {

struct QuadrotorJacobian {
    void operator()(const Eigen::Matrix<double, 16, 1>& z, Eigen::Matrix<double, 12, 16>& J) const {
        const double cphi = std::cos(z(3)), sphi = std::sin(z(3));
        const double cth = std::cos(z(4)), sth = std::sin(z(4));
        const double cpsi = std::cos(z(5)), spsi = std::sin(z(5));
        const double p = z(9), q = z(10), r = z(11), thrust = z(12);
        const double sec = 1.0 / cth, tth = sth * sec;
        // A and B are the rate terms of the Euler kinematics and their derivative in roll.
        const double A = sphi * q + cphi * r, B = cphi * q - sphi * r;
        // The thrust direction (third column of the rotation) and its roll/pitch derivatives.
        const double r0 = cphi * sth * cpsi + sphi * spsi;
        const double r1 = cphi * sth * spsi - sphi * cpsi;
        const double r2 = cphi * cth;
        const double cphiCthT = cphi * cth * thrust;

        J.setZero();
        J(0, 6) = 1.0;
        J(1, 7) = 1.0;
        J(2, 8) = 1.0;

        J(3, 3) = tth * B;
        J(3, 4) = A * sec * sec;
        J(3, 9) = 1.0;
        J(3, 10) = sphi * tth;
        J(3, 11) = cphi * tth;
        J(4, 3) = -A;
        J(4, 10) = cphi;
        J(4, 11) = -sphi;
        J(5, 3) = B * sec;
        J(5, 4) = A * sec * tth;
        J(5, 10) = sphi * sec;
        J(5, 11) = cphi * sec;

        J(6, 3) = (cphi * spsi - sphi * sth * cpsi) * thrust;
        J(6, 4) = cphiCthT * cpsi;
        J(6, 5) = -r1 * thrust;
        J(6, 12) = r0;
        J(7, 3) = -(sphi * sth * spsi + cphi * cpsi) * thrust;
        J(7, 4) = cphiCthT * spsi;
        J(7, 5) = r0 * thrust;
        J(7, 12) = r1;
        J(8, 3) = -sphi * cth * thrust;
        J(8, 4) = -cphi * sth * thrust;
        J(8, 12) = r2;

        // Same inertia as ct_test::Quadrotor; with Jx == Jy the yaw rate has no gyroscopic terms.
        constexpr double Jx = 0.03, Jy = 0.03, Jz = 0.05;
        J(9, 10) = -(Jz - Jy) / Jx * r;
        J(9, 11) = -(Jz - Jy) / Jx * q;
        J(9, 13) = 1.0 / Jx;
        J(10, 9) = -(Jx - Jz) / Jy * r;
        J(10, 11) = -(Jx - Jz) / Jy * p;
        J(10, 14) = 1.0 / Jy;
        if constexpr (Jy != Jx) {
            J(11, 9) = -(Jy - Jx) / Jz * q;
            J(11, 10) = -(Jy - Jx) / Jz * p;
        }
        J(11, 15) = 1.0 / Jz;
    }
};

struct LongChainJacobian {
    void operator()(const Eigen::Matrix<double, 48, 1>& z, Eigen::Matrix<double, 36, 48>& J) const {
        using Row = Eigen::Matrix<double, 1, 48>;
        // c_i = sin(c_{i-1} + z_i) cos(z_{i+18}) + u c_{i-1}: its gradient is the previous one
        // scaled by dc_i/dc_{i-1}, plus the three direct partials. The row lives in a contiguous
        // vector so the scaling vectorises; J's rows are strided and only written.
        Row g = Row::Unit(0);  // c_{-1} = z_0
        double c = z(0);
        for (int i = 0; i < 18; ++i) {
            const double a = c + z(i);
            const double sa = std::sin(a), ca = std::cos(a);
            const double sk = std::sin(z(i + 18)), ck = std::cos(z(i + 18));
            const double u = z(36 + i % 12);
            const double cPrev = c;
            c = sa * ck + u * c;
            g *= ca * ck + u;
            g(i) += ca * ck;
            g(18 + i) -= sa * sk;
            g(36 + i % 12) += cPrev;
            J.row(i) = g;
        }
        // d_i = cos(d_{i-1} z_{18+i}) + sin(z_i) u' + c_17: every row adds the (dense) gradient of
        // c_17 to the scaled previous row.
        const Row gc = g;
        Row h = Row::Unit(35);  // d_{-1} = z_35
        double d = z(35);
        for (int i = 0; i < 18; ++i) {
            const double zk = z(18 + i);
            const double b = d * zk;
            const double sb = std::sin(b), cb = std::cos(b);
            const double s0 = std::sin(z(i)), c0 = std::cos(z(i));
            const int ui = 36 + (i + 5) % 12;
            const double u = z(ui);
            const double dPrev = d;
            d = cb + s0 * u + c;
            h = (-sb * zk) * h + gc;
            h(18 + i) -= sb * dPrev;
            h(i) += c0 * u;
            h(ui) += s0;
            J.row(18 + i) = h;
        }
    }
};

}  // namespace ct_test
