#include <ct/optcon/nloc/IterationLog.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace ct {
namespace optcon {

void IterationLog::reserve(int capacity) {
    records_.clear();
    records_.reserve(static_cast<std::size_t>(std::max(capacity, 1)));
}

void IterationLog::push(const IterationRecord& record) {
    if (records_.capacity() == 0)
        records_.reserve(1);
    if (records_.size() == records_.capacity())
        records_.erase(records_.begin());
    records_.push_back(record);
}

std::string IterationLog::table() const {
    const bool constrained =
        std::any_of(records_.begin(), records_.end(),
                    [](const IterationRecord& r) { return r.constraintViolation != 0.0; });
    std::ostringstream os;
    os << " iter          cost         merit       rho    defects";
    if (constrained)
        os << "  violation";
    os << "    alpha  ls   rollout[ms]  lin[ms]   lq[ms]  search[ms]\n";
    for (const auto& r : records_) {
        os << std::setw(5) << r.iteration << std::setw(14) << std::setprecision(7) << r.cost
           << std::setw(14) << r.merit << std::setw(10) << std::setprecision(3) << r.rho
           << std::setw(11) << r.defectNorm;
        if (constrained)
            os << std::setw(11) << r.constraintViolation;
        os << std::setw(9) << std::setprecision(3) << r.alpha << std::setw(4) << r.lineSearchSteps
           << std::fixed << std::setprecision(3) << std::setw(14) << 1e3 * r.timeRollout
           << std::setw(9) << 1e3 * r.timeLinearization << std::setw(9) << 1e3 * r.timeLQSolve
           << std::setw(12) << 1e3 * r.timeLineSearch << std::defaultfloat << "\n";
    }
    return os.str();
}

}  // namespace optcon
}  // namespace ct
