// The JIT cache as a shared resource: processes that compile the same function into an empty
// cache at once all succeed and leave no temporary files, and links are never followed.
#include <gtest/gtest.h>

#include <ct/core/common/Error.h>
#include <ct/core/derivatives/codegen/JitCompiler.h>
#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <set>

using ct::core::codegen::JitCompiler;
using ct::core::codegen::JitSettings;

namespace {
const char* kSource = "double ct_test_race(double x) { return 3.0 * x + 1.0; }\n";

std::string tempDir() {
    char tmpl[] = "/tmp/ct-jit-cache-XXXXXX";
    return ::mkdtemp(tmpl);
}
std::set<std::string> filesIn(const std::string& dir) {
    std::set<std::string> names;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (const dirent* e = ::readdir(d))
            if (std::string(e->d_name) != "." && std::string(e->d_name) != "..")
                names.insert(e->d_name);
        ::closedir(d);
    }
    return names;
}
void removeAll(const std::string& dir) {
    for (const auto& f : filesIn(dir))
        std::remove((dir + "/" + f).c_str());
    ::rmdir(dir.c_str());
}
double callRace(const JitSettings& s) {
    const auto lib = JitCompiler::compile("ct_test_race", kSource, s);
    return reinterpret_cast<double (*)(double)>(lib->symbol("ct_test_race"))(2.0);
}
}  // namespace

TEST(JitCache, EightProcessesFillAnEmptyCacheTogether) {
    for (int round = 0; round < 20; ++round) {
        JitSettings s;
        s.cacheDir = tempDir() + "/cache";  // created by the first process to get there
        std::vector<pid_t> children;
        for (int p = 0; p < 8; ++p) {
            const pid_t pid = ::fork();
            ASSERT_GE(pid, 0);
            if (pid == 0) {
                int code = 3;
                try {
                    code = callRace(s) == 7.0 ? 0 : 1;
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "process %d: %s\n", p, e.what());
                    code = 2;
                }
                ::_exit(code);
            }
            children.push_back(pid);
        }
        for (const pid_t pid : children) {
            int status = -1;
            ASSERT_EQ(::waitpid(pid, &status, 0), pid);
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
                << "round " << round << ": status " << status;
        }
        const std::string stem = "ct_test_race-" + JitCompiler::hashOf(kSource, s);
        EXPECT_EQ(filesIn(s.cacheDir), (std::set<std::string>{stem + ".c", stem + ".so"}))
            << "round " << round;
        EXPECT_EQ(callRace(s), 7.0);  // and this process loads what they left
        const std::string parent = s.cacheDir.substr(0, s.cacheDir.size() - 6);
        removeAll(s.cacheDir);
        ::rmdir(parent.c_str());
    }
}

TEST(JitCache, ALinkedCacheFolderIsRefused) {
    const std::string dir = tempDir();
    ASSERT_EQ(::mkdir((dir + "/real").c_str(), 0700), 0);
    ASSERT_EQ(::symlink((dir + "/real").c_str(), (dir + "/link").c_str()), 0);
    JitSettings s;
    s.cacheDir = dir + "/link";
    try {
        callRace(s);
        ADD_FAILURE() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("is a symbolic link"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(filesIn(dir + "/real").empty());
    std::remove((dir + "/link").c_str());
    ::rmdir((dir + "/real").c_str());
    ::rmdir(dir.c_str());
}

TEST(JitCache, ALinkedLibraryIsNotLoadedButRebuilt) {
    JitSettings s;
    s.cacheDir = tempDir();
    EXPECT_EQ(callRace(s), 7.0);
    const std::string lib = s.cacheDir + "/ct_test_race-" + JitCompiler::hashOf(kSource, s) + ".so";
    // Move the library away and leave a link to it under its name.
    const std::string elsewhere = s.cacheDir + "-elsewhere.so";
    ASSERT_EQ(std::rename(lib.c_str(), elsewhere.c_str()), 0);
    ASSERT_EQ(::symlink(elsewhere.c_str(), lib.c_str()), 0);
    const std::size_t before = JitCompiler::compilerInvocations();
    EXPECT_EQ(callRace(s), 7.0);
    EXPECT_EQ(JitCompiler::compilerInvocations(), before + 1);
    struct stat st;
    ASSERT_EQ(::lstat(lib.c_str(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode));  // the link was replaced by a library built here
    std::remove(elsewhere.c_str());
    removeAll(s.cacheDir);
}

TEST(JitCache, AFolderOthersCanWriteIsRefused) {
    JitSettings s;
    s.cacheDir = tempDir();
    ASSERT_EQ(::chmod(s.cacheDir.c_str(), 0770), 0);
    try {
        callRace(s);
        ADD_FAILURE() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("others can write to '" + s.cacheDir + "'"),
                  std::string::npos)
            << e.what();
    }
    removeAll(s.cacheDir);
}
