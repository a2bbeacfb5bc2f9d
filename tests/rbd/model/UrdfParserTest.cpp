// RigidBodyModel from URDF: structure (merged fixed links, frames, limits, masses) and the errors
// for bad files, each naming the link or joint at fault.
#include <gtest/gtest.h>

#include <ct/rbd/rbd.h>

using namespace ct::rbd;

namespace {
const std::string kArm = std::string(CT_RBD_TEST_URDF_DIR) + "/arm6.urdf";

// A two-link robot whose second link and joint can be varied.
std::string twoLink(const std::string& jointType, const std::string& inertial,
                    const std::string& extra = "") {
    return R"(<?xml version="1.0"?><robot name="t">
      <link name="base"><inertial><mass value="1"/>
        <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <joint name="hinge" type=")" +
           jointType + R"(">
        <parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
        <limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
      <link name="arm">)" +
           inertial + "</link>" + extra + "</robot>";
}
const std::string kGoodInertial = R"(<inertial><mass value="2"/>
        <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";

std::string messageOf(const std::string& xml, BaseType base = BaseType::Fixed) {
    try {
        RigidBodyModel<>::fromUrdfString(xml, base);
    } catch (const ct::Error& e) {
        return e.what();
    }
    return "no exception";
}
}  // namespace

TEST(UrdfParser, ArmStructure) {
    const auto model = RigidBodyModel<>::fromUrdfFile(kArm, BaseType::Fixed);
    EXPECT_EQ(model.nJoints(), 6);
    EXPECT_EQ(model.nv(), 6);
    EXPECT_EQ(model.nBodies(), 7);
    const std::vector<std::string> joints{"j1", "j2", "j3", "j4", "j5", "j6"};
    EXPECT_EQ(model.jointNames(), joints);
    // Every link is a frame; "tool" and "ee" sit on the bodies of link5 and link6.
    EXPECT_EQ(model.frameNames().size(), 9u);
    EXPECT_EQ(model.frameBody(model.frameId("tool")), model.frameBody(model.frameId("link5")));
    EXPECT_EQ(model.frameBody(model.frameId("ee")), model.frameBody(model.frameId("link6")));
    // The masses in the file: 5 + 3.2 + 2.4 + 1.6 + 0.9 + 0.6 + 0.3 + 0.2.
    EXPECT_NEAR(model.totalMass(), 14.2, 1e-12);
    // The tool's 0.3 kg is merged into link5's body.
    EXPECT_NEAR(model.inertia(model.frameBody(model.frameId("link5"))).mass(), 0.9, 1e-12);
    EXPECT_EQ(model.jointType(4), JointType::Prismatic);
    EXPECT_DOUBLE_EQ(model.jointLowerLimits()(3), -0.1);
    EXPECT_DOUBLE_EQ(model.jointUpperLimits()(3), 0.2);
    EXPECT_DOUBLE_EQ(model.jointEffortLimits()(0), 150.0);
    EXPECT_DOUBLE_EQ(model.jointVelocityLimits()(5), 8.0);
    // Continuous: no position limits.
    EXPECT_TRUE(std::isinf(model.jointLowerLimits()(4)));
    EXPECT_TRUE(std::isinf(model.jointUpperLimits()(4)));
    // The oblique axis (0, 0.6, 0.8) is kept as given; the flipped one too.
    EXPECT_LT((model.jointAxis(3) - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 1e-15);
    EXPECT_LT((model.jointAxis(6) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
}

TEST(UrdfParser, FloatingBaseAddsSixVelocities) {
    const auto model = RigidBodyModel<>::fromUrdfFile(kArm, BaseType::Floating);
    EXPECT_TRUE(model.floatingBase());
    EXPECT_EQ(model.nJoints(), 6);
    EXPECT_EQ(model.nv(), 12);
}

TEST(UrdfParser, NonUnitAxesAreNormalised) {
    std::string xml = twoLink("revolute", kGoodInertial);
    xml.replace(xml.find("0 1 0"), 5, "0 3 4");
    const auto model = RigidBodyModel<>::fromUrdfString(xml, BaseType::Fixed);
    EXPECT_LT((model.jointAxis(1) - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 1e-15);
}

TEST(UrdfParser, CastKeepsTheNumbers) {
    const auto model = RigidBodyModel<>::fromUrdfFile(kArm, BaseType::Fixed);
    const RigidBodyModel<float> f = model.cast<float>();
    EXPECT_EQ(f.jointNames(), model.jointNames());
    EXPECT_NEAR(f.totalMass(), 14.2f, 1e-5f);
    EXPECT_EQ(f.frameId("ee"), model.frameId("ee"));
}

TEST(UrdfParser, FrameAndJointLookupsNameTheMissingOne) {
    const auto model = RigidBodyModel<>::fromUrdfFile(kArm, BaseType::Fixed);
    try {
        model.frameId("gripper");
        FAIL() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("'gripper'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("link3"), std::string::npos);  // lists the frames
    }
    EXPECT_THROW(model.jointId("j7"), ct::Error);
}

TEST(UrdfParser, MissingFileIsNamed) {
    const std::string msg = [] {
        try {
            RigidBodyModel<>::fromUrdfFile("/nonexistent/robot.urdf", BaseType::Fixed);
        } catch (const ct::Error& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    }();
    EXPECT_NE(msg.find("cannot open '/nonexistent/robot.urdf'"), std::string::npos) << msg;
}

TEST(UrdfParser, MalformedXmlIsRejected) {
    const std::string msg = messageOf("<robot name=\"x\"><link name=\"a\"></robot>");
    EXPECT_NE(msg.find("is not valid URDF"), std::string::npos) << msg;
    EXPECT_NE(messageOf("").find("is not valid URDF"), std::string::npos);
    // A joint whose child link does not exist.
    std::string dangling = twoLink("revolute", kGoodInertial);
    dangling.replace(dangling.find("<child link=\"arm\"/>"), 19, "<child link=\"ghost\"/>");
    EXPECT_NE(messageOf(dangling).find("not valid URDF"), std::string::npos);
}

TEST(UrdfParser, UnsupportedJointTypeNamesTheJoint) {
    const std::string msg = messageOf(twoLink("planar", kGoodInertial));
    EXPECT_NE(msg.find("joint 'hinge' has type planar"), std::string::npos) << msg;
    const std::string floating = messageOf(twoLink("floating", kGoodInertial));
    EXPECT_NE(floating.find("joint 'hinge' has type floating"), std::string::npos) << floating;
}

TEST(UrdfParser, BadMassesNameTheLink) {
    const std::string zero = messageOf(twoLink("revolute", R"(<inertial><mass value="0"/>
        <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)"));
    EXPECT_NE(zero.find("link 'arm' has mass 0"), std::string::npos) << zero;
    const std::string negative = messageOf(twoLink("revolute", R"(<inertial><mass value="-2"/>
        <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)"));
    EXPECT_NE(negative.find("link 'arm' has mass -2"), std::string::npos) << negative;
}

TEST(UrdfParser, NonPositiveDefiniteInertiaNamesTheLink) {
    const std::string msg = messageOf(twoLink("revolute", R"(<inertial><mass value="1"/>
        <inertia ixx="0.1" ixy="0.5" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)"));
    EXPECT_NE(msg.find("link 'arm' has an inertia tensor that is not positive definite"),
              std::string::npos)
        << msg;
}

TEST(UrdfParser, MasslessMovingLinkNamesTheJoint) {
    const std::string msg = messageOf(twoLink("revolute", ""));
    EXPECT_NE(msg.find("joint 'hinge' moves link 'arm'"), std::string::npos) << msg;
    // A massless link is fine when it carries a massive one.
    const std::string carried =
        twoLink("revolute", "",
                R"(<joint name="weld" type="fixed"><parent link="arm"/><child link="weight"/>
           <origin xyz="0 0 0.5"/></joint>
           <link name="weight"><inertial><mass value="1"/>
           <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)");
    EXPECT_EQ(messageOf(carried), "no exception");
}

TEST(UrdfParser, InvertedLimitsNameTheJoint) {
    std::string xml = twoLink("revolute", kGoodInertial);
    xml.replace(xml.find("lower=\"-1\" upper=\"1\""), 20, "lower=\"1\" upper=\"-1\"");
    const std::string msg = messageOf(xml);
    EXPECT_NE(msg.find("joint 'hinge' has lower limit 1 above its upper limit -1"),
              std::string::npos)
        << msg;
}

TEST(UrdfParser, MasslessFloatingBaseIsRejected) {
    const std::string xml = R"(<?xml version="1.0"?><robot name="t"><link name="base"/></robot>)";
    EXPECT_NE(messageOf(xml, BaseType::Floating).find("floating base link 'base'"),
              std::string::npos);
}

TEST(UrdfParser, AlgorithmsRejectWrongSizesAndBaseTypes) {
    const auto model = RigidBodyModel<>::fromUrdfFile(kArm, BaseType::Fixed);
    RigidBodyData<> data(model);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(6), wrong = Eigen::VectorXd::Zero(5);
    EXPECT_THROW(rnea(model, data, q, q, wrong), ct::Error);
    EXPECT_THROW(aba(model, data, wrong, q, q), ct::Error);
    EXPECT_THROW(crba(model, data, wrong), ct::Error);
    EXPECT_THROW(frameJacobian(model, data, q, 42), ct::Error);
    Eigen::VectorXd nan = q;
    nan(2) = std::nan("");
    EXPECT_THROW(aba(model, data, q, nan, q), ct::Error);
    EXPECT_THROW(rnea(model, data, Isometry3<double>::Identity(), Vector6<double>::Zero(),
                      Vector6<double>::Zero(), q, q, q),
                 ct::Error);
}
