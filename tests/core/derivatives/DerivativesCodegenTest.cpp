// DerivativesCodegen: JIT-compiled derivatives against Eigen AD, the disk cache, and its errors.
#include <ct/core/core.h>
#include <ct/core/derivatives/DerivativesCodegen.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>

using namespace ct::core;
using codegen::JitCompiler;
using codegen::JitSettings;

namespace {
// A 12-state rotation-heavy function: a quadrotor-like body rate and attitude kinematics.
struct Rotations {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 6, 1>& x, Eigen::Matrix<T, 4, 1>& y) const {
        using std::cos;
        using std::sin;
        using std::sqrt;
        const T cr = cos(x(0)), sr = sin(x(0)), cp = cos(x(1)), sp = sin(x(1));
        y(0) = x(3) + sr * sp / cp * x(4) + cr * sp / cp * x(5);
        y(1) = cr * x(4) - sr * x(5);
        y(2) = sqrt(1.0 + x(2) * x(2)) * (sr / cp * x(4) + cr / cp * x(5));
        y(3) = x(3) * x(4) - 0.5 * x(5) * x(5) * cp;
    }
};

JitSettings testSettings() {
    JitSettings s;
    s.cacheDir = ::testing::TempDir() + "ct-jit-cache-test";
    return s;
}

const Eigen::Matrix<double, 6, 1> kX =
    (Eigen::Matrix<double, 6, 1>() << 0.3, -0.2, 0.7, 1.1, -0.5, 0.4).finished();
const Eigen::Vector4d kW(0.5, -1.0, 2.0, 0.25);
}  // namespace

TEST(DerivativesCodegen, InterpretedAndCompiledMatchAD) {
    DerivativesCodegen<6, 4> cg(Rotations{});
    DerivativesAD<6, 4> ad(Rotations{});
    EXPECT_FALSE(cg.isCompiled());
    EXPECT_LT((cg.jacobian(kX) - ad.jacobian(kX)).cwiseAbs().maxCoeff(), 1e-12);
    cg.compileJIT("ct_test_rotations", testSettings());
    ASSERT_TRUE(cg.isCompiled());
    Eigen::Vector4d y;
    Rotations{}(kX, y);
    EXPECT_LT((cg.forwardZero(kX) - y).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((cg.jacobian(kX) - ad.jacobian(kX)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((cg.hessian(kX, kW) - ad.hessian(kX, kW)).cwiseAbs().maxCoeff(), 1e-12);
    // Clones share the compiled code.
    std::unique_ptr<DerivativesCodegen<6, 4>> copy(cg.clone());
    EXPECT_TRUE(copy->isCompiled());
    EXPECT_EQ(copy->jacobian(kX), cg.jacobian(kX));
}

TEST(DerivativesCodegen, DynamicSizesAndForwardMode) {
    auto f = [](const auto& x, auto& y) {
        using std::exp;
        y(0) = exp(x(0)) * x(1);
        y(1) = x(0) - x(2) * x(1);
    };
    DerivativesCodegen<Eigen::Dynamic, Eigen::Dynamic> cg(f, 3, 2,
                                                          codegen::DifferentiationMode::Forward);
    cg.compileJIT("ct_test_dynamic", testSettings());
    Eigen::VectorXd x(3);
    x << 0.2, -1.0, 3.0;
    Eigen::MatrixXd J(2, 3);
    J << std::exp(0.2) * -1.0, std::exp(0.2), 0, 1, -3.0, 1.0;
    EXPECT_LT((cg.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(DerivativesCodegen, SparsityPatternsAreExact) {
    auto f = [](const auto& x, auto& y) {
        using std::sin;
        y(0) = x(0) * x(1);
        y(1) = sin(x(2));
    };
    DerivativesCodegen<3, 2> cg(f);
    Eigen::Matrix<bool, 2, 3> J;
    J << true, true, false, false, false, true;
    EXPECT_EQ(cg.jacobianSparsity(), J);
    Eigen::Matrix<bool, 3, 3> H;  // d2(w0 x0 x1 + w1 sin x2): (0,1), (1,0), (2,2)
    H << false, true, false, true, false, false, false, false, true;
    EXPECT_EQ(cg.hessianSparsity(), H);
}

TEST(DerivativesCodegen, SecondCompileComesFromTheCache) {
    DerivativesCodegen<6, 4> first(Rotations{});
    first.compileJIT("ct_test_cache", testSettings());
    const std::size_t before = JitCompiler::compilerInvocations();
    DerivativesCodegen<6, 4> second(Rotations{});
    second.compileJIT("ct_test_cache", testSettings());
    EXPECT_EQ(JitCompiler::compilerInvocations(), before);
    EXPECT_EQ(second.jacobian(kX), first.jacobian(kX));
}

TEST(DerivativesCodegen, CorruptCachedLibraryIsRebuilt) {
    const JitSettings settings = testSettings();
    std::string lib;
    {
        // Compiled and unloaded again (the library must not be mapped while it is overwritten).
        DerivativesCodegen<6, 4> cg(Rotations{});
        cg.compileJIT("ct_test_corrupt", settings);
        lib = settings.cacheDir + "/ct_test_corrupt-" +
              JitCompiler::hashOf(cg.source("ct_test_corrupt"), settings) + ".so";
    }
    {
        std::ofstream out(lib, std::ios::trunc);
        out << "not a shared library";
    }
    const std::size_t before = JitCompiler::compilerInvocations();
    DerivativesCodegen<6, 4> again(Rotations{});
    again.compileJIT("ct_test_corrupt", settings);
    EXPECT_EQ(JitCompiler::compilerInvocations(), before + 1);
    DerivativesAD<6, 4> ad(Rotations{});
    EXPECT_LT((again.jacobian(kX) - ad.jacobian(kX)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DerivativesCodegen, CachedLibraryWithAnotherHashIsRebuilt) {
    const JitSettings settings = testSettings();
    auto other = [](const auto& x, auto& y) {
        for (int k = 0; k < 4; ++k)
            y(k) = x(k) * x(k + 1);
    };
    std::string libA, libB;
    {
        DerivativesCodegen<6, 4> a(Rotations{});
        DerivativesCodegen<6, 4> b(other);
        a.compileJIT("ct_test_mismatch_a", settings);
        b.compileJIT("ct_test_mismatch_b", settings);
        libA = settings.cacheDir + "/ct_test_mismatch_a-" +
               JitCompiler::hashOf(a.source("ct_test_mismatch_a"), settings) + ".so";
        libB = settings.cacheDir + "/ct_test_mismatch_b-" +
               JitCompiler::hashOf(b.source("ct_test_mismatch_b"), settings) + ".so";
    }
    // A valid library that records another source hash, under A's name.
    {
        std::ifstream in(libB, std::ios::binary);
        std::ofstream out(libA, std::ios::binary | std::ios::trunc);
        out << in.rdbuf();
    }
    const std::size_t before = JitCompiler::compilerInvocations();
    DerivativesCodegen<6, 4> a(Rotations{});
    a.compileJIT("ct_test_mismatch_a", settings);
    EXPECT_EQ(JitCompiler::compilerInvocations(), before + 1);
    DerivativesAD<6, 4> ad(Rotations{});
    EXPECT_LT((a.jacobian(kX) - ad.jacobian(kX)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DerivativesCodegen, CompilerAndCacheErrorsSayWhichAndWhere) {
    auto f = [](const auto& x, auto& y) { y(0) = x(0) * x(0) * 7.0; };
    auto messageOf = [&](const JitSettings& s, const char* name) -> std::string {
        try {
            DerivativesCodegen<1, 1> cg(f);
            cg.compileJIT(name, s);
        } catch (const ct::Error& e) {
            return e.what();
        }
        return "(no exception)";
    };
    JitSettings missing = testSettings();
    missing.compiler = "/nonexistent/ct-no-such-cc";
    EXPECT_NE(messageOf(missing, "ct_test_missing").find("was not found"), std::string::npos);

    JitSettings failing = testSettings();
    failing.compiler = "false";  // runs and exits 1
    EXPECT_NE(messageOf(failing, "ct_test_failing").find("failed"), std::string::npos);

    JitSettings unwritable = testSettings();
    unwritable.cacheDir = "/proc/ct-cache-cannot-exist";
    EXPECT_NE(messageOf(unwritable, "ct_test_unwritable").find("/proc/ct-cache-cannot-exist"),
              std::string::npos);

    JitSettings open = testSettings();
    open.cacheDir = ::testing::TempDir() + "ct-jit-world-writable";
    ::mkdir(open.cacheDir.c_str(), 0700);
    ::chmod(open.cacheDir.c_str(), 0777);
    EXPECT_NE(messageOf(open, "ct_test_open").find("others can write"), std::string::npos);

    DerivativesCodegen<1, 1> cg(f);
    EXPECT_THROW(cg.compileJIT("not an identifier", testSettings()), ct::Error);
}

TEST(DerivativesCodegen, BranchingFunctionFailsAtTracing) {
    auto branchy = [](const auto& x, auto& y) {
        if (x(0) > 0.0)
            y(0) = x(0);
        else
            y(0) = -x(0);
    };
    EXPECT_THROW((DerivativesCodegen<1, 1>(branchy)), ct::Error);
}
