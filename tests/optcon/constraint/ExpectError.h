#pragma once

// EXPECT_CT_ERROR(statement, "part", ...): the statement throws a ct::Error whose message contains
// every part (the names, expected and received values the message must give).

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include <ct/core/common/Error.h>

namespace ct_test {
template <typename F>
void expectErrorContaining(F&& f, std::initializer_list<std::string> parts, int line) {
    try {
        f();
        ADD_FAILURE_AT(__FILE__, line) << "no ct::Error thrown";
    } catch (const ct::Error& e) {
        for (const auto& p : parts)
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
                << "line " << line << ": '" << e.what() << "' does not contain '" << p << "'";
    }
}
}  // namespace ct_test

#define EXPECT_CT_ERROR(statement, ...)                                              \
    do {                                                                             \
        EXPECT_THROW(statement, ct::Error);                                          \
        ct_test::expectErrorContaining([&] { statement; }, {__VA_ARGS__}, __LINE__); \
    } while (0)
