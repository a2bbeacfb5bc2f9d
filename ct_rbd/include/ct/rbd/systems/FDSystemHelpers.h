#pragma once

#include <cmath>
#include <vector>

#include "../algorithm/Kinematics.h"
#include "FDSystemOptions.h"

namespace ct {
namespace rbd {
namespace detail {

template <typename S>
const RigidBodyModel<S>& checkedBase(const RigidBodyModel<S>& model, BaseType base,
                                     const char* where) {
    if (model.baseType() != base)
        throw ct::Error(std::string(where) + ": the model has a " +
                        (model.floatingBase() ? "floating" : "fixed") + " base");
    return model;
}

inline const FDSystemOptions& checkedOptions(const FDSystemOptions& o, const char* where) {
    if (o.actuatorDynamics && (!std::isfinite(o.actuatorFrequency) || !(o.actuatorFrequency > 0) ||
                               !std::isfinite(o.actuatorDamping) || !(o.actuatorDamping > 0)))
        throw ct::Error(std::string(where) +
                        ": actuatorFrequency and actuatorDamping must be positive and finite");
    return o;
}

template <typename S>
std::vector<int> frameIds(const RigidBodyModel<S>& model, const std::vector<std::string>& names) {
    std::vector<int> ids;
    for (const auto& name : names)
        ids.push_back(model.frameId(name));
    return ids;
}

//! Adds the world-frame end-effector forces u[offset + 3i .. +3] at frames[i] (after kinematics).
template <typename S, typename Derived>
void addEEForceInputs(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                      const std::vector<int>& frames, const Eigen::MatrixBase<Derived>& u,
                      int offset) {
    for (std::size_t i = 0; i < frames.size(); ++i)
        addExternalForce(model, data, frames[i],
                         Vector3<S>(u.template segment<3>(offset + 3 * int(i))));
}

//! The second-order actuator: tau' = dtau, dtau' = w^2 (u - tau) - 2 zeta w dtau.
template <typename A, typename B, typename C, typename D, typename E>
void actuatorDerivative(const FDSystemOptions& o, const Eigen::MatrixBase<A>& tau,
                        const Eigen::MatrixBase<B>& dtau, const Eigen::MatrixBase<C>& u,
                        Eigen::MatrixBase<D>&& dTau, Eigen::MatrixBase<E>&& ddTau) {
    using S = typename A::Scalar;
    const S w(o.actuatorFrequency), zeta(o.actuatorDamping);
    dTau = dtau;
    for (Eigen::Index j = 0; j < tau.size(); ++j)
        ddTau(j) = w * w * (u(j) - tau(j)) - S(2) * zeta * w * dtau(j);
}

}  // namespace detail
}  // namespace rbd
}  // namespace ct
