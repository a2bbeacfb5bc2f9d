#pragma once

#include <Eigen/Core>
#include <string>
#include <type_traits>
#include <vector>

#include "DiscreteArray.h"
#include "DiscreteTrajectoryBase.h"
#include "TimeArray.h"

namespace ct {
namespace core {

/**
 * @brief Writes trajectories that share a time axis into one CSV file, one row per sample.
 *
 * Columns: `t`, then every coefficient of every added array (vectors flatten to prefix0, prefix1,
 * ... unless names are given). Control arrays may have one entry fewer than the time axis; their
 * last value is repeated in the last row, as a zero-order hold would. Usage:
 * `TrajectoryCsvWriter w(ts); w.add("x", xs, {"pos", "vel"}); w.add("u", us); w.write("out.csv");`
 */
class TrajectoryCsvWriter {
public:
    explicit TrajectoryCsvWriter(const TimeArray& times);

    //! Adds the coefficients of each entry of values as columns.
    template <typename T>
    void add(const std::string& prefix, const DiscreteArray<T>& values,
             const std::vector<std::string>& names = {});

    //! Adds a trajectory sampled at this writer's times (interpolating as the trajectory does).
    template <typename T>
    void addSampled(const std::string& prefix, const DiscreteTrajectoryBase<T, double>& traj,
                    const std::vector<std::string>& names = {});

    //! Writes the file: into a temporary file next to it, renamed over `path` only when every
    //! byte was written, so a full disk or a crash leaves the old file; throws ct::Error naming
    //! the path if it cannot be written.
    void write(const std::string& path) const;

    std::size_t numColumns() const { return columns_.size() + 1; }

private:
    [[noreturn]] static void throwEntrySizeMismatch(const std::string& prefix, std::size_t entry,
                                                    std::size_t size, std::size_t expected);
    void addColumns(const std::string& prefix, std::size_t width, std::size_t rows,
                    const std::vector<std::string>& names, const std::vector<double>& rowMajor);

    TimeArray times_;
    std::vector<std::string> headers_;
    std::vector<std::vector<double>> columns_;
};

template <typename T>
void TrajectoryCsvWriter::add(const std::string& prefix, const DiscreteArray<T>& values,
                              const std::vector<std::string>& names) {
    std::vector<double> flat;
    std::size_t width = 0;
    for (std::size_t k = 0; k < values.size(); ++k) {
        const auto& v = values[k];
        if constexpr (std::is_arithmetic<T>::value) {
            width = 1;
            flat.push_back(static_cast<double>(v));
        } else {
            if (k == 0)
                width = static_cast<std::size_t>(v.size());
            else if (static_cast<std::size_t>(v.size()) != width)
                throwEntrySizeMismatch(prefix, k, static_cast<std::size_t>(v.size()), width);
            for (Eigen::Index i = 0; i < v.size(); ++i)
                flat.push_back(static_cast<double>(v(i)));
        }
    }
    addColumns(prefix, width, values.size(), names, flat);
}

template <typename T>
void TrajectoryCsvWriter::addSampled(const std::string& prefix,
                                     const DiscreteTrajectoryBase<T, double>& traj,
                                     const std::vector<std::string>& names) {
    DiscreteArray<T> sampled;
    sampled.reserve(times_.size());
    for (double t : times_)
        sampled.push_back(traj.eval(t));
    add(prefix, sampled, names);
}

}  // namespace core
}  // namespace ct
