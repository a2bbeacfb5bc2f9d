#pragma once

#include <cmath>
#include <sstream>

namespace ct {
namespace core {

template <typename T, typename SCALAR>
DiscreteTrajectoryBase<T, SCALAR>::DiscreteTrajectoryBase(InterpolationType type) : type_(type) {}

template <typename T, typename SCALAR>
DiscreteTrajectoryBase<T, SCALAR>::DiscreteTrajectoryBase(const Times& times, const DataArray& data,
                                                          InterpolationType type)
    : time_(times), data_(data), type_(type) {
    verify("DiscreteTrajectoryBase(times, data)");
}

template <typename T, typename SCALAR>
DiscreteTrajectoryBase<T, SCALAR>::DiscreteTrajectoryBase(const DataArray& data, const SCALAR& dt,
                                                          const SCALAR& t0, InterpolationType type)
    : time_(dt, data.size(), t0), data_(data), type_(type) {}

template <typename T, typename SCALAR>
void DiscreteTrajectoryBase<T, SCALAR>::setData(const Times& times, const DataArray& data) {
    time_ = times;
    data_ = data;
    verify("DiscreteTrajectoryBase::setData");
}

template <typename T, typename SCALAR>
void DiscreteTrajectoryBase<T, SCALAR>::setUniformData(const DataArray& data, const SCALAR& dt,
                                                       const SCALAR& t0) {
    checkPositiveFinite(dt, "DiscreteTrajectoryBase::setUniformData", "dt");
    time_.resize(data.size());
    for (std::size_t k = 0; k < data.size(); ++k)
        time_[k] = t0 + SCALAR(double(k)) * dt;
    data_ = data;
}

template <typename T, typename SCALAR>
void DiscreteTrajectoryBase<T, SCALAR>::verify(const char* where) const {
    if (time_.size() != data_.size()) {
        std::ostringstream os;
        os << where << ": " << time_.size() << " time samples but " << data_.size()
           << " data samples";
        throw ct::Error(os.str());
    }
    time_.verifyIncreasing(where);
}

template <typename T, typename SCALAR>
void DiscreteTrajectoryBase<T, SCALAR>::push_back(const T& data, const SCALAR& t,
                                                  bool timeIsAbsolute) {
    SCALAR tAbs = t;
    if (!timeIsAbsolute && !time_.empty())
        tAbs = time_.back() + t;
    if (!ScalarTraits<SCALAR>::isFinite(tAbs) || (!time_.empty() && !(tAbs > time_.back()))) {
        std::ostringstream os;
        os << "DiscreteTrajectoryBase::push_back: time " << ScalarTraits<SCALAR>::toDouble(tAbs)
           << " must be finite and after the last sample "
           << (time_.empty() ? 0.0 : ScalarTraits<SCALAR>::toDouble(time_.back()));
        throw ct::Error(os.str());
    }
    time_.push_back(tAbs);
    data_.push_back(data);
}

template <typename T, typename SCALAR>
void DiscreteTrajectoryBase<T, SCALAR>::clear() {
    time_.clear();
    data_.clear();
}

template <typename T, typename SCALAR>
T DiscreteTrajectoryBase<T, SCALAR>::eval(const SCALAR& t) const {
    T out;
    if (!data_.empty())
        out = data_.front();  // sizes dynamic-size types before writing into them
    eval(t, out);
    return out;
}

template <typename T, typename SCALAR>
void DiscreteTrajectoryBase<T, SCALAR>::eval(const SCALAR& t, T& out) const {
    if (data_.empty())
        throw ct::Error("DiscreteTrajectoryBase::eval: the trajectory is empty");
    if (!ScalarTraits<SCALAR>::isFinite(t))
        throw ct::Error("DiscreteTrajectoryBase::eval: time is not finite");

    const SCALAR t0 = time_.front();
    const SCALAR tK = time_.back();
    // Times computed as t0 + k*dt may land a rounding error outside the range: accept those.
    using std::abs;
    using std::max;
    const SCALAR tol = SCALAR(1e-10) * max(SCALAR(1), max(abs(t0), abs(tK)));
    if (t < t0 - tol || t > tK + tol) {
        if (!extrapolate_) {
            std::ostringstream os;
            os << "DiscreteTrajectoryBase::eval: time " << ScalarTraits<SCALAR>::toDouble(t)
               << " is outside the trajectory's range [" << ScalarTraits<SCALAR>::toDouble(t0)
               << ", " << ScalarTraits<SCALAR>::toDouble(tK)
               << "] and extrapolation is off (setExtrapolation(true) holds the boundary value)";
            throw ct::Error(os.str());
        }
    }
    if (!(t > t0)) {
        out = data_.front();
        return;
    }
    if (!(t < tK)) {
        out = data_.back();
        return;
    }
    const std::size_t k = time_.findIndex(t);
    if (type_ == ZOH || k + 1 >= data_.size()) {
        out = data_[k];
        return;
    }
    const SCALAR alpha = (t - time_[k]) / (time_[k + 1] - time_[k]);
    out = data_[k] + alpha * (data_[k + 1] - data_[k]);
}

}  // namespace core
}  // namespace ct
