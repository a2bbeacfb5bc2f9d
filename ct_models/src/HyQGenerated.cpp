#include <ct/models/HyQGenerated.h>
#include <algorithm>

#include "ct_models_hyq_aba.h"
#include "ct_models_hyq_contact.h"
#include "ct_models_hyq_fd.h"
#include "ct_models_hyq_rnea.h"

namespace ct {
namespace models {

namespace {
constexpr int kStates = 36, kControls = 12;

int workSize() {
    return std::max(
        {ct_models_hyq_fd_forward_work_size(), ct_models_hyq_fd_jacobian_work_size(), 1});
}

//! z = (x, u, t) after checking sizes (dynamic sizes are only known here) and finiteness.
template <typename X, typename U>
void pack(const X& x, const U& u, double t, const char* who, Eigen::Matrix<double, 49, 1>& z) {
    core::checkSize(x, kStates, who, "state x");
    core::checkSize(u, kControls, who, "control u");
    core::checkFinite(x, who, "state x");
    core::checkFinite(u, who, "control u");
    z.head<kStates>() = x;
    z.segment<kControls>(kStates) = u;
    z(48) = t;
}
}  // namespace

template <int N, int M>
HyQLinearizerT<N, M>::HyQLinearizerT()
    : Base(kStates, kControls, "HyQLinearizer"),
      z_(Eigen::Matrix<double, 49, 1>::Zero()),
      work_(Eigen::VectorXd::Zero(workSize())),
      nonZeros_(Eigen::VectorXd::Zero(std::max(int(ct_models_hyq_fd_jacobian_nnz), 1))) {
    static_assert(ct_models_hyq_fd_input_dim == 49 && ct_models_hyq_fd_output_dim == 36,
                  "the generated HyQ code has unexpected dimensions");
}

template <int N, int M>
void HyQLinearizerT<N, M>::computeControlledDynamics(const StateVectorT& x, const time_t& t,
                                                     const ControlVectorT& u, StateVectorT& dx) {
    pack(x, u, t, "HyQLinearizer", z_);
    dx.resize(kStates);
    ct_models_hyq_fd_forward(z_.data(), dx.data(), work_.data());
}

template <int N, int M>
void HyQLinearizerT<N, M>::linearize(const StateVectorT& x, const ControlVectorT& u,
                                     const time_t& t) {
    pack(x, u, t, "HyQLinearizer", z_);
    ct_models_hyq_fd_jacobian(z_.data(), nonZeros_.data(), work_.data());
    this->A_.setZero();
    this->B_.setZero();
    for (int e = 0; e < ct_models_hyq_fd_jacobian_nnz; ++e) {
        const int r = ct_models_hyq_fd_jacobian_rows[e], c = ct_models_hyq_fd_jacobian_cols[e];
        if (c < kStates)
            this->A_(r, c) = nonZeros_(e);
        else if (c < kStates + kControls)
            this->B_(r, c - kStates) = nonZeros_(e);
    }
}

template <int N, int M>
HyQGeneratedSystem<N, M>::HyQGeneratedSystem()
    : Base(kStates, kControls, core::GENERAL),
      z_(Eigen::Matrix<double, 49, 1>::Zero()),
      work_(Eigen::VectorXd::Zero(workSize())) {}

template <int N, int M>
void HyQGeneratedSystem<N, M>::computeControlledDynamics(const StateVectorT& x, const time_t& t,
                                                         const ControlVectorT& u,
                                                         StateVectorT& dx) {
    pack(x, u, t, "HyQGeneratedSystem", z_);
    dx.resize(kStates);
    ct_models_hyq_fd_forward(z_.data(), dx.data(), work_.data());
}

template class HyQLinearizerT<36, 12>;
template class HyQLinearizerT<Eigen::Dynamic, Eigen::Dynamic>;
template class HyQGeneratedSystem<36, 12>;
template class HyQGeneratedSystem<Eigen::Dynamic, Eigen::Dynamic>;

HyQContactForces::HyQContactForces()
    : x_(Eigen::Matrix<double, 36, 1>::Zero()),
      f_(Forces::Zero()),
      J_(Jacobian::Zero()),
      pattern_(Eigen::Matrix<bool, 12, 36>::Constant(false)),
      work_(Eigen::VectorXd::Zero(std::max({ct_models_hyq_contact_forward_work_size(),
                                            ct_models_hyq_contact_jacobian_work_size(), 1}))),
      nonZeros_(Eigen::VectorXd::Zero(std::max(int(ct_models_hyq_contact_jacobian_nnz), 1))) {
    static_assert(ct_models_hyq_contact_input_dim == 36 && ct_models_hyq_contact_output_dim == 12,
                  "the generated HyQ contact code has unexpected dimensions");
    for (int e = 0; e < ct_models_hyq_contact_jacobian_nnz; ++e)
        pattern_(ct_models_hyq_contact_jacobian_rows[e], ct_models_hyq_contact_jacobian_cols[e]) =
            true;
}

void HyQContactForces::load(const Eigen::Ref<const Eigen::VectorXd>& x, const char* who) {
    core::checkSize(x, kStates, who, "state x");
    core::checkFinite(x, who, "state x");
    x_ = x;
}

const HyQContactForces::Forces& HyQContactForces::forces(
    const Eigen::Ref<const Eigen::VectorXd>& x) {
    load(x, "HyQContactForces::forces");
    ct_models_hyq_contact_forward(x_.data(), f_.data(), work_.data());
    return f_;
}

const HyQContactForces::Jacobian& HyQContactForces::jacobian(
    const Eigen::Ref<const Eigen::VectorXd>& x) {
    load(x, "HyQContactForces::jacobian");
    ct_models_hyq_contact_jacobian(x_.data(), nonZeros_.data(), work_.data());
    for (int e = 0; e < ct_models_hyq_contact_jacobian_nnz; ++e)
        J_(ct_models_hyq_contact_jacobian_rows[e], ct_models_hyq_contact_jacobian_cols[e]) =
            nonZeros_(e);
    return J_;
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
