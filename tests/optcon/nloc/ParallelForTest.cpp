// ParallelFor: every index runs once, a task's exception reaches the caller, and a thread that
// cannot be started gives a ct::Error after the started ones were joined (not std::terminate).
#include <gtest/gtest.h>

#include <ct/optcon/nloc/ParallelFor.h>
#include <pthread.h>

#include <atomic>
#include <stdexcept>

using ct::optcon::ParallelFor;

TEST(ParallelFor, RunsEveryIndexOnceAndRethrows) {
    ParallelFor pool(3);
    std::vector<std::atomic<int>> hits(1000);
    auto count = [&](int i, int w) {
        EXPECT_GE(w, 0);
        EXPECT_LT(w, 3);
        ++hits[i];
    };
    for (int round = 0; round < 5; ++round)
        pool.run(1000, count);
    for (const auto& h : hits)
        EXPECT_EQ(h.load(), 5);
    auto fail = [](int i, int) {
        if (i == 17)
            throw std::runtime_error("index 17");
    };
    EXPECT_THROW(pool.run(100, fail), std::runtime_error);
    pool.run(1000, count);  // still usable
    EXPECT_EQ(hits[999].load(), 6);
}

TEST(ParallelFor, AThreadThatCannotStartIsAnError) {
    // Threads of a 2^46-byte stack cannot be mapped: pthread_create fails, std::thread throws.
    pthread_attr_t previous, huge;
    ASSERT_EQ(pthread_getattr_default_np(&previous), 0);
    ASSERT_EQ(pthread_attr_init(&huge), 0);
    ASSERT_EQ(pthread_attr_setstacksize(&huge, std::size_t(1) << 46), 0);
    ASSERT_EQ(pthread_setattr_default_np(&huge), 0);
    std::string message;
    try {
        ParallelFor pool(4);
    } catch (const ct::Error& e) {
        message = e.what();
    }
    ASSERT_EQ(pthread_setattr_default_np(&previous), 0);
    pthread_attr_destroy(&huge);
    pthread_attr_destroy(&previous);
    EXPECT_NE(message.find("ParallelFor: cannot start worker thread 1 of 3"), std::string::npos)
        << message;
    ParallelFor pool(4);  // with ordinary stacks again
    EXPECT_EQ(pool.size(), 4);
}
