#pragma once

#include <iostream>
#include <type_traits>

#include <string>

#include "DiscreteArray.h"
#include "InterpolationType.h"
#include "TimeArray.h"

namespace ct {
namespace core {

/**
 * @brief A timed series of values (t_k, d_k) that can be evaluated at any time by interpolation.
 *
 * eval(t) returns d_k (ZOH) or the linear blend of d_k and d_{k+1} (LIN), with t_k <= t <= t_{k+1}.
 * Outside [t_0, t_K] it throws, unless extrapolation is enabled, which holds the boundary value.
 * Usage: `StateTrajectory<2> traj(ts, xs, LIN); StateVector<2> x = traj.eval(0.35);`
 */
template <typename T, typename SCALAR = double>
class DiscreteTrajectoryBase {
public:
    using value_type = T;
    using DataArray = DiscreteArray<T>;
    using Times = tpl::TimeArray<SCALAR>;

    explicit DiscreteTrajectoryBase(InterpolationType type = ZOH);
    //! Samples d_k at times t_k; both arrays have the same length, times strictly increasing.
    DiscreteTrajectoryBase(const Times& times, const DataArray& data, InterpolationType type = ZOH);
    //! Equidistant samples d_k at t0 + k dt.
    DiscreteTrajectoryBase(const DataArray& data, const SCALAR& dt, const SCALAR& t0 = SCALAR(0),
                           InterpolationType type = ZOH);

    //! The interpolated value at t. Allocates for dynamic-size T; use eval(t, out) in hot loops.
    T eval(const SCALAR& t) const;
    //! Writes the interpolated value at t into out (no allocation when out is already sized).
    void eval(const SCALAR& t, T& out) const;

    //! Appends a sample; with timeIsAbsolute == false, t is relative to the current final time.
    void push_back(const T& data, const SCALAR& t, bool timeIsAbsolute = true);
    void clear();

    std::size_t size() const { return data_.size(); }
    bool empty() const { return data_.empty(); }
    T& operator[](std::size_t k) { return data_[k]; }
    const T& operator[](std::size_t k) const { return data_[k]; }
    const T& front() const { return data_.front(); }
    const T& back() const { return data_.back(); }

    const DataArray& getDataArray() const { return data_; }
    DataArray& getDataArray() { return data_; }
    const Times& getTimeArray() const { return time_; }
    //! Replaces data and times together (checked like the constructor).
    void setData(const Times& times, const DataArray& data);
    //! The samples `data` at t0 + k dt, in this trajectory's storage: no allocation when the
    //! number and sizes of the samples are unchanged (a policy refreshed every MPC cycle).
    void setUniformData(const DataArray& data, const SCALAR& dt, const SCALAR& t0 = SCALAR(0));

    //! Writes "t: value" per sample, one line each (the original's print()).
    void print(std::ostream& os = std::cout) const {
        for (std::size_t k = 0; k < data_.size(); ++k) {
            os << time_[k] << ":";
            if constexpr (std::is_arithmetic<T>::value)
                os << " " << data_[k];
            else
                for (Eigen::Index i = 0; i < data_[k].size(); ++i)
                    os << " " << data_[k](i);
            os << "\n";
        }
    }

    SCALAR startTime() const { return time_.startTime(); }
    SCALAR finalTime() const { return time_.finalTime(); }
    //! Moves the time axis by dt.
    void shiftTime(const SCALAR& dt) { time_.shift(dt); }

    void setInterpolationType(InterpolationType type) { type_ = type; }
    InterpolationType getInterpolationType() const { return type_; }
    //! With extrapolation, times outside the range get the boundary value instead of an exception.
    void setExtrapolation(bool enabled) { extrapolate_ = enabled; }
    bool getExtrapolation() const { return extrapolate_; }

private:
    void verify(const char* where) const;

    Times time_;
    DataArray data_;
    InterpolationType type_;
    bool extrapolate_ = false;
};

}  // namespace core
}  // namespace ct

#include "DiscreteTrajectoryBase-impl.h"

// Compiled once in libct_core (src/Instantiations.cpp).
namespace ct {
namespace core {
extern template class DiscreteTrajectoryBase<Eigen::VectorXd, double>;
}
}  // namespace ct
