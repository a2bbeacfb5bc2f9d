#include <ct/core/core.h>
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace ct::core;

TEST(TrajectoryCsvWriter, WritesHeaderAndRows) {
    TimeArray ts(0.5, 3);
    StateVectorArray<2> xs{StateVector<2>(1, 2), StateVector<2>(3, 4), StateVector<2>(5, 6)};
    ControlVectorArray<1> us{ControlVector<1>::Constant(7), ControlVector<1>::Constant(8)};
    TrajectoryCsvWriter writer(ts);
    writer.add("x", xs, {"pos", "vel"});
    writer.add("u", us);
    const std::string path = ::testing::TempDir() + "ct_csv_test.csv";
    writer.write(path);

    std::ifstream in(path);
    std::stringstream content;
    content << in.rdbuf();
    EXPECT_EQ(content.str(), "t,pos,vel,u\n0,1,2,7\n0.5,3,4,8\n1,5,6,8\n");
    std::remove(path.c_str());
}

TEST(TrajectoryCsvWriter, RejectsWrongLengthsAndBadPaths) {
    TimeArray ts(0.5, 3);
    TrajectoryCsvWriter writer(ts);
    StateVectorArray<2> tooShort(1, StateVector<2>::Zero());
    EXPECT_THROW(writer.add("x", tooShort), ct::Error);
    StateVectorArray<2> xs(3, StateVector<2>::Zero());
    EXPECT_THROW(writer.add("x", xs, {"only-one-name"}), ct::Error);
    EXPECT_THROW(writer.write("/nonexistent-dir/ct.csv"), ct::Error);
}

TEST(TrajectoryCsvWriter, RejectsDynamicEntriesOfChangingSize) {
    TimeArray ts(0.5, 3);
    TrajectoryCsvWriter writer(ts);
    StateVectorArray<Eigen::Dynamic> xs{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3),
                                        Eigen::VectorXd::Zero(2)};
    try {
        writer.add("x", xs);
        ADD_FAILURE() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("entry 1 has 3 coefficients, entry 0 has 2"),
                  std::string::npos)
            << e.what();
    }
    // One time and no entries: nothing to hold, so an error rather than entry -1.
    TrajectoryCsvWriter single(TimeArray(0.1, 1));
    EXPECT_THROW(single.add("u", ControlVectorArray<1>()), ct::Error);
    EXPECT_EQ(writer.numColumns(), 1u);  // the failed add left no columns behind
}

namespace {
std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
}
int filesIn(const std::string& dir) {
    int n = 0;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d))
            n += std::string(e->d_name) != "." && std::string(e->d_name) != "..";
        ::closedir(d);
    }
    return n;
}
}  // namespace

TEST(TrajectoryCsvWriter, ReplacesTheFileOnlyWhenEverythingWasWritten) {
    char tmpl[] = "/tmp/ct-csv-XXXXXX";
    const std::string dir = ::mkdtemp(tmpl);
    const std::string path = dir + "/log.csv";
    TimeArray ts(0.001, 20000);
    StateVectorArray<4> xs(20000, StateVector<4>::Constant(1.0 / 3.0));
    TrajectoryCsvWriter writer(ts);
    writer.add("x", xs);
    std::ofstream(path) << "old contents\n";

    // A disk that fills up: the file-size limit makes writes fail as ENOSPC would (EFBIG).
    struct rlimit old;
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        writer.write(path);
    } catch (const ct::Error& e) {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_NE(message.find("writing '" + path + "' failed"), std::string::npos) << message;
    EXPECT_EQ(readAll(path), "old contents\n");
    EXPECT_EQ(filesIn(dir), 1);  // the temporary file is gone

    writer.write(path);  // now with room: replaced whole
    const std::string written = readAll(path);
    EXPECT_EQ(written.compare(0, 24, "t,x0,x1,x2,x3\n0,0.333333"), 0) << written.substr(0, 40);
    EXPECT_EQ(std::count(written.begin(), written.end(), '\n'), 20001);
    EXPECT_EQ(filesIn(dir), 1);
    std::remove(path.c_str());
    ::rmdir(dir.c_str());
}
