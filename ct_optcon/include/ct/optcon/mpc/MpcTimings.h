#pragma once

#include <string>
#include <vector>

namespace ct {
namespace optcon {

/**
 * @brief Timing statistics of MPC cycles: preparation, feedback and total times (seconds),
 * percentiles and missed deadlines.
 *
 * A cycle misses its deadline when prepare + feedback exceeds the deadline (when one is set).
 * Every cycle is kept; room for kReservedCycles is reserved up front, so recording allocates
 * nothing before that (and then once per doubling).
 * Usage: `timings.record(prep, feedback); timings.percentile(0.99);`
 */
class MpcTimings {
public:
    static constexpr std::size_t kReservedCycles = 4096;
    explicit MpcTimings(double deadlineSeconds = 0.0) : deadline_(deadlineSeconds) {
        for (auto* v : {&prepare_, &feedback_, &total_})
            v->reserve(kReservedCycles);
    }
    void record(double prepareSeconds, double feedbackSeconds);
    void clear();

    int numCycles() const { return int(total_.size()); }
    int missedDeadlines() const { return missed_; }
    //! The p-quantile (p in [0, 1], nearest rank) of the total cycle time; 0 without cycles.
    double percentile(double p) const;
    double percentilePrepare(double p) const;
    double percentileFeedback(double p) const;
    const std::vector<double>& totalTimes() const { return total_; }
    std::string summary() const;

private:
    static double quantile(std::vector<double> values, double p);

    double deadline_;
    int missed_ = 0;
    std::vector<double> prepare_, feedback_, total_;
};

}  // namespace optcon
}  // namespace ct
