#pragma once

namespace ct {
namespace optcon {

namespace lq_step_detail {
// x'A y without a temporary (a product expression would allocate for dynamic sizes).
template <typename MatA, typename VecX, typename VecY>
double bilinear(const VecX& x, const MatA& A, const VecY& y) {
    double s = 0.0;
    for (Eigen::Index j = 0; j < A.cols(); ++j)
        s += y(j) * A.col(j).dot(x);
    return s;
}
}  // namespace lq_step_detail

template <int N, int M>
void addSoftPenalty(const LQOCProblem<N, M>& lq, int k, const Eigen::Matrix<double, N, 1>* dx,
                    const Eigen::Matrix<double, M, 1>* du, bool withCurvature, LQStepModel& model) {
    // A violated soft row (g - ub = -d_ub > 0, or lb - g = d_lb > 0) costs z v + Z v^2 / 2: along
    // y = C dx + D du its slope is +-(z + Z v) y and its curvature Z y^2. Rows at or inside
    // their bounds start with slope 0 (the one-sided derivative of a penalty that is not yet
    // paid).
    const std::size_t i = static_cast<std::size_t>(k);
    const Eigen::VectorXd &Z = lq.d_soft_Z_[i], &z = lq.d_soft_z_[i];
    for (Eigen::Index r = 0; r < lq.d_lb_[i].size(); ++r) {
        const double above = -lq.d_ub_[i](r), below = lq.d_lb_[i](r);
        if (!(above > 0.0 || below > 0.0) || (Z(r) == 0.0 && z(r) == 0.0))
            continue;
        double y = 0.0;
        if (dx)
            y += lq.C_[i].row(r).dot(*dx);
        if (du)
            y += lq.D_[i].row(r).dot(*du);
        const double v = above > 0.0 ? above : below, sign = above > 0.0 ? 1.0 : -1.0;
        model.slope += sign * (z(r) + Z(r) * v) * y;
        if (withCurvature)
            model.curvature += Z(r) * y * y;
    }
}

template <int N, int M>
LQStepModel lqStepModel(const LQOCProblem<N, M>& lq,
                        const std::vector<Eigen::Matrix<double, N, 1>>& dx,
                        const std::vector<Eigen::Matrix<double, M, 1>>& du, bool fixedInitialState,
                        bool withCurvature) {
    using lq_step_detail::bilinear;
    LQStepModel model;
    const int K = lq.getNumberOfStages();
    for (int k = 0; k <= K; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        model.finite = model.finite && dx[i].allFinite();
        const bool withState = k > 0 || !fixedInitialState;
        if (withState) {
            model.slope += lq.qv_[i].dot(dx[i]);
            if (withCurvature)
                model.curvature += bilinear(dx[i], lq.Q_[i], dx[i]);
        }
        if (k < K) {
            model.finite = model.finite && du[i].allFinite();
            model.slope += lq.rv_[i].dot(du[i]);
            if (withCurvature) {
                if (withState)
                    model.curvature += 2.0 * bilinear(du[i], lq.P_[i], dx[i]);
                model.curvature += bilinear(du[i], lq.R_[i], du[i]);
            }
        }
        if (lq.hasSoftGeneralConstraints())
            addSoftPenalty(lq, k, withState ? &dx[i] : nullptr, k < K ? &du[i] : nullptr,
                           withCurvature, model);
    }
    return model;
}

}  // namespace optcon
}  // namespace ct
