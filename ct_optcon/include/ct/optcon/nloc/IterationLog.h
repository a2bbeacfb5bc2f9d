#pragma once

#include <string>
#include <vector>

namespace ct {
namespace optcon {

//! What one iteration did and how long each phase took (seconds).
struct IterationRecord {
    int iteration = 0;
    double cost = 0.0, merit = 0.0, defectNorm = 0.0, alpha = 0.0;
    int lineSearchSteps = 0;
    double timeRollout = 0.0, timeLinearization = 0.0, timeLQSolve = 0.0, timeLineSearch = 0.0;
    //! The merit weight rho of the iteration: merit = cost + rho (defectNorm +
    //! constraintViolation).
    double rho = 0.0;
    //! sum of the constraint violations (0 for problems without constraints).
    double constraintViolation = 0.0;
};

/**
 * @brief The per-iteration log of a solver: a bounded list of IterationRecords (the oldest is
 * dropped when it is full, so that long MPC runs never reallocate) and the summary table, one
 * row per iteration (cost, merit, rho, defects, step, line-search trials, phase times).
 * Usage: `IterationLog log; log.reserve(maxIterations + 1); log.push(record);
 * std::cout << log.table();`
 */
class IterationLog {
public:
    //! Room for `capacity` records (at least one); the log is cleared.
    void reserve(int capacity);
    void clear() { records_.clear(); }
    //! Appends a record; when the log is full the oldest record goes first (no allocation).
    void push(const IterationRecord& record);
    const std::vector<IterationRecord>& records() const { return records_; }
    //! The column header and one row per record. A column of constraint violations appears
    //! when any record has one.
    std::string table() const;

private:
    std::vector<IterationRecord> records_;
};

}  // namespace optcon
}  // namespace ct
