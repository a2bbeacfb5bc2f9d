#include <ct/core/common/Error.h>
#include <ct/core/common/ReadFile.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ct {
namespace core {

namespace {
class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    ~Descriptor() {
        if (fd_ >= 0)
            ::close(fd_);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

std::string sizeText(std::size_t bytes) {
    return bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MB"
                               : std::to_string(bytes) + " bytes";
}
}  // namespace

std::string readRegularFile(const std::string& path, std::size_t maxBytes,
                            const std::string& where) {
    const std::string quoted = "'" + path + "'";
    Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    if (fd.get() < 0)
        throw ct::Error(where + ": cannot open " + quoted);
    struct stat st;
    if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode))
        throw ct::Error(where + ": " + quoted + " is not a regular file");
    const auto tooLarge = [&] {
        return ct::Error(where + ": " + quoted + " is larger than " + sizeText(maxBytes));
    };
    if (static_cast<std::size_t>(st.st_size) > maxBytes)
        throw tooLarge();
    std::string text;
    text.reserve(static_cast<std::size_t>(st.st_size));
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
        if (n < 0)
            throw ct::Error(where + ": cannot read " + quoted);
        if (n == 0)
            return text;
        text.append(buffer, static_cast<std::size_t>(n));
        if (text.size() > maxBytes)  // it grew while being read
            throw tooLarge();
    }
}

}  // namespace core
}  // namespace ct
