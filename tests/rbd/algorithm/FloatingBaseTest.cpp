// Floating-base dynamics: ABA undoes RNEA, M from CRBA equals RNEA's columns and agrees with a
// fixed-base model on six virtual joints (checked against KDL elsewhere), a free body falls at g,
// and passive motion without gravity conserves energy and spatial momentum.
#include <gtest/gtest.h>

#include "../RbdTestUtils.h"

using namespace ct::rbd;
using rbd_test::randomPose;
using rbd_test::randomVector;

namespace {

class FloatingBase : public ::testing::TestWithParam<const char*> {
protected:
    FloatingBase()
        : model(RigidBodyModel<>::fromUrdfFile(rbd_test::urdf(GetParam()), BaseType::Floating)),
          data(model),
          n(model.nJoints()) {}
    RigidBodyModel<> model;
    RigidBodyData<> data;
    int n;
};

// The same robot on a fixed base with joints x, y, z (prismatic) and Euler X, Y, Z (revolute):
// the base pose is (p, Rx(a) Ry(b) Rz(c)) for q_virtual = (p, a, b, c).
RigidBodyModel<> withVirtualJoints(const RigidBodyModel<>& floating) {
    RigidBodyModel<> m(BaseType::Fixed, "world");
    int parent = 0;
    const char* names[] = {"px", "py", "pz", "rx", "ry", "rz"};
    for (int k = 0; k < 6; ++k) {
        const bool last = k == 5;
        parent = m.addBody(parent, names[k], k < 3 ? JointType::Prismatic : JointType::Revolute,
                           Vector3<double>::Unit(k % 3), SpatialTransform<double>(),
                           last ? floating.bodyNames()[0] : std::string("virtual_") + names[k],
                           last ? floating.inertia(0) : SpatialInertia<double>());
    }
    // Floating body b is body b + 6 here.
    for (int i = 1; i < floating.nBodies(); ++i)
        m.addBody(floating.parent(i) + 6, floating.jointNames()[i - 1], floating.jointType(i),
                  floating.jointAxis(i), floating.jointPlacement(i), floating.bodyNames()[i],
                  floating.inertia(i));
    for (std::size_t f = 0; f < floating.frameNames().size(); ++f)
        if (!m.hasFrame(floating.frameNames()[f]))
            m.addFrame(floating.frameNames()[f], floating.frameBody(int(f)) + 6,
                       floating.framePlacement(int(f)));
    return m;
}

// Twist (w_B, v_B) = G (p', e') for the virtual coordinates.
Eigen::Matrix<double, 6, 6> virtualToTwist(const Eigen::Vector3d& euler) {
    Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
    G.topRightCorner<3, 3>() = bodyRatesFromEulerRatesXYZ(Vector3<double>(euler));
    G.bottomLeftCorner<3, 3>() = rotationFromEulerXYZ(Vector3<double>(euler)).transpose();
    return G;
}

}  // namespace

TEST_P(FloatingBase, AbaUndoesRnea) {
    std::mt19937 rng(21);
    for (int trial = 0; trial < 30; ++trial) {
        const Isometry3<double> pose = randomPose(rng);
        const Vector6<double> twist = randomVector(6, rng, 2.0), acc = randomVector(6, rng, 5.0);
        const Eigen::VectorXd q = randomVector(n, rng, 2.0), v = randomVector(n, rng, 3.0),
                              a = randomVector(n, rng, 5.0);
        const Eigen::VectorXd gen = rnea(model, data, pose, twist, acc, q, v, a);
        ASSERT_EQ(gen.size(), 6 + n);
        const Eigen::VectorXd out =
            aba(model, data, pose, twist, q, v, Eigen::VectorXd(gen.tail(n)),
                Vector6<double>(gen.head<6>()));
        EXPECT_LT((out.head<6>() - acc).norm(), 1e-9 * (1 + acc.norm()));
        EXPECT_LT((out.tail(n) - a).norm(), 1e-9 * (1 + a.norm()));
    }
}

TEST_P(FloatingBase, CrbaEqualsRneaColumns) {
    std::mt19937 rng(22);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (int trial = 0; trial < 10; ++trial) {
        const Isometry3<double> pose = randomPose(rng);
        const Eigen::VectorXd q = randomVector(n, rng, 2.0);
        const Eigen::MatrixXd M = crba(model, data, q);
        ASSERT_EQ(M.rows(), 6 + n);
        const Eigen::VectorXd g = computeGravityTerms(model, data, pose, q);
        for (int j = 0; j < 6 + n; ++j) {
            const Eigen::VectorXd e = Eigen::VectorXd::Unit(6 + n, j);
            const Eigen::VectorXd col =
                rnea(model, data, pose, Vector6<double>::Zero(), Vector6<double>(e.head<6>()), q,
                     zero, Eigen::VectorXd(e.tail(n))) -
                g;
            EXPECT_LT((M.col(j) - col).norm(), 1e-11) << "column " << j;
        }
        EXPECT_LT((M - M.transpose()).norm(), 1e-14);
        // The linear block is the total mass.
        EXPECT_LT((M.block<3, 3>(3, 3) - model.totalMass() * Eigen::Matrix3d::Identity()).norm(),
                  1e-12);
    }
}

TEST_P(FloatingBase, AgreesWithSixVirtualJoints) {
    const RigidBodyModel<> fixed = withVirtualJoints(model);
    RigidBodyData<> fixedData(fixed);
    ASSERT_EQ(fixed.nJoints(), 6 + n);
    std::mt19937 rng(23);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::VectorXd qv = randomVector(6 + n, rng, 1.2);
        const Eigen::Vector3d euler = qv.segment<3>(3);
        Isometry3<double> pose = Isometry3<double>::Identity();
        pose.linear() = rotationFromEulerXYZ(Vector3<double>(euler));
        pose.translation() = qv.head<3>();
        const Eigen::VectorXd q = qv.tail(n);
        Eigen::MatrixXd G = Eigen::MatrixXd::Identity(6 + n, 6 + n);
        G.topLeftCorner<6, 6>() = virtualToTwist(euler);
        // Kinetic energy and gravity's power are the same in both coordinates.
        const Eigen::MatrixXd Mf = crba(model, data, q);
        const Eigen::MatrixXd Mv = crba(fixed, fixedData, qv);
        EXPECT_LT((Mv - G.transpose() * Mf * G).norm(), 1e-10);
        const Eigen::VectorXd gf = computeGravityTerms(model, data, pose, q);
        const Eigen::VectorXd gv = computeGravityTerms(fixed, fixedData, qv);
        EXPECT_LT((gv - G.transpose() * gf).norm(), 1e-10);
        // Frame Jacobians: J_virtual = J_floating G, and the poses agree.
        for (const auto& name : model.frameNames()) {
            const Eigen::MatrixXd Jf = frameJacobian(model, data, pose, q, model.frameId(name));
            const Eigen::MatrixXd Jv = frameJacobian(fixed, fixedData, qv, fixed.frameId(name));
            EXPECT_LT((Jv - Jf * G).norm(), 1e-11) << name;
            EXPECT_LT((framePose(model, data, model.frameId(name)).matrix() -
                       framePose(fixed, fixedData, fixed.frameId(name)).matrix())
                          .norm(),
                      1e-12)
                << name;
        }
    }
}

TEST_P(FloatingBase, AFreeBodyFallsAtG) {
    std::mt19937 rng(24);
    for (int trial = 0; trial < 10; ++trial) {
        const Isometry3<double> pose = randomPose(rng);
        const Eigen::VectorXd q = randomVector(n, rng, 2.0), zero = Eigen::VectorXd::Zero(n);
        // Falling at g needs no wrench on the base and no joint torque to hold the shape.
        Vector6<double> fall = Vector6<double>::Zero();
        fall.tail<3>() = pose.linear().transpose() * model.gravity();
        EXPECT_LT(rnea(model, data, pose, Vector6<double>::Zero(), fall, q, zero, zero).norm(),
                  1e-10);
        // Held still instead, the base needs the weight as a wrench: force -m R^T g.
        const Eigen::VectorXd held = computeGravityTerms(model, data, pose, q);
        EXPECT_LT((held.segment<3>(3) + model.totalMass() * fall.tail<3>()).norm(), 1e-10);
        const Eigen::VectorXd acc = aba(model, data, pose, Vector6<double>::Zero(), q, zero, zero);
        EXPECT_LT(acc.head<3>().norm(), 1e-10);
        EXPECT_LT((acc.segment<3>(3) - pose.linear().transpose() * model.gravity()).norm(), 1e-10);
        EXPECT_LT(acc.tail(n).norm(), 1e-10);
    }
}

// No gravity, no torques: kinetic energy and the spatial momentum in world coordinates stay
// constant along an accurate integration (RK4 on R, p, twist, q, v).
TEST_P(FloatingBase, PassiveMotionConservesEnergyAndMomentum) {
    model.setGravity(Vector3<double>::Zero());
    std::mt19937 rng(25);
    struct State {
        Eigen::Matrix3d R;
        Eigen::Vector3d p;
        Vector6<double> twist;
        Eigen::VectorXd q, v;
    };
    struct Deriv {
        Eigen::Matrix3d dR;
        Eigen::Vector3d dp;
        Vector6<double> dtwist;
        Eigen::VectorXd dq, dv;
    };
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const auto poseOf = [](const State& s) {
        Isometry3<double> T = Isometry3<double>::Identity();
        T.linear() = s.R;
        T.translation() = s.p;
        return T;
    };
    const auto f = [&](const State& s) {
        const Eigen::VectorXd acc = aba(model, data, poseOf(s), s.twist, s.q, s.v, zero);
        return Deriv{s.R * skew(Vector3<double>(s.twist.head<3>())), s.R * s.twist.tail<3>(),
                     acc.head<6>(), s.v, acc.tail(n)};
    };
    const auto step = [&](const State& s, const Deriv& d, double h) {
        return State{s.R + h * d.dR, s.p + h * d.dp, s.twist + h * d.dtwist, s.q + h * d.dq,
                     s.v + h * d.dv};
    };
    const auto invariants = [&](const State& s) {
        Eigen::VectorXd nu(6 + n);
        nu << s.twist, s.v;
        const double T = 0.5 * nu.dot(crba(model, data, s.q) * nu);
        forwardKinematics(model, data, poseOf(s), s.twist, s.q, s.v);
        Vector6<double> h = Vector6<double>::Zero();
        for (int i = 0; i < model.nBodies(); ++i)
            h += data.X0[i].applyTransposeForce(
                ForceVector<double>(model.inertiaMatrix(i) * data.v[i]));
        Eigen::Matrix<double, 7, 1> out;
        out << T, h;
        return out;
    };
    State s{rotationFromEulerXYZ(Vector3<double>(0.3, -0.2, 0.5)), Eigen::Vector3d(0.1, 0.2, 0.3),
            randomVector(6, rng, 1.0), randomVector(n, rng, 1.0), randomVector(n, rng, 1.0)};
    const Eigen::Matrix<double, 7, 1> start = invariants(s);
    const double dt = 1e-3;
    for (int k = 0; k < 1000; ++k) {
        const Deriv k1 = f(s), k2 = f(step(s, k1, dt / 2)), k3 = f(step(s, k2, dt / 2)),
                    k4 = f(step(s, k3, dt));
        s = State{s.R + dt / 6 * (k1.dR + 2 * k2.dR + 2 * k3.dR + k4.dR),
                  s.p + dt / 6 * (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp),
                  s.twist + dt / 6 * (k1.dtwist + 2 * k2.dtwist + 2 * k3.dtwist + k4.dtwist),
                  s.q + dt / 6 * (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq),
                  s.v + dt / 6 * (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv)};
    }
    const Eigen::Matrix<double, 7, 1> end = invariants(s);
    EXPECT_NEAR(end(0), start(0), 1e-7 * start(0));
    EXPECT_LT((end.tail<6>() - start.tail<6>()).norm(), 1e-7 * (1 + start.tail<6>().norm()));
    // And the motion was not trivial: the base turned.
    EXPECT_GT((s.R - rotationFromEulerXYZ(Vector3<double>(0.3, -0.2, 0.5))).norm(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Robots, FloatingBase,
                         ::testing::Values("arm6.urdf", "tree.urdf", "models/hyq.urdf",
                                           "models/quadrotor_with_load.urdf"));
