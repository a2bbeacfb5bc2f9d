#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace ct {
namespace core {
namespace codegen {

/**
 * @brief A shared library loaded with dlopen, closed when the last owner lets go.
 *
 * Usage: `auto f = reinterpret_cast<Fn>(library->symbol("f_jacobian"));`
 */
class JitLibrary {
public:
    ~JitLibrary();
    JitLibrary(const JitLibrary&) = delete;
    JitLibrary& operator=(const JitLibrary&) = delete;

    //! The address of an exported symbol; throws a ct::Error naming it and the library if absent.
    void* symbol(const std::string& name) const;
    const std::string& path() const { return path_; }

private:
    friend class JitCompiler;
    JitLibrary(void* handle, std::string path) : handle_(handle), path_(std::move(path)) {}
    void* handle_;
    std::string path_;
};

//! How generated C is compiled: compiler (default $CT_CC, else cc), flags, cache folder.
struct JitSettings {
    std::string compiler;  //!< empty: $CT_CC or "cc"
    std::string optimization =
        "-O1";             //!< -O1 ran as fast as -O3 on derivative chains, compiling faster
    std::string cacheDir;  //!< empty: JitCompiler::defaultCacheDir()
};

/**
 * @brief Compiles generated C into a shared library and loads it, through a per-user disk cache.
 *
 * The cache key is a hash of the source, the compiler and the flags. A cached library is used
 * only if it loads and reports the expected source hash (symbol `ct_source_hash`); a corrupt or
 * mismatching one is rebuilt. The cache folder ($CT_CACHE_DIR, else $XDG_CACHE_HOME/ct, else
 * ~/.cache/ct) is created with mode 0700 and refused if another user owns it or others can write
 * to it. A missing compiler, a failed compile and an unwritable cache each throw a ct::Error that
 * says which and where. Usage: `auto lib = JitCompiler::compile("f", source);`
 */
class JitCompiler {
public:
    static std::shared_ptr<JitLibrary> compile(const std::string& name, const std::string& source,
                                               const JitSettings& settings = JitSettings());
    static std::string defaultCacheDir();
    //! How many times the C compiler was run in this process (cache hits do not count).
    static std::size_t compilerInvocations();
    //! The hash that names a cache entry (source, compiler and flags).
    static std::string hashOf(const std::string& source, const JitSettings& settings);
};

}  // namespace codegen
}  // namespace core
}  // namespace ct
