// URDF input that used to crash, hang or be misread: a cycle of joints away from the root, a very
// long chain, <mimic> joints, devices given as files, and two threads parsing at once.
#include <gtest/gtest.h>

#include <ct/rbd/rbd.h>

#include <thread>

using namespace ct::rbd;

namespace {
const char* kInertial = R"(<inertial><mass value="1"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";

std::string link(const std::string& name) {
    return "<link name=\"" + name + "\">" + kInertial + "</link>";
}
std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><axis xyz=\"0 0 1\"/>" +
           "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>" + extra + "</joint>";
}
// base - l1 - ... - l<n>, every joint of `type`.
std::string chain(int n, const std::string& type) {
    std::string xml = "<robot name=\"chain\">" + link("base");
    for (int i = 1; i <= n; ++i)
        xml += link("l" + std::to_string(i)) + joint("j" + std::to_string(i), type,
                                                     i == 1 ? "base" : "l" + std::to_string(i - 1),
                                                     "l" + std::to_string(i));
    return xml + "</robot>";
}
std::string messageOf(const std::string& xml) {
    try {
        RigidBodyModel<>::fromUrdfString(xml, BaseType::Fixed);
    } catch (const ct::Error& e) {
        return e.what();
    }
    return "no exception";
}
}  // namespace

TEST(UrdfHostile, ACycleAwayFromTheRootNamesItsLinks) {
    // c1 -> c2 -> c1: both have parents, so urdfdom takes `base` as the root and leaves them out.
    const std::string xml = "<robot name=\"r\">" + link("base") + link("arm") + link("c1") +
                            link("c2") + joint("hinge", "revolute", "base", "arm") +
                            joint("k1", "revolute", "c1", "c2") +
                            joint("k2", "revolute", "c2", "c1") + "</robot>";
    const std::string msg = messageOf(xml);
    EXPECT_NE(msg.find("links 'c1', 'c2' are not connected to the root link 'base'"),
              std::string::npos)
        << msg;
}

TEST(UrdfHostile, ALinkThatIsItsOwnChildIsACycle) {
    // Found by fuzz_urdf: a fixed joint from a link to itself (it leaked the urdfdom model).
    const std::string xml = "<robot name=\"r\">" + link("base") + link("arm") +
                            joint("hinge", "revolute", "base", "arm") +
                            joint("tool", "fixed", "arm", "arm") + "</robot>";
    const std::string msg = messageOf(xml);
    EXPECT_NE(msg.find("is reached twice, through joint 'tool' (a cycle of joints)"),
              std::string::npos)
        << msg;
}

TEST(UrdfHostile, LongChainsAreBuiltWithoutRecursionOrRefusedByTheirSize) {
    // 9000 links on fixed joints: one body, 9001 frames, built without a recursion per link.
    const auto model = RigidBodyModel<>::fromUrdfString(chain(9000, "fixed"), BaseType::Fixed);
    EXPECT_EQ(model.nBodies(), 1);
    EXPECT_EQ(model.frameNames().size(), 9001u);
    EXPECT_TRUE(model.hasFrame("l9000"));
    // 10^5 links are refused before urdfdom reads them; 1001 moving joints after.
    std::string msg = messageOf(chain(100000, "revolute"));
    EXPECT_NE(msg.find("has more than 10000 links"), std::string::npos) << msg;
    msg = messageOf(chain(1001, "revolute"));
    EXPECT_NE(msg.find("has more than 1000 moving joints"), std::string::npos) << msg;
    const auto arm = RigidBodyModel<>::fromUrdfString(chain(40, "revolute"), BaseType::Fixed);
    EXPECT_EQ(arm.nJoints(), 40);
    EXPECT_EQ(arm.jointNames().back(), "j40");
}

TEST(UrdfHostile, MimicJointsAreRefusedNotMadeIndependent) {
    const std::string xml = "<robot name=\"g\">" + link("base") + link("left") + link("right") +
                            joint("finger_left", "prismatic", "base", "left") +
                            joint("finger_right", "prismatic", "base", "right",
                                  "<mimic joint=\"finger_left\" multiplier=\"-1\"/>") +
                            "</robot>";
    const std::string msg = messageOf(xml);
    EXPECT_NE(msg.find("joint 'finger_right' mimics joint 'finger_left'"), std::string::npos)
        << msg;
}

TEST(UrdfHostile, DevicesAndFoldersAreNotReadAsFiles) {
    for (const char* path : {"/dev/zero", "/tmp"}) {
        try {
            RigidBodyModel<>::fromUrdfFile(path, BaseType::Fixed);
            ADD_FAILURE() << path << " was read";
        } catch (const ct::Error& e) {
            EXPECT_NE(
                std::string(e.what()).find(std::string("'") + path + "' is not a regular file"),
                std::string::npos)
                << e.what();
        }
    }
}

TEST(UrdfHostile, TwoThreadsParsingAtOnceEachGetTheirOwnMessages) {
    // urdfdom reports through console_bridge's one process-wide handler; each parse must still
    // quote its own error.
    // (Not a cycle without a root: urdfdom itself leaks the links of one it refuses.)
    const std::string noRoot = "<robot name=\"a\">" + link("x") + link("y") +
                               joint("p", "revolute", "nowhere", "y") + "</robot>";
    const std::string ghost =
        "<robot name=\"b\">" + link("base") + joint("h", "revolute", "base", "ghost") + "</robot>";
    const std::string noRootMessage = messageOf(noRoot), ghostMessage = messageOf(ghost);
    ASSERT_NE(noRootMessage, ghostMessage);
    ASSERT_NE(ghostMessage.find("ghost"), std::string::npos) << ghostMessage;
    int mismatches[2] = {0, 0};
    std::thread a([&] {
        for (int i = 0; i < 200; ++i)
            mismatches[0] += messageOf(noRoot) != noRootMessage;
    });
    std::thread b([&] {
        for (int i = 0; i < 200; ++i)
            mismatches[1] += messageOf(ghost) != ghostMessage;
    });
    a.join();
    b.join();
    EXPECT_EQ(mismatches[0], 0);
    EXPECT_EQ(mismatches[1], 0);
}
