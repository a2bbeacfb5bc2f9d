#pragma once

#include "SpatialTypes.h"

namespace ct {
namespace rbd {

/**
 * @brief A Plücker coordinate transform X from frame A to frame B (Featherstone's B_X_A).
 *
 * X = rot(E) xlt(r): E rotates A coordinates into B coordinates and r is B's origin in A
 * coordinates. A frame B with pose (R, p) in A has E = R^T, r = p. Motion: (E w, E(v - r x w));
 * force: (E(n - r x f), E f). Usage: `MotionVector<double> vB = X_BA.applyMotion(vA);`
 */
template <typename S>
class SpatialTransform {
public:
    SpatialTransform() : E_(Matrix3<S>::Identity()), r_(Vector3<S>::Zero()) {}
    SpatialTransform(const Matrix3<S>& E, const Vector3<S>& r) : E_(E), r_(r) {}

    //! The transform into a frame whose pose in the current frame is (R, p).
    static SpatialTransform fromPose(const Matrix3<S>& R, const Vector3<S>& p) {
        return SpatialTransform(R.transpose(), p);
    }

    const Matrix3<S>& E() const { return E_; }
    const Vector3<S>& r() const { return r_; }
    //! The pose (R, p) of B in A, the inverse reading of this transform.
    Isometry3<S> pose() const {
        Isometry3<S> T = Isometry3<S>::Identity();
        T.linear() = E_.transpose();
        T.translation() = r_;
        return T;
    }

    MotionVector<S> applyMotion(const MotionVector<S>& m) const {
        const Vector3<S> w = m.template head<3>();
        const Vector3<S> v = m.template tail<3>() - r_.cross(w);
        MotionVector<S> out;
        out.template head<3>() = E_ * w;
        out.template tail<3>() = E_ * v;
        return out;
    }
    ForceVector<S> applyForce(const ForceVector<S>& f) const {
        const Vector3<S> ff = f.template tail<3>();
        const Vector3<S> n = f.template head<3>() - r_.cross(ff);
        ForceVector<S> out;
        out.template head<3>() = E_ * n;
        out.template tail<3>() = E_ * ff;
        return out;
    }
    //! X^-1 m: motion from B back to A.
    MotionVector<S> applyInverseMotion(const MotionVector<S>& m) const {
        const Vector3<S> w = E_.transpose() * m.template head<3>();
        const Vector3<S> v = E_.transpose() * m.template tail<3>();
        MotionVector<S> out;
        out.template head<3>() = w;
        out.template tail<3>() = v + r_.cross(w);
        return out;
    }
    //! X^T f: a force in B expressed in A (the force transform of X^-1).
    ForceVector<S> applyTransposeForce(const ForceVector<S>& f) const {
        const Vector3<S> ff = E_.transpose() * f.template tail<3>();
        const Vector3<S> n = E_.transpose() * f.template head<3>();
        ForceVector<S> out;
        out.template head<3>() = n + r_.cross(ff);
        out.template tail<3>() = ff;
        return out;
    }
    //! X^T F for the columns of a 6 x k force matrix.
    template <typename Derived>
    Eigen::Matrix<S, 6, Derived::ColsAtCompileTime> applyTransposeForceColumns(
        const Eigen::MatrixBase<Derived>& F) const {
        Eigen::Matrix<S, 6, Derived::ColsAtCompileTime> out(6, F.cols());
        for (Eigen::Index j = 0; j < F.cols(); ++j)
            out.col(j) = applyTransposeForce(ForceVector<S>(F.col(j)));
        return out;
    }

    //! (this * other) transforms A -> C when other is A -> B and this is B -> C.
    SpatialTransform operator*(const SpatialTransform& other) const {
        return SpatialTransform(E_ * other.E_, Vector3<S>(other.r_ + other.E_.transpose() * r_));
    }
    SpatialTransform inverse() const {
        return SpatialTransform(E_.transpose(), Vector3<S>(-(E_ * r_)));
    }

    //! The 6 x 6 motion transform matrix [E 0; -E skew(r) E].
    Matrix6<S> matrix() const {
        Matrix6<S> X = Matrix6<S>::Zero();
        X.template topLeftCorner<3, 3>() = E_;
        X.template bottomRightCorner<3, 3>() = E_;
        X.template bottomLeftCorner<3, 3>() = -E_ * skew(r_);
        return X;
    }

    /**
     * X^T I X: a symmetric inertia [A B; B^T C] given in B, expressed in A. With the rotated
     * blocks A', B', C' (E^T . E) and S = skew(r): [A' + M + M^T - S C' S, B' + S C'; ., C'],
     * M = S B'^T. Exploiting the structure and the symmetry takes about a third of the products
     * of the dense 6 x 6 form, which matters most in generated code.
     */
    Matrix6<S> transformInertiaToParent(const Matrix6<S>& I) const {
        const Matrix3<S> A = rotateSymmetric(I.template topLeftCorner<3, 3>());
        const Matrix3<S> C = rotateSymmetric(I.template bottomRightCorner<3, 3>());
        const Matrix3<S> B = E_.transpose() * I.template topRightCorner<3, 3>() * E_;
        const Matrix3<S> Sr = skew(r_);
        const Matrix3<S> SC = Sr * C;
        const Matrix3<S> M = Sr * B.transpose();
        const Matrix3<S> SCS = SC * Sr;
        Matrix6<S> out;
        for (int i = 0; i < 3; ++i)
            for (int j = i; j < 3; ++j) {
                const S a = A(i, j) + M(i, j) + M(j, i) - SCS(i, j);
                out(i, j) = a;
                out(j, i) = a;
                out(3 + i, 3 + j) = C(i, j);
                out(3 + j, 3 + i) = C(i, j);
            }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const S b = B(i, j) + SC(i, j);
                out(i, 3 + j) = b;
                out(3 + j, i) = b;
            }
        return out;
    }

    template <typename T>
    SpatialTransform<T> cast() const {
        return SpatialTransform<T>(E_.template cast<T>(), r_.template cast<T>());
    }

private:
    //! E^T Y E for a symmetric Y, computing each distinct entry once.
    Matrix3<S> rotateSymmetric(const Matrix3<S>& Y) const {
        const Matrix3<S> T = E_.transpose() * Y;
        Matrix3<S> out;
        for (int i = 0; i < 3; ++i)
            for (int j = i; j < 3; ++j) {
                const S v = T(i, 0) * E_(0, j) + T(i, 1) * E_(1, j) + T(i, 2) * E_(2, j);
                out(i, j) = v;
                out(j, i) = v;
            }
        return out;
    }

    Matrix3<S> E_;
    Vector3<S> r_;
};

}  // namespace rbd
}  // namespace ct
