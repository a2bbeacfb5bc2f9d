#include <ct/core/common/Error.h>
#include <ct/optcon/mpc/MpcTimeHorizon.h>
#include <ct/optcon/mpc/MpcTimings.h>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace ct {
namespace optcon {

double mpcTimeHorizon(const mpc_settings& s, double T0, double t0, double t) {
    const double elapsed = t - t0;
    switch (s.mpc_mode) {
        case FIXED_FINAL_TIME:
            return T0 - elapsed;
        case CONSTANT_RECEDING_HORIZON:
            return T0;
        case FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON:
            return std::max(T0 - elapsed, s.minimumTimeHorizonMpc_);
        case RECEDING_HORIZON_WITH_FIXED_FINAL_TIME:
            return elapsed <= s.minimumTimeHorizonMpc_ ? T0
                                                       : T0 - (elapsed - s.minimumTimeHorizonMpc_);
    }
    throw ct::Error("mpcTimeHorizon: unknown mpc_mode");
}

void MpcTimings::record(double prepareSeconds, double feedbackSeconds) {
    prepare_.push_back(prepareSeconds);
    feedback_.push_back(feedbackSeconds);
    total_.push_back(prepareSeconds + feedbackSeconds);
    if (deadline_ > 0.0 && prepareSeconds + feedbackSeconds > deadline_)
        ++missed_;
}

void MpcTimings::clear() {
    prepare_.clear();
    feedback_.clear();
    total_.clear();
    missed_ = 0;
}

double MpcTimings::quantile(std::vector<double> values, double p) {
    if (values.empty())
        return 0.0;
    if (!(p >= 0.0 && p <= 1.0))
        throw ct::Error("MpcTimings: percentile must be in [0, 1]");
    const std::size_t rank = std::min(
        values.size() - 1, std::size_t(std::ceil(p * double(values.size()))) - (p > 0.0 ? 1 : 0));
    std::nth_element(values.begin(), values.begin() + long(rank), values.end());
    return values[rank];
}

double MpcTimings::percentile(double p) const {
    return quantile(total_, p);
}
double MpcTimings::percentilePrepare(double p) const {
    return quantile(prepare_, p);
}
double MpcTimings::percentileFeedback(double p) const {
    return quantile(feedback_, p);
}

std::string MpcTimings::summary() const {
    std::ostringstream os;
    os.precision(3);
    os << std::fixed;
    os << "MPC cycles: " << numCycles();
    if (numCycles() > 0) {
        const double med = percentile(0.5), p99 = percentile(0.99);
        os << "; cycle time median " << med * 1e3 << " ms (" << (med > 0 ? 1.0 / med : 0.0)
           << " Hz), p99 " << p99 * 1e3 << " ms; prepare median " << percentilePrepare(0.5) * 1e3
           << " ms, feedback median " << percentileFeedback(0.5) * 1e3 << " ms";
    }
    if (deadline_ > 0.0)
        os << "; missed deadlines (" << deadline_ * 1e3 << " ms): " << missed_;
    return os.str();
}

}  // namespace optcon
}  // namespace ct
