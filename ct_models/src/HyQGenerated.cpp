#include <ct/models/HyQGenerated.h>
#include <algorithm>

#include "ct_models_hyq_aba.h"
#include "ct_models_hyq_fd.h"
#include "ct_models_hyq_rnea.h"

namespace ct {
namespace models {

HyQLinearizer::HyQLinearizer()
    : core::LinearizerBase<36, 12, double>(36, 12, "HyQLinearizer"),
      z_(Eigen::Matrix<double, 49, 1>::Zero()),
      work_(Eigen::VectorXd::Zero(std::max(
          {ct_models_hyq_fd_forward_work_size(), ct_models_hyq_fd_jacobian_work_size(), 1}))),
      nonZeros_(Eigen::VectorXd::Zero(std::max(int(ct_models_hyq_fd_jacobian_nnz), 1))) {
    static_assert(ct_models_hyq_fd_input_dim == 49 && ct_models_hyq_fd_output_dim == 36,
                  "the generated HyQ code has unexpected dimensions");
}

void HyQLinearizer::pack(const StateVectorT& x, const ControlVectorT& u, const time_t& t) {
    core::checkFinite(x, "HyQLinearizer", "state x");
    core::checkFinite(u, "HyQLinearizer", "control u");
    z_.head<36>() = x;
    z_.segment<12>(36) = u;
    z_(48) = t;
}

void HyQLinearizer::computeControlledDynamics(const StateVectorT& x, const time_t& t,
                                              const ControlVectorT& u, StateVectorT& dx) {
    pack(x, u, t);
    ct_models_hyq_fd_forward(z_.data(), dx.data(), work_.data());
}

void HyQLinearizer::linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) {
    pack(x, u, t);
    ct_models_hyq_fd_jacobian(z_.data(), nonZeros_.data(), work_.data());
    A_.setZero();
    B_.setZero();
    for (int e = 0; e < ct_models_hyq_fd_jacobian_nnz; ++e) {
        const int r = ct_models_hyq_fd_jacobian_rows[e], c = ct_models_hyq_fd_jacobian_cols[e];
        if (c < 36)
            A_(r, c) = nonZeros_(e);
        else if (c < 48)
            B_(r, c - 36) = nonZeros_(e);
    }
}

HyQGeneratedDynamics::HyQGeneratedDynamics()
    : work_(Eigen::VectorXd::Zero(std::max(
          {ct_models_hyq_aba_forward_work_size(), ct_models_hyq_rnea_forward_work_size(), 1}))) {
    static_assert(ct_models_hyq_aba_input_dim == 48 && ct_models_hyq_rnea_input_dim == 54,
                  "the generated HyQ dynamics have unexpected dimensions");
}

void HyQGeneratedDynamics::forwardDynamics(const Eigen::Matrix<double, 48, 1>& in,
                                           Eigen::Matrix<double, 18, 1>& out) {
    ct_models_hyq_aba_forward(in.data(), out.data(), work_.data());
}

void HyQGeneratedDynamics::inverseDynamics(const Eigen::Matrix<double, 54, 1>& in,
                                           Eigen::Matrix<double, 18, 1>& out) {
    ct_models_hyq_rnea_forward(in.data(), out.data(), work_.data());
}

}  // namespace models
}  // namespace ct
