// URDF -> RigidBodyModel<double> with urdfdom. Links on fixed joints are merged into their parent
// body; every link stays a frame. Errors name the link or joint at fault.
#include <console_bridge/console.h>

#include <ct/core/common/ReadFile.h>
#include <ct/rbd/algorithm/Crba.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cctype>
#include <cmath>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

namespace ct {
namespace rbd {
namespace detail {
namespace {

// Bounds that keep hostile input to a clear error: the dense mass matrix of a model with n
// joints takes 8 n^2 bytes, and urdfdom holds the whole document in memory.
constexpr std::size_t kMaxUrdfBytes = 32u << 20;
constexpr int kMaxUrdfLinks = 10000;
constexpr int kMaxUrdfJoints = 1000;

// console_bridge's output handler is one per process: parses in two threads at once would each
// restore the other's handler.
std::mutex& consoleBridgeMutex() {
    static std::mutex m;
    return m;
}

// Collects urdfdom's messages so that a parse error can quote them instead of printing them.
class CollectingHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
            messages += (messages.empty() ? "" : "; ") + text;
    }
    std::string messages;
};

class HandlerScope {
public:
    explicit HandlerScope(console_bridge::OutputHandler* h) { console_bridge::useOutputHandler(h); }
    ~HandlerScope() { console_bridge::restorePreviousOutputHandler(); }
};

SpatialTransform<double> transformOf(const urdf::Pose& pose) {
    double x, y, z, w;
    pose.rotation.getQuaternion(x, y, z, w);
    const Eigen::Quaterniond q(w, x, y, z);
    return SpatialTransform<double>::fromPose(
        q.normalized().toRotationMatrix(),
        Vector3<double>(pose.position.x, pose.position.y, pose.position.z));
}

// The link's inertia in the link frame; zero for a link without <inertial>.
SpatialInertia<double> inertiaOf(const urdf::Link& link, const std::string& source) {
    if (!link.inertial)
        return SpatialInertia<double>();
    const urdf::Inertial& in = *link.inertial;
    const auto fail = [&](const std::string& what) {
        throw ct::Error(source + ": link '" + link.name + "' " + what);
    };
    if (!std::isfinite(in.mass) || !(in.mass > 0.0)) {
        std::ostringstream os;
        os << "has mass " << in.mass << "; masses must be positive (leave out <inertial> for a "
           << "massless frame)";
        fail(os.str());
    }
    Matrix3<double> I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite())
        fail("has a non-finite inertia");
    const Eigen::SelfAdjointEigenSolver<Matrix3<double>> eig(I);
    if (!(eig.eigenvalues().minCoeff() > 0.0)) {
        std::ostringstream os;
        os << "has an inertia tensor that is not positive definite (eigenvalues "
           << eig.eigenvalues().transpose() << ")";
        fail(os.str());
    }
    const SpatialTransform<double> X = transformOf(in.origin);
    const Matrix3<double> R = X.E().transpose();
    return SpatialInertia<double>(in.mass, X.r(), R * I * R.transpose());
}

class Builder {
public:
    Builder(RigidBodyModel<double>& model, const std::string& source)
        : model_(model), source_(source) {}

    // Adds the links below `root` (body 0) depth-first, children in the order urdfdom lists
    // them: the body numbering of a recursive walk, with an explicit stack so that a long chain
    // cannot overflow the call stack.
    void addTree(const urdf::Link& root) {
        struct Pending {
            const urdf::Link* link;
            int body;
            SpatialTransform<double> fromBody;  // body -> link
            std::size_t next;                   // the next child joint to visit
        };
        std::vector<Pending> stack{{&root, 0, SpatialTransform<double>(), 0}};
        reached_.insert(&root);
        while (!stack.empty()) {
            Pending& top = stack.back();
            if (top.next == top.link->child_joints.size()) {
                stack.pop_back();
                continue;
            }
            const urdf::Joint& joint = *top.link->child_joints[top.next++];
            const auto child = findChild(*top.link, joint.child_link_name);
            if (!reached_.insert(child.get()).second)
                throw ct::Error(source_ + ": link '" + child->name +
                                "' is reached twice, through " + "joint '" + joint.name +
                                "' (a cycle of joints)");
            const SpatialTransform<double> placement =
                transformOf(joint.parent_to_joint_origin_transform) * top.fromBody;
            const int body = top.body;
            const int childBody = addJoint(joint, *child, body, placement);
            // `top` may dangle after the push.
            if (childBody == body)
                stack.push_back({child.get(), body, placement, 0});
            else
                stack.push_back({child.get(), childBody, SpatialTransform<double>(), 0});
        }
    }
    int visitedLinks() const { return static_cast<int>(reached_.size()); }

private:
    // Adds `child` on `joint` below `body`; returns the body that carries the child (`body` for a
    // fixed joint, the new body otherwise).
    int addJoint(const urdf::Joint& joint, const urdf::Link& child, int body,
                 const SpatialTransform<double>& placement) {
        const SpatialInertia<double> inertia = inertiaOf(child, source_);
        if (joint.mimic)
            throw ct::Error(source_ + ": joint '" + joint.name + "' mimics joint '" +
                            joint.mimic->joint_name +
                            "'; ct_rbd does not model <mimic> joints (remove the tag to make it "
                            "an independent joint, or make the joint fixed)");
        switch (joint.type) {
            case urdf::Joint::FIXED:
                model_.addFrame(child.name, body, placement);
                model_.addInertia(body, inertia.inFrame(placement.inverse().pose().linear(),
                                                        placement.inverse().pose().translation()));
                return body;
            case urdf::Joint::REVOLUTE:
            case urdf::Joint::CONTINUOUS:
            case urdf::Joint::PRISMATIC: {
                const Vector3<double> axis(joint.axis.x, joint.axis.y, joint.axis.z);
                if (!axis.allFinite() || !(axis.norm() > 1e-12))
                    throw ct::Error(source_ + ": joint '" + joint.name + "' has a zero axis");
                JointLimits<double> limits;
                if (joint.limits) {
                    if (joint.type != urdf::Joint::CONTINUOUS) {
                        limits.lower = joint.limits->lower;
                        limits.upper = joint.limits->upper;
                    }
                    if (joint.limits->velocity > 0)
                        limits.velocity = joint.limits->velocity;
                    if (joint.limits->effort > 0)
                        limits.effort = joint.limits->effort;
                }
                if (limits.lower > limits.upper) {
                    std::ostringstream os;
                    os << source_ << ": joint '" << joint.name << "' has lower limit "
                       << limits.lower << " above its upper limit " << limits.upper;
                    throw ct::Error(os.str());
                }
                if (model_.nJoints() >= kMaxUrdfJoints)
                    throw ct::Error(source_ + " has more than " + std::to_string(kMaxUrdfJoints) +
                                    " moving joints, more than ct_rbd reads");
                const JointType type = joint.type == urdf::Joint::PRISMATIC ? JointType::Prismatic
                                                                            : JointType::Revolute;
                return model_.addBody(body, joint.name, type, axis.normalized(), placement,
                                      child.name, inertia, limits);
            }
            default:
                throw ct::Error(source_ + ": joint '" + joint.name + "' has type " +
                                typeName(joint.type) +
                                "; ct_rbd supports revolute, continuous, prismatic and fixed "
                                "joints (a floating base is chosen with BaseType::Floating)");
        }
    }

    static std::string typeName(int type) {
        switch (type) {
            case urdf::Joint::FLOATING:
                return "floating";
            case urdf::Joint::PLANAR:
                return "planar";
            default:
                return "unknown";
        }
    }
    urdf::LinkConstSharedPtr findChild(const urdf::Link& link, const std::string& name) const {
        for (const auto& c : link.child_links)
            if (c->name == name)
                return c;
        throw ct::Error(source_ + ": link '" + name + "' is missing");
    }

    RigidBodyModel<double>& model_;
    const std::string& source_;
    std::set<const urdf::Link*> reached_;
};

// Counts `<link` elements, so that a document with a million links is refused before urdfdom
// builds it (an over-count from a comment only makes the bound a little stricter).
int countLinkTags(const std::string& xml) {
    int n = 0;
    for (std::size_t at = xml.find("<link"); at != std::string::npos;
         at = xml.find("<link", at + 5))
        if (at + 5 < xml.size() && (std::isspace(static_cast<unsigned char>(xml[at + 5])) ||
                                    xml[at + 5] == '>' || xml[at + 5] == '/'))
            ++n;
    return n;
}

// Every joint needs some inertia to move (ABA divides by it): M(q = 0) must be positive definite.
void checkInertiaReachesEveryJoint(const RigidBodyModel<double>& model, const std::string& source) {
    if (model.nv() == 0)
        return;
    RigidBodyData<double> data(model);
    const MatrixX<double>& M =
        crba(model, data, VectorX<double>(VectorX<double>::Zero(model.nJoints())));
    const int offset = model.floatingBase() ? 6 : 0;
    if (model.floatingBase() &&
        Eigen::LLT<Matrix6<double>>(M.topLeftCorner<6, 6>()).info() != Eigen::Success)
        throw ct::Error(source + ": the floating base link '" + model.bodyNames()[0] +
                        "' and the links it carries have no mass or a singular inertia");
    for (int j = 0; j < model.nJoints(); ++j)
        if (!(M(offset + j, offset + j) > 1e-12))
            throw ct::Error(source + ": joint '" + model.jointNames()[j] + "' moves link '" +
                            model.bodyNames()[j + 1] +
                            "', but neither it nor the links below it have inertia about the axis");
    if (Eigen::LLT<MatrixX<double>>(M).info() != Eigen::Success)
        throw ct::Error(source + ": the mass matrix at q = 0 is not positive definite");
}

}  // namespace

std::string readTextFile(const std::string& path, const char* where) {
    return core::readRegularFile(path, kMaxUrdfBytes, where);
}

RigidBodyModel<double> parseUrdf(const std::string& xml, BaseType base, const std::string& source) {
    if (countLinkTags(xml) > kMaxUrdfLinks)
        throw ct::Error(source + " has more than " + std::to_string(kMaxUrdfLinks) +
                        " links, more than ct_rbd reads");
    if (xml.size() > kMaxUrdfBytes)
        throw ct::Error(source + " is larger than " + std::to_string(kMaxUrdfBytes >> 20) + " MB");
    urdf::ModelInterfaceSharedPtr urdf;
    CollectingHandler handler;
    {
        std::lock_guard<std::mutex> lock(consoleBridgeMutex());
        HandlerScope scope(&handler);
        urdf = urdf::parseURDF(xml);
    }
    if (!urdf)
        throw ct::Error(source + " is not valid URDF" +
                        (handler.messages.empty() ? std::string() : ": " + handler.messages));
    // urdfdom's links own their children, so the links of a cycle of joints would never be
    // freed; nothing of the urdfdom model is needed after the build: unlink them on the way out.
    struct Unlink {
        urdf::ModelInterface& m;
        ~Unlink() {
            for (auto& entry : m.links_) {
                entry.second->child_links.clear();
                entry.second->child_joints.clear();
            }
        }
    } unlink{*urdf};
    const urdf::LinkConstSharedPtr root = urdf->getRoot();
    if (!root)
        throw ct::Error(source + " has no root link");
    RigidBodyModel<double> model(base, root->name, inertiaOf(*root, source));
    Builder builder(model, source);
    builder.addTree(*root);
    // urdfdom finds the root as the one link without a parent; links on a cycle of joints all
    // have parents and would be left out.
    if (builder.visitedLinks() != static_cast<int>(urdf->links_.size())) {
        std::vector<urdf::LinkSharedPtr> links;
        urdf->getLinks(links);
        std::string missing;
        int count = 0;
        for (const auto& link : links) {
            if (model.hasFrame(link->name))
                continue;
            if (++count <= 5)
                missing += (missing.empty() ? "'" : ", '") + link->name + "'";
        }
        throw ct::Error(source + ": link" + (count > 1 ? "s " : " ") + missing +
                        (count > 5 ? " and " + std::to_string(count - 5) + " more" : "") +
                        (count > 1 ? " are" : " is") + " not connected to the root link '" +
                        root->name + "' (a cycle of joints?)");
    }
    checkInertiaReachesEveryJoint(model, source);
    return model;
}

}  // namespace detail
}  // namespace rbd
}  // namespace ct
