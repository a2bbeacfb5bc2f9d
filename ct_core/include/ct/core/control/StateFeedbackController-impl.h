#pragma once

#include <sstream>

#include "../common/Checks.h"

namespace ct {
namespace core {

template <int N, int M, typename S>
StateFeedbackController<N, M, S>::StateFeedbackController() = default;

template <int N, int M, typename S>
StateFeedbackController<N, M, S>::StateFeedbackController(const StateArrayT& x_ref,
                                                          const ControlArrayT& uff,
                                                          const FeedbackArrayT& K, const S& dt,
                                                          const S& t0,
                                                          InterpolationType interpolation) {
    update(x_ref, uff, K, dt, t0);
    setInterpolationType(interpolation);
}

template <int N, int M, typename S>
void StateFeedbackController<N, M, S>::update(const StateArrayT& x_ref, const ControlArrayT& uff,
                                              const FeedbackArrayT& K, const S& dt, const S& t0) {
    const char* where = "StateFeedbackController::update";
    checkPositiveFinite(dt, where, "dt");
    if (uff.empty())
        throw ct::Error(std::string(where) + ": u_ff is empty");
    if (x_ref.size() != uff.size() + 1 || K.size() != uff.size()) {
        std::ostringstream os;
        os << where << ": expected x_ref with K+1, u_ff and K with K entries; got x_ref "
           << x_ref.size() << ", u_ff " << uff.size() << ", K " << K.size();
        throw ct::Error(os.str());
    }
    const Eigen::Index n = x_ref.front().size();
    const Eigen::Index m = uff.front().size();
    for (std::size_t k = 0; k < x_ref.size(); ++k) {
        checkSize(x_ref[k], n, where, "x_ref entry");
        checkFinite(x_ref[k], where, "x_ref");
    }
    for (std::size_t k = 0; k < uff.size(); ++k) {
        checkSize(uff[k], m, where, "u_ff entry");
        checkFinite(uff[k], where, "u_ff");
        checkShape(K[k], m, n, where, "K entry");
        checkFinite(K[k], where, "K");
    }
    // In place: an MPC refreshes its policy every cycle with the same sizes.
    xRef_.setUniformData(x_ref, dt, t0);
    uff_.setUniformData(uff, dt, t0);
    K_.setUniformData(K, dt, t0);
    xRef_.setExtrapolation(true);
    uff_.setExtrapolation(true);
    K_.setExtrapolation(true);
    stateDim_ = static_cast<int>(n);
    controlDim_ = static_cast<int>(m);
    xRefTmp_ = x_ref.front();
    dxTmp_ = x_ref.front();
    KTmp_ = K.front();
}

template <int N, int M, typename S>
void StateFeedbackController<N, M, S>::setInterpolationType(InterpolationType type) {
    xRef_.setInterpolationType(type);
    uff_.setInterpolationType(type);
    K_.setInterpolationType(type);
}

template <int N, int M, typename S>
void StateFeedbackController<N, M, S>::requireData(const char* where) const {
    if (uff_.empty())
        throw ct::Error(std::string(where) + ": the policy is empty (construct it or call update)");
}

template <int N, int M, typename S>
void StateFeedbackController<N, M, S>::computeControl(const StateVectorT& x, const S& t,
                                                      ControlVectorT& u) {
    const char* where = "StateFeedbackController::computeControl(x, t)";
    requireData(where);
    checkSize(x, stateDim_, where, "state x");
    xRef_.eval(t, xRefTmp_);
    uff_.eval(t, u);
    K_.eval(t, KTmp_);
    dxTmp_ = x - xRefTmp_;
    u.noalias() += KTmp_ * dxTmp_;
}

template <int N, int M, typename S>
void StateFeedbackController<N, M, S>::computeControl(const StateVectorT& x, const int n,
                                                      ControlVectorT& u) {
    const char* where = "StateFeedbackController::computeControl(x, n)";
    requireData(where);
    checkSize(x, stateDim_, where, "state x");
    if (n < 0 || static_cast<std::size_t>(n) >= uff_.size()) {
        std::ostringstream os;
        os << where << ": stage " << n << " outside [0, " << uff_.size() - 1 << "]";
        throw ct::Error(os.str());
    }
    dxTmp_ = x - xRef_[static_cast<std::size_t>(n)];
    u = uff_[static_cast<std::size_t>(n)];
    u.noalias() += K_[static_cast<std::size_t>(n)] * dxTmp_;
}

}  // namespace core
}  // namespace ct
