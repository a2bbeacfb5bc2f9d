#include <ct/core/common/Error.h>
#include <ct/optcon/lq/RiccatiIPMSettings.h>

#include <cmath>
#include <sstream>

namespace ct {
namespace optcon {

std::string toString(IPMStatus status) {
    switch (status) {
        case IPMStatus::NOT_SOLVED:
            return "not solved";
        case IPMStatus::CONVERGED:
            return "converged";
        case IPMStatus::MAX_ITERATIONS:
            return "maximum iterations";
        case IPMStatus::INFEASIBLE:
            return "infeasible";
        case IPMStatus::NUMERICAL_FAILURE:
            return "numerical failure";
    }
    return "unknown";
}

void RiccatiIPMSettings::validate() const {
    auto positive = [](double v, const char* name) {
        if (!(v > 0.0) || !std::isfinite(v)) {
            std::ostringstream os;
            os << "RiccatiIPMSettings: " << name << " must be finite and > 0, got " << v;
            throw ct::Error(os.str());
        }
    };
    if (maxIterations < 1)
        throw ct::Error("RiccatiIPMSettings: maxIterations must be >= 1, got " +
                        std::to_string(maxIterations));
    positive(tolStationarity, "tolStationarity");
    positive(tolEquality, "tolEquality");
    positive(tolInequality, "tolInequality");
    positive(tolComplementarity, "tolComplementarity");
    positive(warmStartFloor, "warmStartFloor");
    positive(initialValue, "initialValue");
    positive(infeasibilityMultiplier, "infeasibilityMultiplier");
    if (!(fractionToBoundary > 0.0 && fractionToBoundary < 1.0)) {
        std::ostringstream os;
        os << "RiccatiIPMSettings: fractionToBoundary must be in (0, 1), got "
           << fractionToBoundary;
        throw ct::Error(os.str());
    }
}

}  // namespace optcon
}  // namespace ct
