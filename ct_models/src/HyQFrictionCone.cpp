#include <ct/models/HyQFrictionCone.h>

#include <cmath>
#include <limits>

namespace ct {
namespace models {

namespace {
// Row 4 i + s of foot i: sign * f_axis - mu f_z, with (axis, sign) = (x, +), (x, -), (y, +), (y,
// -).
constexpr int kAxis[4] = {0, 0, 1, 1};
constexpr double kSign[4] = {1.0, -1.0, 1.0, -1.0};
}  // namespace

HyQFrictionCone::HyQFrictionCone(double frictionCoefficient)
    : Base(36, 12, "HyQFrictionCone"), mu_(frictionCoefficient) {
    if (!std::isfinite(mu_) || !(mu_ > 0.0))
        throw ct::Error(
            "HyQFrictionCone: the friction coefficient must be positive and finite, got " +
            std::to_string(mu_));
    setBounds(Eigen::VectorXd::Constant(kRows, -std::numeric_limits<double>::infinity()),
              Eigen::VectorXd::Zero(kRows));
}

HyQFrictionCone::VectorXs HyQFrictionCone::evaluate(const StateVectorT& x, const ControlVectorT& u,
                                                    double t) {
    VectorXs g(kRows);
    evaluateInto(x, u, t, g);
    return g;
}

void HyQFrictionCone::evaluateInto(const StateVectorT& x, const ControlVectorT&, double,
                                   Eigen::Ref<VectorXs> g) {
    const HyQContactForces::Forces& f = forces_.forces(x);
    for (int foot = 0; foot < 4; ++foot)
        for (int s = 0; s < 4; ++s)
            g(4 * foot + s) = kSign[s] * f(3 * foot + kAxis[s]) - mu_ * f(3 * foot + 2);
}

HyQFrictionCone::MatrixXs HyQFrictionCone::jacobianState(const StateVectorT& x,
                                                         const ControlVectorT& u, double t) {
    MatrixXs J(kRows, 36);
    jacobianStateInto(x, u, t, J);
    return J;
}

HyQFrictionCone::MatrixXs HyQFrictionCone::jacobianInput(const StateVectorT& x,
                                                         const ControlVectorT& u, double t) {
    MatrixXs J(kRows, 12);
    jacobianInputInto(x, u, t, J);
    return J;
}

void HyQFrictionCone::jacobianStateInto(const StateVectorT& x, const ControlVectorT&, double,
                                        Eigen::Ref<MatrixXs> J) {
    const HyQContactForces::Jacobian& dF = forces_.jacobian(x);
    for (int foot = 0; foot < 4; ++foot)
        for (int s = 0; s < 4; ++s)
            J.row(4 * foot + s) =
                kSign[s] * dF.row(3 * foot + kAxis[s]) - mu_ * dF.row(3 * foot + 2);
}

void HyQFrictionCone::jacobianInputInto(const StateVectorT&, const ControlVectorT&, double,
                                        Eigen::Ref<MatrixXs> J) {
    J.setZero();
}

bool HyQFrictionCone::rowDependsOn(int r, int j) const {
    const int foot = r / 4, axis = kAxis[r % 4];
    return forces_.sparsity()(3 * foot + axis, j) || forces_.sparsity()(3 * foot + 2, j);
}

size_t HyQFrictionCone::getNumNonZerosJacobianState() const {
    size_t n = 0;
    for (int r = 0; r < kRows; ++r)
        for (int j = 0; j < 36; ++j)
            n += rowDependsOn(r, j) ? 1 : 0;
    return n;
}

void HyQFrictionCone::sparsityPatternState(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
    rows.resize(static_cast<Eigen::Index>(getNumNonZerosJacobianState()));
    cols.resize(rows.size());
    Eigen::Index e = 0;
    for (int r = 0; r < kRows; ++r)
        for (int j = 0; j < 36; ++j)
            if (rowDependsOn(r, j)) {
                rows(e) = r;
                cols(e) = j;
                ++e;
            }
}

void HyQFrictionCone::sparsityPatternInput(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
    rows.resize(0);
    cols.resize(0);
}

}  // namespace models
}  // namespace ct
