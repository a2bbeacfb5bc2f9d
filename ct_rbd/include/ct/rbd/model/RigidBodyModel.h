#pragma once

#include <limits>
#include <string>
#include <vector>

#include "../spatial/SpatialInertia.h"
#include "../spatial/SpatialTransform.h"
#include "InstantiatedScalars.h"

namespace ct {
namespace rbd {

//! Fixed: the root link is bolted to the world. Floating: the root link moves freely (6 DoF).
enum class BaseType { Fixed, Floating };
//! The moving joints ct_rbd supports; URDF "continuous" is a revolute joint without limits.
enum class JointType { Revolute, Prismatic };

//! Position, velocity and effort limits of one joint (infinite when the URDF gives none).
template <typename S>
struct JointLimits {
    S lower = S(-std::numeric_limits<double>::infinity());
    S upper = S(std::numeric_limits<double>::infinity());
    S velocity = S(std::numeric_limits<double>::infinity());
    S effort = S(std::numeric_limits<double>::infinity());
};

/**
 * @brief An immutable kinematic tree of rigid bodies: the model half of the model/data split.
 *
 * Body 0 is the root (base) link; body i >= 1 hangs from body parent(i) through joint i - 1 with
 * motion subspace S_i, so joint vectors q, v, a, tau have nJoints() entries in body order. Links
 * attached by fixed joints are merged into their parent body (their inertia is added) and stay
 * available as frames. Body i's coordinates move with it: X_up(i) = X_J(q_i) X_tree(i).
 * Usage: `auto model = RigidBodyModel<>::fromUrdfFile("arm.urdf", BaseType::Fixed);`
 */
template <typename S = double>
class RigidBodyModel {
public:
    //! A tree with only the root link; add bodies and frames to it.
    RigidBodyModel(BaseType base, const std::string& rootLinkName,
                   const SpatialInertia<S>& rootInertia = SpatialInertia<S>());

    //! Parses a URDF file (urdfdom). Throws ct::Error naming the file, link or joint at fault.
    static RigidBodyModel fromUrdfFile(const std::string& path, BaseType base);
    //! Parses URDF XML text. Throws ct::Error naming the link or joint at fault.
    static RigidBodyModel fromUrdfString(const std::string& xml, BaseType base);

    /**
     * Adds a body moved by a revolute or prismatic joint about `axis` (a unit vector in the joint
     * frame). `placement` is the joint frame's transform from the parent body at q = 0 (the URDF
     * joint origin). Returns the new body's index; the link also becomes a frame.
     */
    int addBody(int parent, const std::string& jointName, JointType type, const Vector3<S>& axis,
                const SpatialTransform<S>& placement, const std::string& linkName,
                const SpatialInertia<S>& inertia, const JointLimits<S>& limits = JointLimits<S>());
    //! Adds a named frame rigidly attached to `body`; `placement` is its transform from the body.
    int addFrame(const std::string& name, int body, const SpatialTransform<S>& placement);
    //! Rigidly adds an inertia (given in the body's frame) to a body: a merged fixed link.
    void addInertia(int body, const SpatialInertia<S>& inertiaInBody);

    BaseType baseType() const { return baseType_; }
    bool floatingBase() const { return baseType_ == BaseType::Floating; }
    int nJoints() const { return int(parent_.size()) - 1; }
    int nBodies() const { return int(parent_.size()); }
    //! The size of a generalised velocity: nJoints(), plus 6 for a floating base's twist.
    int nv() const { return nJoints() + (floatingBase() ? 6 : 0); }
    const std::vector<std::string>& jointNames() const { return jointNames_; }
    const std::vector<std::string>& bodyNames() const { return bodyNames_; }
    const std::vector<std::string>& frameNames() const { return frameNames_; }
    bool hasFrame(const std::string& name) const;
    //! The frame's index; throws ct::Error listing the known frames when there is none.
    int frameId(const std::string& name) const;
    //! The joint's index in q; throws ct::Error when there is none.
    int jointId(const std::string& name) const;
    //! The mass of every link, the root included.
    S totalMass() const;

    //! Gravity in world coordinates, (0, 0, -9.81) unless set.
    const Vector3<S>& gravity() const { return gravity_; }
    void setGravity(const Vector3<S>& g) { gravity_ = g; }

    int parent(int body) const { return parent_[body]; }
    JointType jointType(int body) const { return jointType_[body]; }
    const Vector3<S>& jointAxis(int body) const { return axis_[body]; }
    const MotionVector<S>& motionSubspace(int body) const { return subspace_[body]; }
    const SpatialTransform<S>& jointPlacement(int body) const { return placement_[body]; }
    const SpatialInertia<S>& inertia(int body) const { return inertia_[body]; }
    const Matrix6<S>& inertiaMatrix(int body) const { return inertiaMatrix_[body]; }
    //! X_J(q) of body's joint: the transform from the joint frame into the moved body frame.
    SpatialTransform<S> jointTransform(int body, const S& q) const;

    int frameBody(int frame) const { return frameBody_[frame]; }
    const SpatialTransform<S>& framePlacement(int frame) const { return framePlacement_[frame]; }

    const std::vector<JointLimits<S>>& jointLimits() const { return limits_; }
    VectorX<S> jointLowerLimits() const { return limitsVector(&JointLimits<S>::lower); }
    VectorX<S> jointUpperLimits() const { return limitsVector(&JointLimits<S>::upper); }
    VectorX<S> jointVelocityLimits() const { return limitsVector(&JointLimits<S>::velocity); }
    VectorX<S> jointEffortLimits() const { return limitsVector(&JointLimits<S>::effort); }

    //! The same model in another scalar (AD, codegen tracing).
    template <typename T>
    RigidBodyModel<T> cast() const;

private:
    template <typename>
    friend class RigidBodyModel;
    void checkBody(int body, const char* where) const;
    VectorX<S> limitsVector(S JointLimits<S>::*field) const;

    BaseType baseType_;
    Vector3<S> gravity_;
    // Per body (index 0 = root, whose joint entries are unused).
    std::vector<int> parent_;
    std::vector<JointType> jointType_;
    std::vector<int> axisIndex_;  // 0, 1, 2 for a unit x, y, z axis; -1 otherwise
    std::vector<Vector3<S>> axis_;
    std::vector<MotionVector<S>> subspace_;
    std::vector<SpatialTransform<S>> placement_;
    std::vector<SpatialInertia<S>> inertia_;
    std::vector<Matrix6<S>> inertiaMatrix_;
    std::vector<std::string> bodyNames_;
    // Per joint (index = body - 1).
    std::vector<std::string> jointNames_;
    std::vector<JointLimits<S>> limits_;
    // Per frame.
    std::vector<std::string> frameNames_;
    std::vector<int> frameBody_;
    std::vector<SpatialTransform<S>> framePlacement_;
};

namespace detail {
//! Builds a double model from URDF text; `source` names the file in messages.
RigidBodyModel<double> parseUrdf(const std::string& xml, BaseType base, const std::string& source);
//! Reads a whole file; throws ct::Error when it cannot.
std::string readTextFile(const std::string& path, const char* where);
}  // namespace detail

}  // namespace rbd
}  // namespace ct

#include "RigidBodyModel-impl.h"

// The instances compiled in libct_rbd (InstantiatedScalars.h).
#define CT_RBD_MODEL_INSTANCES(T, S) T class RigidBodyModel<S>;
namespace ct {
namespace rbd {
CT_RBD_FOR_EACH_SCALAR(CT_RBD_MODEL_INSTANCES, extern template)
}  // namespace rbd
}  // namespace ct
