#pragma once

#include <cmath>

#include "SpatialTypes.h"

namespace ct {
namespace rbd {

/**
 * @brief Rotations as Euler angles XYZ, rotation matrices and quaternions, for any scalar.
 *
 * Euler XYZ (a, b, c) are intrinsic: R = Rx(a) Ry(b) Rz(c), R maps body to world coordinates.
 * The body angular velocity is w_B = T(b, c) (a', b', c'); eulerRatesFromBodyRates inverts T
 * (singular at b = +-pi/2). Usage: `Matrix3<S> R = rotationFromEulerXYZ(eulerXYZ);`
 */
template <typename S>
Matrix3<S> rotationFromEulerXYZ(const Vector3<S>& e) {
    using std::cos;
    using std::sin;
    const S ca = cos(e(0)), sa = sin(e(0)), cb = cos(e(1)), sb = sin(e(1)), cc = cos(e(2)),
            sc = sin(e(2));
    Matrix3<S> R;
    R << cb * cc, -cb * sc, sb,                                    //
        ca * sc + sa * sb * cc, ca * cc - sa * sb * sc, -sa * cb,  //
        sa * sc - ca * sb * cc, sa * cc + ca * sb * sc, ca * cb;
    return R;
}

//! Euler XYZ angles of R with b in [-pi/2, pi/2] (double only: it branches at the singularity).
inline Vector3<double> eulerXYZFromRotation(const Matrix3<double>& R) {
    const double b = std::atan2(R(0, 2), std::sqrt(R(0, 0) * R(0, 0) + R(0, 1) * R(0, 1)));
    const double a = std::atan2(-R(1, 2), R(2, 2));
    const double c = std::atan2(-R(0, 1), R(0, 0));
    return Vector3<double>(a, b, c);
}

//! T(b, c) with w_B = T (a', b', c').
template <typename S>
Matrix3<S> bodyRatesFromEulerRatesXYZ(const Vector3<S>& e) {
    using std::cos;
    using std::sin;
    const S cb = cos(e(1)), sb = sin(e(1)), cc = cos(e(2)), sc = sin(e(2));
    Matrix3<S> T;
    T << cb * cc, sc, S(0), -cb * sc, cc, S(0), sb, S(0), S(1);
    return T;
}

//! (a', b', c') = T^-1 w_B, in closed form.
template <typename S>
Vector3<S> eulerRatesFromBodyRatesXYZ(const Vector3<S>& e, const Vector3<S>& wB) {
    using std::cos;
    using std::sin;
    const S cb = cos(e(1)), sb = sin(e(1)), cc = cos(e(2)), sc = sin(e(2));
    const S ad = (cc * wB(0) - sc * wB(1)) / cb;
    Vector3<S> rates;
    rates << ad, sc * wB(0) + cc * wB(1), wB(2) - sb * ad;
    return rates;
}

//! R of a unit quaternion (w, x, y, z); the quaternion is normalised first.
template <typename S>
Matrix3<S> rotationFromQuaternion(const Eigen::Quaternion<S>& q) {
    return q.normalized().toRotationMatrix();
}

//! R of a rotation by angle about a unit axis (Rodrigues): I + sin S(a) + (1 - cos) S(a)^2.
template <typename S>
Matrix3<S> rotationAboutAxis(const Vector3<S>& axis, const S& angle) {
    using std::cos;
    using std::sin;
    const Matrix3<S> K = skew(axis);
    return Matrix3<S>::Identity() + sin(angle) * K + (S(1) - cos(angle)) * (K * K);
}

}  // namespace rbd
}  // namespace ct
