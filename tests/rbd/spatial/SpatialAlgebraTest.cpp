// Spatial algebra: transforms against their 6 x 6 matrices, composition and inverse, the duality
// of motion and force transforms, inertia as a matrix, Euler XYZ rates.
#include <gtest/gtest.h>

#include <random>

#include "../RbdTestUtils.h"

using namespace ct::rbd;
using rbd_test::randomVector;

namespace {
SpatialTransform<double> randomTransform(std::mt19937& rng) {
    return SpatialTransform<double>::fromPose(
        rotationFromEulerXYZ(Vector3<double>(randomVector(3, rng, 2.0))),
        Vector3<double>(randomVector(3, rng, 1.0)));
}
}  // namespace

TEST(SpatialAlgebra, TransformsMatchTheirMatrices) {
    std::mt19937 rng(31);
    for (int trial = 0; trial < 20; ++trial) {
        const SpatialTransform<double> X = randomTransform(rng), Y = randomTransform(rng);
        const Vector6<double> m = randomVector(6, rng, 1.0), f = randomVector(6, rng, 1.0);
        const Matrix6<double> Xm = X.matrix();
        EXPECT_LT((X.applyMotion(m) - Xm * m).norm(), 1e-14);
        // The force transform is X^-T.
        EXPECT_LT((X.applyForce(f) - Xm.inverse().transpose() * f).norm(), 1e-13);
        EXPECT_LT((X.applyTransposeForce(f) - Xm.transpose() * f).norm(), 1e-14);
        EXPECT_LT((X.applyInverseMotion(m) - Xm.inverse() * m).norm(), 1e-13);
        EXPECT_LT(((X * Y).matrix() - Xm * Y.matrix()).norm(), 1e-13);
        EXPECT_LT((X.inverse().matrix() - Xm.inverse()).norm(), 1e-13);
        // Power is invariant: (X f) . (X m) = f . m.
        EXPECT_NEAR(X.applyForce(f).dot(X.applyMotion(m)), f.dot(m), 1e-14);
    }
}

TEST(SpatialAlgebra, FromPoseReadsBackAsPose) {
    const Matrix3<double> R = rotationFromEulerXYZ(Vector3<double>(0.1, 0.2, 0.3));
    const Vector3<double> p(1, 2, 3);
    const Isometry3<double> T = SpatialTransform<double>::fromPose(R, p).pose();
    EXPECT_LT((T.linear() - R).norm(), 1e-15);
    EXPECT_LT((T.translation() - p).norm(), 1e-15);
}

TEST(SpatialAlgebra, CrossProductsAreTheDerivativeOfTransforms) {
    // crossMotion(v) m is the commutator matrix [w^ 0; v^ w^] times m; crossForce is -its
    // transpose.
    std::mt19937 rng(32);
    const Vector6<double> v = randomVector(6, rng, 1.0), m = randomVector(6, rng, 1.0),
                          f = randomVector(6, rng, 1.0);
    Matrix6<double> C = Matrix6<double>::Zero();
    C.topLeftCorner<3, 3>() = skew(Vector3<double>(v.head<3>()));
    C.bottomRightCorner<3, 3>() = skew(Vector3<double>(v.head<3>()));
    C.bottomLeftCorner<3, 3>() = skew(Vector3<double>(v.tail<3>()));
    EXPECT_LT((crossMotion(v, m) - C * m).norm(), 1e-15);
    EXPECT_LT((crossForce(v, f) + C.transpose() * f).norm(), 1e-15);
}

TEST(SpatialAlgebra, InertiaMatrixGivesMomentumAndEnergy) {
    // A point-like body of mass 2 at c with no rotational inertia: momentum m (v + w x c).
    const Vector3<double> c(0.1, -0.2, 0.3);
    const SpatialInertia<double> I(2.0, c, Matrix3<double>::Zero());
    Vector6<double> twist;
    twist << 0.4, 0.5, -0.6, 1.0, 2.0, 3.0;
    const Vector3<double> w = twist.head<3>(), vo = twist.tail<3>();
    const Vector3<double> vc = vo + w.cross(c);
    const Vector6<double> h = I.matrix() * twist;
    EXPECT_LT((h.tail<3>() - 2.0 * vc).norm(), 1e-14);
    EXPECT_LT((h.head<3>() - c.cross(2.0 * vc)).norm(), 1e-14);
    EXPECT_NEAR(0.5 * twist.dot(h), 0.5 * 2.0 * vc.squaredNorm(), 1e-14);
    // Expressed in another frame, then transformed back, the matrix is unchanged.
    const Matrix3<double> R = rotationFromEulerXYZ(Vector3<double>(0.3, 0.1, -0.4));
    const Vector3<double> p(0.5, 0.2, -0.1);
    const SpatialInertia<double> J(1.5, c,
                                   Matrix3<double>(Vector3<double>(0.1, 0.2, 0.3).asDiagonal()));
    const SpatialTransform<double> X = SpatialTransform<double>::fromPose(R, p);
    EXPECT_LT((X.transformInertiaToParent(J.inFrame(R, p).matrix()) - J.matrix()).norm(), 1e-14);
}

TEST(SpatialAlgebra, EulerRatesInvertTheBodyRateMap) {
    std::mt19937 rng(33);
    for (int trial = 0; trial < 20; ++trial) {
        const Vector3<double> e = randomVector(3, rng, 1.2), rates = randomVector(3, rng, 2.0);
        const Vector3<double> wB = bodyRatesFromEulerRatesXYZ(e) * rates;
        EXPECT_LT((eulerRatesFromBodyRatesXYZ(e, wB) - rates).norm(), 1e-13);
        // w_B is R^T R' by central differences.
        const double h = 1e-6;
        const Matrix3<double> R = rotationFromEulerXYZ(e);
        const Matrix3<double> dR = (rotationFromEulerXYZ(Vector3<double>(e + h * rates)) -
                                    rotationFromEulerXYZ(Vector3<double>(e - h * rates))) /
                                   (2 * h);
        const Matrix3<double> W = R.transpose() * dR;
        EXPECT_LT((Vector3<double>(W(2, 1), W(0, 2), W(1, 0)) - wB).norm(), 1e-8);
        // And the Euler angles read back.
        EXPECT_LT((eulerXYZFromRotation(R) - e).norm(), 1e-12);
    }
}

TEST(SpatialAlgebra, RodriguesMatchesAngleAxis) {
    const Vector3<double> axis = Vector3<double>(0.2, -0.5, 0.7).normalized();
    EXPECT_LT(
        (rotationAboutAxis(axis, 0.8) - Eigen::AngleAxisd(0.8, axis).toRotationMatrix()).norm(),
        1e-15);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.8, axis));
    EXPECT_LT((rotationFromQuaternion(q) - rotationAboutAxis(axis, 0.8)).norm(), 1e-15);
}
