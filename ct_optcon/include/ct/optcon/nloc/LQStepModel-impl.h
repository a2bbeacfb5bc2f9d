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
    }
    return model;
}

}  // namespace optcon
}  // namespace ct
