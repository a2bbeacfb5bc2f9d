#include "ct/core/types/TrajectoryCsvWriter.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>

namespace ct {
namespace core {

namespace {
// Writes all of `text` to `fd`; false (with errno set) if the disk is full or the write fails.
bool writeAll(int fd, const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}
}  // namespace

TrajectoryCsvWriter::TrajectoryCsvWriter(const TimeArray& times) : times_(times) {
    if (times_.empty())
        throw ct::Error("TrajectoryCsvWriter: the time array is empty");
}

void TrajectoryCsvWriter::throwEntrySizeMismatch(const std::string& prefix, std::size_t entry,
                                                 std::size_t size, std::size_t expected) {
    std::ostringstream os;
    os << "TrajectoryCsvWriter::add(" << prefix << "): entry " << entry << " has " << size
       << " coefficients, entry 0 has " << expected;
    throw ct::Error(os.str());
}

void TrajectoryCsvWriter::addColumns(const std::string& prefix, std::size_t width, std::size_t rows,
                                     const std::vector<std::string>& names,
                                     const std::vector<double>& rowMajor) {
    const std::size_t n = times_.size();
    if (rows == 0 || (rows != n && rows + 1 != n)) {
        std::ostringstream os;
        os << "TrajectoryCsvWriter::add(" << prefix << "): " << rows << " entries, expected " << n
           << (n > 1 ? " (one per time) or " + std::to_string(n - 1) + " (one per interval)"
                     : std::string(" (one per time)"));
        throw ct::Error(os.str());
    }
    if (rowMajor.size() != rows * width)  // add() checks each entry; this guards the indexing
        throw ct::Error("TrajectoryCsvWriter::add(" + prefix + "): entries of unequal size");
    if (!names.empty() && names.size() != width) {
        std::ostringstream os;
        os << "TrajectoryCsvWriter::add(" << prefix << "): " << names.size() << " names for "
           << width << " columns";
        throw ct::Error(os.str());
    }
    for (std::size_t c = 0; c < width; ++c) {
        headers_.push_back(names.empty() ? (width == 1 ? prefix : prefix + std::to_string(c))
                                         : names[c]);
        std::vector<double> column(n);
        for (std::size_t r = 0; r < n; ++r) {
            const std::size_t src = r < rows ? r : rows - 1;
            column[r] = rowMajor[src * width + c];
        }
        columns_.push_back(std::move(column));
    }
}

void TrajectoryCsvWriter::write(const std::string& path) const {
    // A name of our own next to the target (same file system, so the rename is atomic); O_EXCL
    // so that two writers never share one, the mode left to the umask as for any new file.
    static std::atomic<unsigned> counter{0};
    const std::string temp =
        path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        throw ct::Error("TrajectoryCsvWriter::write: cannot open '" + path +
                        "' for writing: " + std::strerror(errno));
    }
    const auto fail = [&](int error) {
        ::close(fd);
        std::remove(temp.c_str());
        throw ct::Error("TrajectoryCsvWriter::write: writing '" + path +
                        "' failed: " + std::strerror(error) + "; the file was left as it was");
    };
    std::ostringstream out;
    out << std::setprecision(12) << "t";
    for (const auto& h : headers_)
        out << "," << h;
    out << "\n";
    for (std::size_t r = 0; r < times_.size(); ++r) {
        out << times_[r];
        for (const auto& col : columns_)
            out << "," << col[r];
        out << "\n";
        if (out.tellp() > (1 << 20) || r + 1 == times_.size()) {
            if (!writeAll(fd, out.str()))
                fail(errno);
            out.str("");
        }
    }
    if (::fsync(fd) != 0 && errno != EINVAL)  // delayed write errors surface here or at close
        fail(errno);
    if (::close(fd) != 0) {
        const int error = errno;
        std::remove(temp.c_str());
        throw ct::Error("TrajectoryCsvWriter::write: writing '" + path +
                        "' failed: " + std::strerror(error) + "; the file was left as it was");
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        std::remove(temp.c_str());
        throw ct::Error("TrajectoryCsvWriter::write: cannot replace '" + path +
                        "': " + std::strerror(error));
    }
}

}  // namespace core
}  // namespace ct
