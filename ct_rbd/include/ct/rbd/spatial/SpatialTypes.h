#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ct {
namespace rbd {

//! Keeps S out of template argument deduction: the algorithms deduce S from the model only,
//! so Eigen expressions such as VectorXd::Zero(n) convert at the call.
template <typename S>
struct NonDeduced {
    using type = S;
};
template <typename S>
using Nd = typename NonDeduced<S>::type;

// Spatial vectors follow Featherstone's convention with the angular part first:
// a motion vector is (omega, v), a force vector is (n, f), both in some body's coordinates.
template <typename S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <typename S>
using Vector6 = Eigen::Matrix<S, 6, 1>;
template <typename S>
using Matrix6 = Eigen::Matrix<S, 6, 6>;
template <typename S>
using MotionVector = Vector6<S>;
template <typename S>
using ForceVector = Vector6<S>;
template <typename S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S>
using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S>
using Isometry3 = Eigen::Transform<S, 3, Eigen::Isometry>;

//! The skew-symmetric matrix with skew(a) * b = a x b.
template <typename S>
Matrix3<S> skew(const Vector3<S>& a) {
    Matrix3<S> m;
    m << S(0), -a(2), a(1), a(2), S(0), -a(0), -a(1), a(0), S(0);
    return m;
}

/**
 * @brief The spatial cross products of motion vectors: m x n (motion) and m x* f (force).
 *
 * crossMotion(m, n) = (w x nw, w x nv + v x nw); crossForce(m, f) = (w x fn + v x ff, w x ff).
 * Usage: `c = crossMotion(v, vJ); bias = crossForce(v, I * v);`
 */
template <typename S>
MotionVector<S> crossMotion(const MotionVector<S>& m, const MotionVector<S>& n) {
    const Vector3<S> w = m.template head<3>(), v = m.template tail<3>();
    const Vector3<S> nw = n.template head<3>(), nv = n.template tail<3>();
    MotionVector<S> out;
    out.template head<3>() = w.cross(nw);
    out.template tail<3>() = w.cross(nv) + v.cross(nw);
    return out;
}

template <typename S>
ForceVector<S> crossForce(const MotionVector<S>& m, const ForceVector<S>& f) {
    const Vector3<S> w = m.template head<3>(), v = m.template tail<3>();
    const Vector3<S> fn = f.template head<3>(), ff = f.template tail<3>();
    ForceVector<S> out;
    out.template head<3>() = w.cross(fn) + v.cross(ff);
    out.template tail<3>() = w.cross(ff);
    return out;
}

}  // namespace rbd
}  // namespace ct
