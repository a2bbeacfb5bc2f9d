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

// The cache folder, opened once without following a symbolic link and checked through that
// descriptor; every later file operation goes through it (openat, renameat, unlinkat), and paths
// handed to the compiler and the loader name it as /proc/<pid>/fd/<fd>, so that swapping the
// folder's path for a link after the check changes nothing.
class CacheDir {
public:
    explicit CacheDir(const std::string& dir) : dir_(dir) {
        fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (fd_ < 0) {
            const int error = errno;
            struct stat st;
            if (::lstat(dir.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
                throw ct::Error("JIT cache: '" + dir +
                                "' is a symbolic link; refusing to load code through it");
            if (error == ENOTDIR)
                throw ct::Error("JIT cache: '" + dir + "' is not a folder");
            throw ct::Error("JIT cache: cannot access '" + dir + "': " + std::strerror(error));
        }
        struct stat st;
        if (::fstat(fd_, &st) != 0 || !S_ISDIR(st.st_mode)) {
            close();
            throw ct::Error("JIT cache: '" + dir + "' is not a folder");
        }
        const std::string quoted = "'" + dir + "'";
        std::string problem;
        if (st.st_uid != ::geteuid())
            problem = quoted + " belongs to another user; refusing to load code from it";
        else if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0)
            problem = "others can write to " + quoted +
                      "; refusing to load code from it (chmod 700 it, or set CT_CACHE_DIR)";
        else if ((st.st_mode & S_IWUSR) == 0 || ::faccessat(fd_, ".", W_OK, 0) != 0)
            problem = quoted + " is not writable";
        if (!problem.empty()) {
            close();
            throw ct::Error("JIT cache: " + problem);
        }
    }
    ~CacheDir() { close(); }
    CacheDir(const CacheDir&) = delete;
    CacheDir& operator=(const CacheDir&) = delete;

    int fd() const { return fd_; }
    const std::string& path() const { return dir_; }
    //! A path to `name` in this folder that resolves through the checked descriptor.
    std::string pinned(const std::string& name) const {
        return "/proc/" + std::to_string(::getpid()) + "/fd/" + std::to_string(fd_) + "/" + name;
    }

private:
    void close() {
        if (fd_ >= 0)
            ::close(fd_);
        fd_ = -1;
    }
    std::string dir_;
    int fd_ = -1;
};

// Writes `text` to a new file `name` in the folder (O_EXCL: never into someone else's file).
void writeNewFile(const CacheDir& dir, const std::string& name, const std::string& text) {
    const int fd = ::openat(dir.fd(), name.c_str(),
                            O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0)
        throw ct::Error("JIT cache: cannot write '" + dir.path() + "/" + name +
                        "': " + std::strerror(errno));
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            const int error = errno;
            ::close(fd);
            ::unlinkat(dir.fd(), name.c_str(), 0);
            throw ct::Error("JIT cache: cannot write '" + dir.path() + "/" + name +
                            "': " + std::strerror(error));
        }
        done += static_cast<std::size_t>(n);
    }
    ::close(fd);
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

// Loads the library `name` of the folder and checks its recorded hash; nullptr if it is missing,
// does not load or does not match, with the reason in `why` (the loader's own message when
// dlopen failed). The file must be a regular file of this user, not a link, and the loader is
// given its path through the checked folder's descriptor, so what is loaded is a file of that
// folder, which only this user can write into. (Another process of this user may rename an
// identical build over it meanwhile: the recorded hash says it is the same code. A path of the
// file's own descriptor would not do: the loader caches names, and descriptor numbers are reused.)
void* tryLoad(const CacheDir& dir, const std::string& name, const std::string& hash,
              std::string* why = nullptr) {
    auto fail = [&](const std::string& reason) -> void* {
        if (why)
            *why = reason;
        return nullptr;
    };
    const int fd = ::openat(dir.fd(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return fail(errno == ELOOP ? "it is a symbolic link" : "it is not readable");
    struct stat checked;
    const bool ok =
        ::fstat(fd, &checked) == 0 && S_ISREG(checked.st_mode) && checked.st_uid == ::geteuid();
    ::close(fd);
    if (!ok)
        return fail("it is not a regular file of this user");
    void* handle = ::dlopen(dir.pinned(name).c_str(), RTLD_NOW | RTLD_LOCAL);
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
    const std::string dirPath = settings.cacheDir.empty() ? defaultCacheDir() : settings.cacheDir;
    makeDirectories(dirPath);
    const CacheDir dir(dirPath);
    const std::string hash = hashOf(source, settings);
    const std::string stem = name + "-" + hash;
    const std::string libName = stem + ".so";
    const std::string libPath = dirPath + "/" + libName;

    std::lock_guard<std::mutex> lock(g_compileMutex);
    void* handle = tryLoad(dir, libName, hash);
    if (handle)
        return std::shared_ptr<JitLibrary>(new JitLibrary(handle, libPath));

    // Miss, or a corrupt / mismatching entry: build it under names of this process's own (other
    // processes may build the same entry at the same time), then rename the results into place.
    static std::atomic<unsigned> counter{0};
    const std::string tag =
        "." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1)) + ".tmp";
    const std::string tmpSrc = stem + tag + ".c", tmpLib = stem + tag + ".so",
                      tmpLog = stem + tag + ".log";
    const auto removeTemporaries = [&] {
        for (const std::string* f : {&tmpSrc, &tmpLib, &tmpLog})
            ::unlinkat(dir.fd(), f->c_str(), 0);
    };
    writeNewFile(dir, tmpSrc,
                 source + "\nconst char* ct_source_hash(void) { return \"" + hash + "\"; }\n");
    const std::string cc = compilerOf(settings);
    int status = 0;
    try {
        status = run({cc, settings.optimization, "-fPIC", "-shared", "-std=c99", "-o",
                      dir.pinned(tmpLib), dir.pinned(tmpSrc), "-lm"},
                     dir.pinned(tmpLog));
    } catch (...) {
        removeTemporaries();
        throw;
    }
    if (status != 0) {
        const std::string log = readFile(dir.pinned(tmpLog), 2000);
        // The source stays for reading the compiler's complaint against.
        ::renameat(dir.fd(), tmpSrc.c_str(), dir.fd(), (stem + ".c").c_str());
        removeTemporaries();
        throw ct::Error("JIT: '" + cc + "' failed (exit " + std::to_string(status) + ") on '" +
                        libPath + "' (source " + dirPath + "/" + stem + ".c):\n" + log);
    }
    ::unlinkat(dir.fd(), tmpLog.c_str(), 0);
    ::fchmodat(dir.fd(), tmpLib.c_str(), 0700, 0);  // whatever the umask left
    // The source stays next to the library for reading; both renames are atomic.
    if (::renameat(dir.fd(), tmpSrc.c_str(), dir.fd(), (stem + ".c").c_str()) != 0 ||
        ::renameat(dir.fd(), tmpLib.c_str(), dir.fd(), libName.c_str()) != 0) {
        const int error = errno;
        removeTemporaries();
        throw ct::Error("JIT cache: cannot move the library to '" + libPath +
                        "': " + std::strerror(error));
    }
    std::string why;
    handle = tryLoad(dir, libName, hash, &why);
    if (!handle)
        throw ct::Error("JIT: the compiled library '" + libPath + "' does not load: " + why);
    return std::shared_ptr<JitLibrary>(new JitLibrary(handle, libPath));
}

}  // namespace codegen
}  // namespace core
}  // namespace ct
