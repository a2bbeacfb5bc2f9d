#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

TEST(DiscreteArray, BehavesLikeStdVector) {
    StateVectorArray<2> xs(3, StateVector<2>(1.0, 2.0));
    ASSERT_EQ(xs.size(), 3u);
    xs.push_back(StateVector<2>(5.0, 6.0));
    EXPECT_EQ(xs.size(), 4u);
    EXPECT_DOUBLE_EQ(xs.front()(1), 2.0);
    EXPECT_DOUBLE_EQ(xs.back()(0), 5.0);
    EXPECT_DOUBLE_EQ(xs[3](1), 6.0);
}

TEST(DiscreteArray, EraseFrontAndOffset) {
    DiscreteArray<double> a{1.0, 2.0, 3.0, 4.0};
    a.eraseFront(2);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_DOUBLE_EQ(a[0], 3.0);
    a.addOffset(10.0);
    EXPECT_DOUBLE_EQ(a[1], 14.0);
    EXPECT_THROW(a.eraseFront(3), ct::Error);
    EXPECT_THROW(a.checkedAt(2), ct::Error);
}

TEST(TimeArray, EquidistantConstructionAndSearch) {
    tpl::TimeArray<double> ts(0.1, 11, 1.0);
    ASSERT_EQ(ts.size(), 11u);
    EXPECT_DOUBLE_EQ(ts.startTime(), 1.0);
    EXPECT_NEAR(ts.finalTime(), 2.0, 1e-15);
    EXPECT_EQ(ts.findIndex(1.0), 0u);
    EXPECT_EQ(ts.findIndex(1.25), 2u);
    EXPECT_EQ(ts.findIndex(0.5), 0u);
    EXPECT_EQ(ts.findIndex(5.0), 10u);
}

TEST(TimeArray, RejectsBadInput) {
    EXPECT_THROW(tpl::TimeArray<double>(0.0, 10), ct::Error);
    EXPECT_THROW(tpl::TimeArray<double>(-0.1, 10), ct::Error);
    EXPECT_THROW(tpl::TimeArray<double>(std::nan(""), 10), ct::Error);
    tpl::TimeArray<double> empty;
    EXPECT_THROW(empty.finalTime(), ct::Error);
    tpl::TimeArray<double> unordered{0.0, 0.2, 0.1};
    EXPECT_THROW(unordered.verifyIncreasing("test"), ct::Error);
}
