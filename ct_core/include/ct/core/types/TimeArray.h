#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>

#include "../common/Checks.h"
#include "DiscreteArray.h"

namespace ct {
namespace core {
namespace tpl {

/**
 * @brief A strictly increasing sequence of sample times t_0 < t_1 < ... < t_{K}.
 *
 * Built from explicit times or from (dt, n, t0), giving t_k = t0 + k dt.
 * Usage: `tpl::TimeArray<double> ts(0.01, 101);  // 0, 0.01, ..., 1.0`
 */
template <typename SCALAR = double>
class TimeArray : public DiscreteArray<SCALAR> {
public:
    using Base = DiscreteArray<SCALAR>;
    using Base::Base;

    TimeArray() = default;

    //! n equidistant samples t_k = t0 + k dt, k = 0..n-1.
    TimeArray(const SCALAR& dt, std::size_t n, const SCALAR& t0 = SCALAR(0)) {
        checkPositiveFinite(dt, "TimeArray(dt, n, t0)", "dt");
        this->resize(n);
        for (std::size_t k = 0; k < n; ++k)
            (*this)[k] = t0 + SCALAR(double(k)) * dt;
    }

    const SCALAR& startTime() const {
        requireNonEmpty("startTime");
        return this->front();
    }
    const SCALAR& finalTime() const {
        requireNonEmpty("finalTime");
        return this->back();
    }
    SCALAR duration() const { return finalTime() - startTime(); }

    /**
     * @brief The index k of the interval [t_k, t_{k+1}) that holds t, clamped to [0, size-1].
     *
     * Binary search, O(log K). A time equal to the last sample returns the last index.
     */
    std::size_t findIndex(const SCALAR& t) const {
        requireNonEmpty("findIndex");
        auto it = std::upper_bound(this->begin(), this->end(), t);
        if (it == this->begin())
            return 0;
        return static_cast<std::size_t>(std::distance(this->begin(), it) - 1);
    }

    //! Adds dt to every sample (moves the whole time axis).
    void shift(const SCALAR& dt) { this->addOffset(dt); }

    //! Throws unless the samples are strictly increasing and finite.
    void verifyIncreasing(const char* where) const {
        for (std::size_t k = 0; k < this->size(); ++k) {
            if (!ScalarTraits<SCALAR>::isFinite((*this)[k]) ||
                (k > 0 && !((*this)[k] > (*this)[k - 1]))) {
                std::ostringstream os;
                os << where << ": time samples must be finite and strictly increasing; sample " << k
                   << " is " << ScalarTraits<SCALAR>::toDouble((*this)[k]);
                throw ct::Error(os.str());
            }
        }
    }

private:
    void requireNonEmpty(const char* what) const {
        if (this->empty())
            throw ct::Error(std::string("TimeArray::") + what + ": the array is empty");
    }
};

}  // namespace tpl

using TimeArray = tpl::TimeArray<double>;
//! A time in seconds (the original toolbox's name).
using Time = double;

}  // namespace core
}  // namespace ct
