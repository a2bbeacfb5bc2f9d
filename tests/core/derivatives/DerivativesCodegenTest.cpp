// DerivativesCodegen: JIT-compiled derivatives against Eigen AD, the disk cache, and its errors.
#include <ct/core/core.h>
#include <ct/core/derivatives/DerivativesCodegen.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include "JitTestSettings.h"

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "ReferenceFunctions.h"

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

const Eigen::Matrix<double, 6, 1> kX =
    (Eigen::Matrix<double, 6, 1>() << 0.3, -0.2, 0.7, 1.1, -0.5, 0.4).finished();
const Eigen::Vector4d kW(0.5, -1.0, 2.0, 0.25);
}  // namespace

TEST(DerivativesCodegen, InterpretedAndCompiledMatchAD) {
    DerivativesCodegen<6, 4> cg(Rotations{});
    DerivativesAD<6, 4> ad(Rotations{});
    EXPECT_FALSE(cg.isCompiled());
    EXPECT_LT((cg.jacobian(kX) - ad.jacobian(kX)).cwiseAbs().maxCoeff(), 1e-12);
    cg.compileJIT("ct_test_rotations", ct_test::jitTestSettings());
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

namespace {
// The work size a generated function reports in `source`, read back from its text.
int workSizeIn(const std::string& source, const std::string& function) {
    const std::string key = "int " + function + "_work_size(void) { return ";
    const std::size_t at = source.find(key);
    if (at == std::string::npos)
        return -1;
    return std::atoi(source.c_str() + at + key.size());
}
}  // namespace

TEST(DerivativesCodegen, CloneMadeBeforeCompilingRunsTheCompiledChunks) {
    // The 36-state chain's Jacobian and Hessian span several 500-statement chunks that pass
    // values through the work buffer; a clone made before compileJIT must get one of its own.
    using Chain = DerivativesCodegen<48, 36>;
    Chain cg(ct_test::LongChain{});
    std::unique_ptr<Chain> early(cg.clone());
    const std::string name = "ct_test_long_chain_hessian";
    const std::string src = cg.source(name);
    ASSERT_NE(src.find(name + "_jacobian_part1("), std::string::npos);
    ASSERT_NE(src.find(name + "_hessian_part1("), std::string::npos);
    ASSERT_GT(workSizeIn(src, name + "_jacobian"), 0);
    ASSERT_GT(workSizeIn(src, name + "_hessian"), 0);

    EXPECT_FALSE(early->isCompiled());
    cg.compileJIT(name, ct_test::jitTestSettings());
    EXPECT_TRUE(early->isCompiled());
    std::unique_ptr<Chain> late(cg.clone());

    DerivativesAD<48, 36> ad(ct_test::LongChain{});
    for (int k = 0; k < 3; ++k) {
        const Eigen::Matrix<double, 48, 1> x =
            Eigen::Matrix<double, 48, 1>::LinSpaced(48, -0.8, 0.9).array() + 0.1 * k;
        const Eigen::Matrix<double, 36, 1> w =
            Eigen::Matrix<double, 36, 1>::LinSpaced(36, 1.0, -0.5).array() * (1.0 + k);
        Eigen::Matrix<double, 36, 1> y;
        ct_test::LongChain{}(x, y);
        const Eigen::Matrix<double, 36, 48> J = ad.jacobian(x);
        const Eigen::Matrix<double, 48, 48> H = ad.hessian(x, w);
        for (Chain* d : {early.get(), late.get(), &cg}) {
            EXPECT_LT((d->forwardZero(x) - y).cwiseAbs().maxCoeff(), 1e-12) << k;
            EXPECT_LT((d->jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-12) << k;
            EXPECT_LT((d->hessian(x, w) - H).cwiseAbs().maxCoeff(), 1e-12) << k;
        }
    }
}

TEST(DerivativesCodegen, CompilingWhileACloneEvaluatesOnAnotherThread) {
    // The clone interprets until the code is published, then runs it; every result in between
    // must be right (run by hand under ThreadSanitizer this also checks the publication).
    DerivativesCodegen<6, 4> cg(Rotations{});
    std::unique_ptr<DerivativesCodegen<6, 4>> clone(cg.clone());
    DerivativesAD<6, 4> ad(Rotations{});
    const Eigen::Matrix<double, 4, 6> J = ad.jacobian(kX);
    std::atomic<bool> stop{false}, compileFailed{false};
    std::atomic<int> wrong{0}, compiledCalls{0};
    std::thread worker([&] {
        // Keeps going for a few calls after it has seen the compiled code.
        while (!stop.load() || (compiledCalls.load() < 10 && !compileFailed.load())) {
            const bool compiled = clone->isCompiled();
            if ((clone->jacobian(kX) - J).cwiseAbs().maxCoeff() > 1e-12)
                ++wrong;
            if (compiled)
                ++compiledCalls;
        }
    });
    try {
        cg.compileJIT("ct_test_rotations_concurrent", ct_test::jitTestSettings());
    } catch (...) {  // the worker must not wait for code that will never come
        compileFailed = true;
        stop = true;
        worker.join();
        throw;
    }
    stop = true;
    worker.join();
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_GE(compiledCalls.load(), 10);
}

namespace {
// Every operation the tracing scalar records, for the compiled code. Eigen's AD has no
// pow(AD, AD), so its reference (kExpLog) writes that one term as exp(b log a), the same function.
template <bool kExpLog>
struct EveryOperation {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 4, 1>& y) const {
        using std::abs;
        using std::atan2;
        using std::cos;
        using std::exp;
        using std::log;
        using std::max;
        using std::min;
        using std::pow;
        using std::sin;
        using std::sqrt;
        using std::tan;
        using std::tanh;
        const T base = 2.0 + x(0) * x(0);
        T powTraced;
        if constexpr (kExpLog)
            powTraced = exp(x(1) * log(base));
        else
            powTraced = pow(base, x(1));
        y(0) = sin(x(0)) * cos(x(1)) + tan(0.3 * x(2)) - exp(x(3) / 4.0) + log(base) +
               sqrt(1.0 + x(1) * x(1)) / (2.0 + x(2));
        y(1) = atan2(x(0), 1.0 + x(1) * x(1)) + tanh(x(0) - x(3)) + pow(1.5 + x(2) * x(2), 1.3) +
               powTraced - (-x(1)) * x(3);
        y(2) = min(x(0), x(1)) * max(x(2), x(3)) + abs(x(0) - x(2)) * x(1);
        y(3) = conditional(x(0) > x(1), T(x(2) * x(2)), T(x(3))) +
               conditional(x(2) <= x(3), T(sin(x(1))), T(x(0) * x(3))) +
               conditional(x(1) >= x(3), T(exp(x(0))), T(-x(2))) +
               conditional(x(1) < x(2), T(x(1) * x(2)), T(cos(x(3))));
    }
};

// The value and Jacobian by Eigen's first-order AD (DerivativesAD would also instantiate its
// nested Hessian scalar, which has no pow or abs).
void adJacobian(const Eigen::Vector4d& x, Eigen::Vector4d& y, Eigen::Matrix4d& J) {
    using AD = Eigen::AutoDiffScalar<Eigen::Vector4d>;
    Eigen::Matrix<AD, 4, 1> xa, ya;
    for (int i = 0; i < 4; ++i)
        xa(i) = AD(x(i), 4, i);
    EveryOperation<true>{}(xa, ya);
    for (int k = 0; k < 4; ++k) {
        y(k) = ya(k).value();
        J.row(k) = ya(k).derivatives().transpose();
    }
}
}  // namespace

TEST(DerivativesCodegen, EveryOperationCompiledMatchesAD) {
    DerivativesCodegen<4, 4> cg(EveryOperation<false>{});
    // Each operation reaches the compiled value function (none folded away or rewritten).
    const std::string src = cg.source("ct_test_every_operation");
    const std::string forward = src.substr(0, src.find("ct_test_every_operation_jacobian"));
    for (const char* op :
         {"sin(", "cos(", "tan(", "exp(", "log(", "sqrt(", "pow(", "fabs(", "atan2(", "tanh(",
          "fmin(", "fmax(", " > ", " >= ", " < ", " <= ", " != 0.0) ? "})
        EXPECT_NE(forward.find(op), std::string::npos) << op;
    cg.compileJIT("ct_test_every_operation", ct_test::jitTestSettings());
    ASSERT_TRUE(cg.isCompiled());
    // Random points, and a count of which side of each branch they took: both sides of every
    // min, max, abs and conditional must have been compiled and compared.
    std::mt19937 rng(31337);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::array<int, 6> taken{};
    const int count = 16;
    for (int k = 0; k < count; ++k) {
        Eigen::Vector4d x;
        for (int i = 0; i < 4; ++i)
            x(i) = uniform(rng);
        const std::array<bool, 6> branch = {x(0) < x(1),  x(2) > x(3),  x(0) > x(2),
                                            x(2) <= x(3), x(1) >= x(3), x(1) < x(2)};
        for (std::size_t b = 0; b < branch.size(); ++b)
            taken[b] += branch[b] ? 1 : 0;
        Eigen::Vector4d y, yAD;
        Eigen::Matrix4d J;
        EveryOperation<false>{}(x, y);
        adJacobian(x, yAD, J);
        EXPECT_LT((yAD - y).cwiseAbs().maxCoeff(), 1e-12) << "point " << k;
        EXPECT_LT((cg.forwardZero(x) - y).cwiseAbs().maxCoeff(), 1e-12) << "point " << k;
        EXPECT_LT((cg.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-12) << "point " << k;
    }
    for (std::size_t b = 0; b < taken.size(); ++b) {
        EXPECT_GT(taken[b], 0) << "branch condition " << b << " never true";
        EXPECT_LT(taken[b], count) << "branch condition " << b << " never false";
    }
}

TEST(DerivativesCodegen, DynamicSizesAndForwardMode) {
    auto f = [](const auto& x, auto& y) {
        using std::exp;
        y(0) = exp(x(0)) * x(1);
        y(1) = x(0) - x(2) * x(1);
    };
    DerivativesCodegen<Eigen::Dynamic, Eigen::Dynamic> cg(f, 3, 2,
                                                          codegen::DifferentiationMode::Forward);
    cg.compileJIT("ct_test_dynamic", ct_test::jitTestSettings());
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
    first.compileJIT("ct_test_cache", ct_test::jitTestSettings());
    const std::size_t before = JitCompiler::compilerInvocations();
    DerivativesCodegen<6, 4> second(Rotations{});
    second.compileJIT("ct_test_cache", ct_test::jitTestSettings());
    EXPECT_EQ(JitCompiler::compilerInvocations(), before);
    EXPECT_EQ(second.jacobian(kX), first.jacobian(kX));
}

TEST(DerivativesCodegen, CorruptCachedLibraryIsRebuilt) {
    const JitSettings settings = ct_test::jitTestSettings();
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
    const JitSettings settings = ct_test::jitTestSettings();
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
    JitSettings missing = ct_test::jitTestSettings();
    missing.compiler = "/nonexistent/ct-no-such-cc";
    EXPECT_NE(messageOf(missing, "ct_test_missing").find("was not found"), std::string::npos);

    JitSettings failing = ct_test::jitTestSettings();
    failing.compiler = "false";  // runs and exits 1
    EXPECT_NE(messageOf(failing, "ct_test_failing").find("failed"), std::string::npos);

    JitSettings unwritable = ct_test::jitTestSettings();
    unwritable.cacheDir = "/proc/ct-cache-cannot-exist";
    EXPECT_NE(messageOf(unwritable, "ct_test_unwritable").find("/proc/ct-cache-cannot-exist"),
              std::string::npos);

    JitSettings open = ct_test::jitTestSettings();
    open.cacheDir = ::testing::TempDir() + "ct-jit-world-writable";
    ::mkdir(open.cacheDir.c_str(), 0700);
    ::chmod(open.cacheDir.c_str(), 0777);
    EXPECT_NE(messageOf(open, "ct_test_open").find("others can write"), std::string::npos);

    DerivativesCodegen<1, 1> cg(f);
    EXPECT_THROW(cg.compileJIT("not an identifier", ct_test::jitTestSettings()), ct::Error);
}

TEST(JitCompiler, ALibraryThatCompilesButDoesNotLoadGivesTheLoadersMessage) {
    // Shared libraries may leave symbols undefined; dlopen(RTLD_NOW) then refuses this one.
    const std::string source =
        "extern double ct_test_undefined_symbol(double);\n"
        "double ct_test_unloadable(double x) { return ct_test_undefined_symbol(x); }\n";
    try {
        ct::core::codegen::JitCompiler::compile("ct_test_unloadable", source,
                                                ct_test::jitTestSettings());
        ADD_FAILURE() << "no ct::Error thrown";
    } catch (const ct::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("does not load"), std::string::npos) << what;
        EXPECT_NE(what.find("ct_test_undefined_symbol"), std::string::npos) << what;
    }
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

namespace {
// Sets or unsets environment variables for one test and puts the previous values back.
class EnvironmentGuard {
public:
    explicit EnvironmentGuard(std::vector<std::string> names) : names_(std::move(names)) {
        for (const auto& n : names_) {
            const char* v = std::getenv(n.c_str());
            saved_.emplace_back(v != nullptr, v ? v : "");
        }
    }
    ~EnvironmentGuard() {
        for (std::size_t i = 0; i < names_.size(); ++i) {
            if (saved_[i].first)
                ::setenv(names_[i].c_str(), saved_[i].second.c_str(), 1);
            else
                ::unsetenv(names_[i].c_str());
        }
    }
    static void set(const char* name, const char* value) {
        if (value)
            ::setenv(name, value, 1);
        else
            ::unsetenv(name);
    }

private:
    std::vector<std::string> names_;
    std::vector<std::pair<bool, std::string>> saved_;
};

unsigned modeOf(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
        return 0;
    return static_cast<unsigned>(st.st_mode & 07777);
}
}  // namespace

TEST(JitCompiler, CacheFolderComesFromCtCacheDirThenXdgThenHome) {
    EnvironmentGuard guard({"CT_CACHE_DIR", "XDG_CACHE_HOME", "HOME"});
    EnvironmentGuard::set("CT_CACHE_DIR", "/tmp/ct-a");
    EnvironmentGuard::set("XDG_CACHE_HOME", "/tmp/xdg-b");
    EnvironmentGuard::set("HOME", "/tmp/home-c");
    EXPECT_EQ(JitCompiler::defaultCacheDir(), "/tmp/ct-a");
    EnvironmentGuard::set("CT_CACHE_DIR", "");  // empty counts as unset
    EXPECT_EQ(JitCompiler::defaultCacheDir(), "/tmp/xdg-b/ct");
    EnvironmentGuard::set("CT_CACHE_DIR", nullptr);
    EXPECT_EQ(JitCompiler::defaultCacheDir(), "/tmp/xdg-b/ct");
    EnvironmentGuard::set("XDG_CACHE_HOME", nullptr);
    EXPECT_EQ(JitCompiler::defaultCacheDir(), "/tmp/home-c/.cache/ct");
    EnvironmentGuard::set("HOME", nullptr);
    try {
        (void)JitCompiler::defaultCacheDir();
        ADD_FAILURE() << "expected ct::Error without CT_CACHE_DIR, XDG_CACHE_HOME and HOME";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("CT_CACHE_DIR"), std::string::npos) << e.what();
    }
}

TEST(JitCompiler, NewCacheFoldersArePrivate) {
    // A folder of its own (the pid keeps parallel test processes apart), created by the compile
    // through $CT_CACHE_DIR, two levels deep so that the parent is new as well.
    const std::string root =
        ::testing::TempDir() + "ct-jit-new-cache-" + std::to_string(::getpid());
    const std::string dir = root + "/nested";
    std::filesystem::remove_all(root);
    ASSERT_EQ(modeOf(root), 0u);
    {
        EnvironmentGuard guard({"CT_CACHE_DIR"});
        EnvironmentGuard::set("CT_CACHE_DIR", dir.c_str());
        // With no umask the mode is the one the compiler asked for, not one a umask narrowed.
        struct NoUmask {
            mode_t before = ::umask(0);
            ~NoUmask() { ::umask(before); }
        } noUmask;
        DerivativesCodegen<1, 1> cg([](const auto& x, auto& y) { y(0) = 3.0 * x(0) * x(0); });
        cg.compileJIT("ct_test_private_cache");
        EXPECT_DOUBLE_EQ(cg.jacobian(Eigen::Matrix<double, 1, 1>(2.0))(0, 0), 12.0);
    }
    EXPECT_EQ(modeOf(root), 0700u);
    EXPECT_EQ(modeOf(dir), 0700u);
    std::filesystem::remove_all(root);
}
