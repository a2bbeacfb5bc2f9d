#pragma once

// The independent oracle of the rbd tests: Orocos KDL (Debian's liborocos-kdl-dev), fed from
// urdfdom's parse of the same file by the conversion below (the one kdl_parser performs). KDL's
// solvers share no code with ct_rbd.
#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>

namespace kdl_oracle {

inline KDL::Frame frameOf(const urdf::Pose& p) {
    double x, y, z, w;
    p.rotation.getQuaternion(x, y, z, w);
    return KDL::Frame(KDL::Rotation::Quaternion(x, y, z, w),
                      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

inline KDL::RigidBodyInertia inertiaOf(const urdf::Link& link) {
    if (!link.inertial)
        return KDL::RigidBodyInertia();
    const urdf::Inertial& in = *link.inertial;
    const KDL::Frame T = frameOf(in.origin);
    // Rotational inertia about the centre of mass in inertial-frame axes, then rotated into the
    // link frame.
    const KDL::RigidBodyInertia local(
        in.mass, KDL::Vector::Zero(),
        KDL::RotationalInertia(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz));
    return T * local;
}

inline KDL::Joint jointOf(const urdf::Joint& j) {
    const KDL::Frame F = frameOf(j.parent_to_joint_origin_transform);
    const KDL::Vector axis = F.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    switch (j.type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
            return KDL::Joint(j.name, F.p, axis, KDL::Joint::RotAxis);
        case urdf::Joint::PRISMATIC:
            return KDL::Joint(j.name, F.p, axis, KDL::Joint::TransAxis);
        default:
            return KDL::Joint(j.name, KDL::Joint::Fixed);
    }
}

inline void addChildren(KDL::Tree& tree, const urdf::Link& link) {
    for (const auto& child : link.child_links) {
        const urdf::Joint& j = *child->parent_joint;
        tree.addSegment(
            KDL::Segment(child->name, jointOf(j), frameOf(j.parent_to_joint_origin_transform),
                         inertiaOf(*child)),
            link.name);
        addChildren(tree, *child);
    }
}

inline KDL::Tree treeFromUrdfFile(const std::string& path) {
    const auto model = urdf::parseURDFFile(path);
    if (!model)
        throw std::runtime_error("kdl_oracle: cannot parse " + path);
    KDL::Tree tree(model->getRoot()->name);
    addChildren(tree, *model->getRoot());
    return tree;
}

//! KDL's joint index (q_nr) of each moving joint, by name.
inline std::map<std::string, unsigned> jointIndices(const KDL::Tree& tree) {
    std::map<std::string, unsigned> idx;
    for (const auto& seg : tree.getSegments()) {
        const KDL::Segment& s = GetTreeElementSegment(seg.second);
        if (s.getJoint().getType() != KDL::Joint::Fixed)
            idx[s.getJoint().getName()] = GetTreeElementQNr(seg.second);
    }
    return idx;
}

inline Eigen::Matrix3d toEigen(const KDL::Rotation& R) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = R(i, j);
    return m;
}

inline Eigen::Vector3d toEigen(const KDL::Vector& v) {
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}

}  // namespace kdl_oracle
