// ct_rbd against Orocos KDL on random states of two test robots (a 6-joint arm with oblique axes,
// prismatic and fixed links, and a branched tree): FK, Jacobians, RNEA (with external forces),
// CRBA and ABA agree to 1e-9.
#include <gtest/gtest.h>

#include <ct/rbd/rbd.h>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <random>

#include "../KdlOracle.h"
#include "../RbdTestUtils.h"

using namespace ct::rbd;

namespace {

struct Robot {
    explicit Robot(const std::string& file)
        : path(rbd_test::urdf(file)),
          model(RigidBodyModel<>::fromUrdfFile(path, BaseType::Fixed)),
          data(model),
          tree(kdl_oracle::treeFromUrdfFile(path)),
          kdlIndex(kdl_oracle::jointIndices(tree)) {}

    // Our joint vector in KDL's joint order.
    KDL::JntArray toKdl(const Eigen::VectorXd& x) const {
        KDL::JntArray out(tree.getNrOfJoints());
        for (int j = 0; j < model.nJoints(); ++j)
            out(kdlIndex.at(model.jointNames()[j])) = x(j);
        return out;
    }
    Eigen::VectorXd fromKdl(const KDL::JntArray& x) const {
        Eigen::VectorXd out(model.nJoints());
        for (int j = 0; j < model.nJoints(); ++j)
            out(j) = x(kdlIndex.at(model.jointNames()[j]));
        return out;
    }
    Eigen::VectorXd kdlRnea(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a, const KDL::Vector& g,
                            const KDL::WrenchMap& fext = KDL::WrenchMap()) const {
        KDL::TreeIdSolver_RNE solver(tree, g);
        KDL::JntArray tau(tree.getNrOfJoints());
        EXPECT_GE(solver.CartToJnt(toKdl(q), toKdl(v), toKdl(a), fext, tau), 0);
        return fromKdl(tau);
    }
    // M by columns of KDL's inverse dynamics without gravity: M e_j = RNEA(q, 0, e_j).
    Eigen::MatrixXd kdlMassMatrix(const Eigen::VectorXd& q) const {
        const int n = model.nJoints();
        Eigen::MatrixXd M(n, n);
        for (int j = 0; j < n; ++j)
            M.col(j) = kdlRnea(q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(n, j),
                               KDL::Vector::Zero());
        return M;
    }

    std::string path;
    RigidBodyModel<> model;
    RigidBodyData<> data;
    KDL::Tree tree;
    std::map<std::string, unsigned> kdlIndex;
};

Eigen::VectorXd randomVector(int n, std::mt19937& rng, double scale) {
    std::uniform_real_distribution<double> d(-scale, scale);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i)
        v(i) = d(rng);
    return v;
}

const KDL::Vector kGravity(0, 0, -9.81);

class KdlOracle : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(KdlOracle, FramePosesMatch) {
    Robot r(GetParam());
    KDL::TreeFkSolverPos_recursive fk(r.tree);
    std::mt19937 rng(1);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = randomVector(r.model.nJoints(), rng, 2.0);
        forwardKinematics(r.model, r.data, q);
        for (const auto& name : r.model.frameNames()) {
            KDL::Frame F;
            ASSERT_GE(fk.JntToCart(r.toKdl(q), F, name), 0) << name;
            const Isometry3<double> T = framePose(r.model, r.data, r.model.frameId(name));
            EXPECT_LT((T.linear() - kdl_oracle::toEigen(F.M)).norm(), 1e-12) << name;
            EXPECT_LT((T.translation() - kdl_oracle::toEigen(F.p)).norm(), 1e-12) << name;
        }
    }
}

TEST_P(KdlOracle, FrameJacobiansMatch) {
    Robot r(GetParam());
    std::mt19937 rng(2);
    for (const auto& name : r.model.frameNames()) {
        if (name == r.model.bodyNames()[0])
            continue;
        KDL::Chain chain;
        ASSERT_TRUE(r.tree.getChain(r.model.bodyNames()[0], name, chain));
        KDL::ChainJntToJacSolver solver(chain);
        // The chain's joints in order, mapped to our joint indices.
        std::vector<int> ours;
        for (const auto& seg : chain.segments)
            if (seg.getJoint().getType() != KDL::Joint::Fixed)
                ours.push_back(r.model.jointId(seg.getJoint().getName()));
        for (int trial = 0; trial < 5; ++trial) {
            const Eigen::VectorXd q = randomVector(r.model.nJoints(), rng, 2.0);
            KDL::JntArray qc(chain.getNrOfJoints());
            for (std::size_t k = 0; k < ours.size(); ++k)
                qc(k) = q(ours[k]);
            KDL::Jacobian Jk(chain.getNrOfJoints());
            ASSERT_GE(solver.JntToJac(qc, Jk), 0);
            const Eigen::MatrixXd J = frameJacobian(r.model, r.data, q, r.model.frameId(name));
            Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, r.model.nJoints());
            for (std::size_t k = 0; k < ours.size(); ++k) {
                // KDL stacks (v, w); ct_rbd stacks (w, v).
                expected.col(ours[k]).head<3>() = Jk.data.col(k).tail<3>();
                expected.col(ours[k]).tail<3>() = Jk.data.col(k).head<3>();
            }
            EXPECT_LT((J - expected).norm(), 1e-12) << name;
        }
    }
}

TEST_P(KdlOracle, InverseDynamicsMatches) {
    Robot r(GetParam());
    std::mt19937 rng(3);
    const int n = r.model.nJoints();
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = randomVector(n, rng, 2.0), v = randomVector(n, rng, 3.0),
                              a = randomVector(n, rng, 5.0);
        const Eigen::VectorXd expected = r.kdlRnea(q, v, a, kGravity);
        EXPECT_LT((rnea(r.model, r.data, q, v, a) - expected).norm(), 1e-9);
        // h and g are RNEA with parts left out.
        EXPECT_LT((nonLinearEffects(r.model, r.data, q, v) -
                   r.kdlRnea(q, v, Eigen::VectorXd::Zero(n), kGravity))
                      .norm(),
                  1e-9);
        EXPECT_LT((computeGravityTerms(r.model, r.data, q) -
                   r.kdlRnea(q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), kGravity))
                      .norm(),
                  1e-9);
    }
}

TEST_P(KdlOracle, ExternalForcesMatch) {
    Robot r(GetParam());
    std::mt19937 rng(4);
    const int n = r.model.nJoints();
    const std::string tip = r.model.frameNames().back();
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::VectorXd q = randomVector(n, rng, 2.0), v = randomVector(n, rng, 3.0),
                              a = randomVector(n, rng, 5.0);
        const Eigen::Vector3d force = randomVector(3, rng, 20.0),
                              torque = randomVector(3, rng, 5.0);
        forwardKinematics(r.model, r.data, q);
        const Isometry3<double> T = framePose(r.model, r.data, r.model.frameId(tip));
        r.data.clearExternalForces();
        addExternalForce(r.model, r.data, r.model.frameId(tip), Eigen::Vector3d(force),
                         Eigen::Vector3d(torque));
        // KDL takes the wrench in the segment's frame, about its origin.
        const Eigen::Vector3d fl = T.linear().transpose() * force,
                              tl = T.linear().transpose() * torque;
        KDL::WrenchMap fext;
        fext[tip] = KDL::Wrench(KDL::Vector(fl(0), fl(1), fl(2)), KDL::Vector(tl(0), tl(1), tl(2)));
        const Eigen::VectorXd expected = r.kdlRnea(q, v, a, kGravity, fext);
        EXPECT_LT((rnea(r.model, r.data, q, v, a) - expected).norm(), 1e-9);
        // ABA with the same forces inverts it.
        const Eigen::VectorXd qdd = aba(r.model, r.data, q, v, expected);
        EXPECT_LT((qdd - a).norm(), 1e-8);
        r.data.clearExternalForces();
    }
}

TEST_P(KdlOracle, MassMatrixMatches) {
    Robot r(GetParam());
    std::mt19937 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = randomVector(r.model.nJoints(), rng, 2.0);
        const Eigen::MatrixXd M = crba(r.model, r.data, q);
        EXPECT_LT((M - r.kdlMassMatrix(q)).norm(), 1e-9);
        EXPECT_LT((M - M.transpose()).norm(), 1e-15);
    }
}

TEST_P(KdlOracle, ForwardDynamicsMatches) {
    Robot r(GetParam());
    std::mt19937 rng(6);
    const int n = r.model.nJoints();
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = randomVector(n, rng, 2.0), v = randomVector(n, rng, 3.0),
                              tau = randomVector(n, rng, 20.0);
        const Eigen::VectorXd h = r.kdlRnea(q, v, Eigen::VectorXd::Zero(n), kGravity);
        const Eigen::VectorXd expected = r.kdlMassMatrix(q).ldlt().solve(tau - h);
        EXPECT_LT((aba(r.model, r.data, q, v, tau) - expected).norm(), 1e-9);
    }
}

TEST(KdlOracleChain, ForwardDynamicsMatchesKdlsOwnSolver) {
    Robot r("arm6.urdf");
    KDL::Chain chain;
    ASSERT_TRUE(r.tree.getChain("base_link", "ee", chain));
    // Never destroyed: Debian's KDL allocates the solver's Eigen members inside the library,
    // and under AddressSanitizer this file's Eigen frees with a different (aligned) allocator.
    // A static pointer keeps it reachable, so LeakSanitizer does not count it either.
    static KDL::ChainFdSolver_RNE* const fdSolver = new KDL::ChainFdSolver_RNE(chain, kGravity);
    KDL::ChainFdSolver_RNE& fd = *fdSolver;
    std::mt19937 rng(7);
    const int n = r.model.nJoints();
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::VectorXd q = randomVector(n, rng, 2.0), v = randomVector(n, rng, 3.0),
                              tau = randomVector(n, rng, 20.0);
        KDL::JntArray qdd(n);
        const KDL::Wrenches fext(chain.getNrOfSegments(), KDL::Wrench::Zero());
        ASSERT_GE(fd.CartToJnt(r.toKdl(q), r.toKdl(v), r.toKdl(tau), fext, qdd), 0);
        EXPECT_LT((aba(r.model, r.data, q, v, tau) - r.fromKdl(qdd)).norm(), 1e-9);
    }
}

// The test robots and ct_models' fixed-base-capable robots (HyQ and the slung load on a fixed
// base here; their floating bases are checked in FloatingBaseTest).
INSTANTIATE_TEST_SUITE_P(Robots, KdlOracle,
                         ::testing::Values("arm6.urdf", "tree.urdf", "models/hya.urdf",
                                           "models/hyq.urdf", "models/inverted_pendulum.urdf",
                                           "models/quadrotor_with_load.urdf"));
