#include "ct/core/derivatives/codegen/JitCompiler.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

#include "ct/core/common/Error.h"
#include "ct/core/derivatives/codegen/CodeEmitter.h"

extern char** environ;

namespace ct {
namespace core {
namespace codegen {

namespace {

std::atomic<std::size_t> g_compilerRuns{0};
std::mutex g_compileMutex;  // one compile of a given entry at a time within a process

std::string envOr(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return (v && *v) ? std::string(v) : fallback;
}

std::string compilerOf(const JitSettings& s) {
    return s.compiler.empty() ? envOr("CT_CC", "cc") : s.compiler;
}

// mkdir -p with mode 0700 for every folder it creates.
void makeDirectories(const std::string& dir) {
    std::string partial;
    std::stringstream ss(dir);
    std::string part;
    if (!dir.empty() && dir[0] == '/')
        partial = "/";
    while (std::getline(ss, part, '/')) {
        if (part.empty())
            continue;
        partial += part + "/";
        if (::mkdir(partial.c_str(), 0700) != 0 && errno != EEXIST) {
            throw ct::Error("JIT cache: cannot create folder '" + partial +
                            "': " + std::strerror(errno));
        }
    }
}

void checkCacheDir(const std::string& dir) {
    struct stat st;
    if (::stat(dir.c_str(), &st) != 0)
        throw ct::Error("JIT cache: cannot access '" + dir + "': " + std::strerror(errno));
    if (!S_ISDIR(st.st_mode))
        throw ct::Error("JIT cache: '" + dir + "' is not a folder");
    if (st.st_uid != ::geteuid())
        throw ct::Error("JIT cache: '" + dir +
                        "' belongs to another user; refusing to load code from it");
    if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0)
        throw ct::Error("JIT cache: others can write to '" + dir +
                        "'; refusing to load code from it (chmod 700 it, or set CT_CACHE_DIR)");
    if (::access(dir.c_str(), W_OK) != 0)
        throw ct::Error("JIT cache: '" + dir + "' is not writable: " + std::strerror(errno));
}

std::string readFile(const std::string& path, std::size_t maxChars) {
    std::ifstream in(path);
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (s.size() > maxChars)
        s = s.substr(0, maxChars) + "\n...";
    return s;
}

// Runs argv[0] with argv, stderr and stdout into logPath; returns the exit status.
int run(const std::vector<std::string>& args, const std::string& logPath) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0600);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<char*> argv;
    for (const auto& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid;
    const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        if (rc == ENOENT)
            throw ct::Error("JIT: the C compiler '" + args[0] +
                            "' was not found (install gcc, or set CT_CC / JitSettings::compiler)");
        throw ct::Error("JIT: cannot start the C compiler '" + args[0] + "': " + std::strerror(rc));
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR)
            throw ct::Error("JIT: waiting for the C compiler failed");
    }
    ++g_compilerRuns;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Loads a library and checks its recorded hash; nullptr if it does not load or does not match,
// with the reason in `why` (the loader's own message when dlopen failed).
void* tryLoad(const std::string& path, const std::string& hash, std::string* why = nullptr) {
    auto fail = [&](const std::string& reason) -> void* {
        if (why)
            *why = reason;
        return nullptr;
    };
    if (::access(path.c_str(), R_OK) != 0)
        return fail("it is not readable");
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        // dlerror() clears the message it returns: read it once.
        const char* message = ::dlerror();
        return fail(message ? message : "dlopen failed without a message");
    }
    using HashFn = const char* (*)();
    auto fn = reinterpret_cast<HashFn>(::dlsym(handle, "ct_source_hash"));
    if (!fn || hash != fn()) {
        ::dlclose(handle);
        return fail("its recorded source hash does not match");
    }
    return handle;
}

}  // namespace

JitLibrary::~JitLibrary() {
    if (handle_)
        ::dlclose(handle_);
}

void* JitLibrary::symbol(const std::string& name) const {
    ::dlerror();
    void* s = ::dlsym(handle_, name.c_str());
    if (!s)
        throw ct::Error("JIT: symbol '" + name + "' not found in '" + path_ + "'");
    return s;
}

std::string JitCompiler::defaultCacheDir() {
    const char* ct = std::getenv("CT_CACHE_DIR");
    if (ct && *ct)
        return ct;
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg && *xdg)
        return std::string(xdg) + "/ct";
    const char* home = std::getenv("HOME");
    if (home && *home)
        return std::string(home) + "/.cache/ct";
    throw ct::Error("JIT cache: no cache folder (set CT_CACHE_DIR, XDG_CACHE_HOME or HOME)");
}

std::size_t JitCompiler::compilerInvocations() {
    return g_compilerRuns.load();
}

std::string JitCompiler::hashOf(const std::string& source, const JitSettings& settings) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
    auto mix = [&h](const std::string& s) {
        for (unsigned char ch : s) {
            h ^= ch;
            h *= 1099511628211ull;
        }
        h ^= 0xff;
        h *= 1099511628211ull;
    };
    mix(source);
    mix(compilerOf(settings));
    mix(settings.optimization);
    char buf[17];
    std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::shared_ptr<JitLibrary> JitCompiler::compile(const std::string& name, const std::string& source,
                                                 const JitSettings& settings) {
    checkIdentifier(name, "JitCompiler::compile");
    const std::string dir = settings.cacheDir.empty() ? defaultCacheDir() : settings.cacheDir;
    makeDirectories(dir);
    checkCacheDir(dir);
    const std::string hash = hashOf(source, settings);
    const std::string stem = dir + "/" + name + "-" + hash;
    const std::string libPath = stem + ".so";

    std::lock_guard<std::mutex> lock(g_compileMutex);
    void* handle = tryLoad(libPath, hash);
    if (handle)
        return std::shared_ptr<JitLibrary>(new JitLibrary(handle, libPath));

    // Miss, or a corrupt / mismatching entry: (re)build it under a temporary name, then rename.
    const std::string tag = std::to_string(::getpid());
    const std::string srcPath = stem + ".c";
    const std::string tmpLib = stem + "." + tag + ".tmp.so";
    const std::string logPath = stem + ".log";
    {
        std::ofstream out(srcPath);
        out << source << "\nconst char* ct_source_hash(void) { return \"" << hash << "\"; }\n";
        if (!out)
            throw ct::Error("JIT cache: cannot write '" + srcPath + "'");
    }
    const std::string cc = compilerOf(settings);
    const int status = run(
        {cc, settings.optimization, "-fPIC", "-shared", "-std=c99", "-o", tmpLib, srcPath, "-lm"},
        logPath);
    if (status != 0) {
        std::remove(tmpLib.c_str());
        throw ct::Error("JIT: '" + cc + "' failed (exit " + std::to_string(status) + ") on '" +
                        srcPath + "':\n" + readFile(logPath, 2000));
    }
    if (std::rename(tmpLib.c_str(), libPath.c_str()) != 0)
        throw ct::Error("JIT cache: cannot move the library to '" + libPath +
                        "': " + std::strerror(errno));
    std::string why;
    handle = tryLoad(libPath, hash, &why);
    if (!handle)
        throw ct::Error("JIT: the compiled library '" + libPath + "' does not load: " + why);
    return std::shared_ptr<JitLibrary>(new JitLibrary(handle, libPath));
}

}  // namespace codegen
}  // namespace core
}  // namespace ct
