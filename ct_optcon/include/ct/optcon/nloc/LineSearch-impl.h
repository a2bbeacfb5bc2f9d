#pragma once

#include <iostream>
#include <limits>

namespace ct {
namespace optcon {

inline bool LineSearch::accepts(double phi, double phi0, double dphi, double alpha, int i) const {
    using TYPE = LineSearchSettings::TYPE;
    const double c = settings_.armijo_parameter;
    const bool decrease = phi < phi0;
    const bool armijo = dphi < 0.0 ? phi <= phi0 + c * alpha * dphi : decrease;
    switch (settings_.type) {
        case TYPE::NONE:
            return true;
        case TYPE::SIMPLE:
            return decrease;
        case TYPE::ARMIJO:
            return armijo;
        case TYPE::GOLDSTEIN:
            return armijo && (i == 0 || dphi >= 0.0 || phi >= phi0 + (1.0 - c) * alpha * dphi);
    }
    return false;
}

template <typename Trial>
LineSearchResult LineSearch::run(double phi0, double dphi, Trial& trial) const {
    LineSearchResult r;
    r.merit = r.firstMerit = phi0;
    const int maxTrials =
        settings_.type == LineSearchSettings::TYPE::NONE ? 1 : settings_.maxIterations;
    double alpha = settings_.alpha_0;
    int i = 0;
    for (; i < maxTrials; ++i) {
        double phi = 0.0;
        const bool ok = trial(alpha, i, phi);
        if (!ok)
            phi = std::numeric_limits<double>::infinity();
        if (i == 0)
            r.firstMerit = phi;
        if (ok) {
            r.anyFinite = true;
            const bool accept = accepts(phi, phi0, dphi, alpha, i);
            if (settings_.debugPrint)
                std::cout << "line search: alpha " << alpha << ", merit " << phi << " (was " << phi0
                          << ")" << (accept ? " accepted" : "") << "\n";
            if (accept) {
                r.accepted = true;
                r.alpha = alpha;
                r.merit = phi;
                r.trials = i + 1;
                return r;
            }
        }
        alpha *= settings_.n_alpha;
    }
    r.trials = i;
    return r;
}

}  // namespace optcon
}  // namespace ct
