#include "ct/core/types/TrajectoryCsvWriter.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace ct {
namespace core {

TrajectoryCsvWriter::TrajectoryCsvWriter(const TimeArray& times) : times_(times) {
    if (times_.empty())
        throw ct::Error("TrajectoryCsvWriter: the time array is empty");
}

void TrajectoryCsvWriter::addColumns(const std::string& prefix, std::size_t width, std::size_t rows,
                                     const std::vector<std::string>& names,
                                     const std::vector<double>& rowMajor) {
    const std::size_t n = times_.size();
    if (rows != n && rows + 1 != n) {
        std::ostringstream os;
        os << "TrajectoryCsvWriter::add(" << prefix << "): " << rows << " entries, expected " << n
           << " (one per time) or " << n - 1 << " (one per interval)";
        throw ct::Error(os.str());
    }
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
    std::ofstream out(path);
    if (!out) {
        throw ct::Error("TrajectoryCsvWriter::write: cannot open '" + path +
                        "' for writing: " + std::strerror(errno));
    }
    out << "t";
    for (const auto& h : headers_)
        out << "," << h;
    out << "\n" << std::setprecision(12);
    for (std::size_t r = 0; r < times_.size(); ++r) {
        out << times_[r];
        for (const auto& col : columns_)
            out << "," << col[r];
        out << "\n";
    }
    if (!out)
        throw ct::Error("TrajectoryCsvWriter::write: writing '" + path + "' failed");
}

}  // namespace core
}  // namespace ct
