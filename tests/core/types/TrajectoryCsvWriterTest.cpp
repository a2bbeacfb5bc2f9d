#include <ct/core/core.h>
#include <gtest/gtest.h>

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
