#pragma once

#include "SpatialTypes.h"

namespace ct {
namespace rbd {

/**
 * @brief The inertia of a rigid body: mass m, centre of mass c and rotational inertia I_c about c,
 * all in the body's frame.
 *
 * As a 6 x 6 matrix about the frame origin: [I_c + m S(c) S(c)^T, m S(c); m S(c)^T, m 1].
 * Usage: `SpatialInertia<double> I(2.0, Vector3<double>(0, 0, 0.1), Ic); f = I.matrix() * a;`
 */
template <typename S>
class SpatialInertia {
public:
    SpatialInertia() : mass_(0), com_(Vector3<S>::Zero()), inertiaAtCom_(Matrix3<S>::Zero()) {}
    SpatialInertia(const S& mass, const Vector3<S>& com, const Matrix3<S>& inertiaAtCom)
        : mass_(mass), com_(com), inertiaAtCom_(inertiaAtCom) {}

    const S& mass() const { return mass_; }
    const Vector3<S>& com() const { return com_; }
    const Matrix3<S>& inertiaAtCom() const { return inertiaAtCom_; }

    Matrix6<S> matrix() const {
        const Matrix3<S> C = skew(com_);
        Matrix6<S> I;
        I.template topLeftCorner<3, 3>() = inertiaAtCom_ + mass_ * C * C.transpose();
        I.template topRightCorner<3, 3>() = mass_ * C;
        I.template bottomLeftCorner<3, 3>() = mass_ * C.transpose();
        I.template bottomRightCorner<3, 3>() = mass_ * Matrix3<S>::Identity();
        return I;
    }

    //! The same body described in a frame whose pose in this frame is (R, p).
    SpatialInertia inFrame(const Matrix3<S>& R, const Vector3<S>& p) const {
        return SpatialInertia(mass_, Vector3<S>(R.transpose() * (com_ - p)),
                              Matrix3<S>(R.transpose() * inertiaAtCom_ * R));
    }

    //! The inertia of the two bodies rigidly joined (both in this frame).
    SpatialInertia operator+(const SpatialInertia& o) const {
        const S m = mass_ + o.mass_;
        if (!(m > S(0)))
            return SpatialInertia();
        const Vector3<S> c = (mass_ * com_ + o.mass_ * o.com_) / m;
        const Vector3<S> d1 = com_ - c, d2 = o.com_ - c;
        const Matrix3<S> Ic = inertiaAtCom_ + o.inertiaAtCom_ +
                              mass_ * skew(d1) * skew(d1).transpose() +
                              o.mass_ * skew(d2) * skew(d2).transpose();
        return SpatialInertia(m, c, Ic);
    }

    template <typename T>
    SpatialInertia<T> cast() const {
        return SpatialInertia<T>(T(mass_), com_.template cast<T>(),
                                 inertiaAtCom_.template cast<T>());
    }

private:
    S mass_;
    Vector3<S> com_;
    Matrix3<S> inertiaAtCom_;
};

}  // namespace rbd
}  // namespace ct
