#pragma once

#include <cmath>

#include "AnalyticConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief Keeps a point p = (x[ix], x[iy]) outside an ellipse with centre c, semi-axes a and b and
 * rotation angle theta: g = (d_1 / a)^2 + (d_2 / b)^2 >= 1 with d = R(theta)' (p - c).
 *
 * A nonlinear example term (one row, lb = 1, ub = +inf) with analytic Jacobian
 * dg/dp = 2 R(theta) (d_1 / a^2, d_2 / b^2)'. For dynamic sizes give the dimensions.
 * Usage: `auto c = std::make_shared<ObstacleConstraint<4, 2>>(0, 1, Eigen::Vector2d(1, 2), 0.5,
 * 0.3, M_PI / 6);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class ObstacleConstraint
    : public AnalyticConstraintBase<ObstacleConstraint<STATE_DIM, CONTROL_DIM, SCALAR>, STATE_DIM,
                                    CONTROL_DIM, SCALAR> {
public:
    using Base = AnalyticConstraintBase<ObstacleConstraint, STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::VectorXs;
    using PointT = Eigen::Matrix<SCALAR, 2, 1>;

    //! States ix and iy (distinct, in [0, n)) are the point; a, b > 0; centre and angle finite.
    ObstacleConstraint(int ix, int iy, const PointT& centre, SCALAR a, SCALAR b,
                       SCALAR angle = SCALAR(0), int stateDim = STATE_DIM,
                       int controlDim = CONTROL_DIM)
        : Base(stateDim, controlDim, "ObstacleConstraint"),
          ix_(ix),
          iy_(iy),
          centre_(centre),
          a_(a),
          b_(b),
          angle_(angle) {
        const char* where = "ObstacleConstraint";
        for (const int i : {ix, iy})
            if (i < 0 || i >= stateDim) {
                std::ostringstream os;
                os << where << ": point index " << i << " is out of range, expected 0 <= index < "
                   << stateDim << " (the number of states)";
                throw ct::Error(os.str());
            }
        if (ix == iy)
            throw ct::Error(std::string(where) + ": ix and iy are both " + std::to_string(ix) +
                            ", expected two different states");
        core::checkFinite(centre, where, "centre");
        core::checkPositiveFinite(a, where, "semi-axis a");
        core::checkPositiveFinite(b, where, "semi-axis b");
        if (!core::ScalarTraits<SCALAR>::isFinite(angle))
            throw ct::Error(std::string(where) + ": the angle is not finite");
        using std::cos;
        using std::sin;
        cos_ = cos(angle);
        sin_ = sin(angle);
        this->setBounds(VectorXs::Constant(1, SCALAR(1)),
                        VectorXs::Constant(1, std::numeric_limits<SCALAR>::infinity()));
    }
    ObstacleConstraint* clone() const override { return new ObstacleConstraint(*this); }

    size_t getNumNonZerosJacobianState() const override { return 2; }
    size_t getNumNonZerosJacobianInput() const override { return 0; }
    void sparsityPatternState(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override {
        rows.setZero(2);
        cols.resize(2);
        cols << std::min(ix_, iy_), std::max(ix_, iy_);
    }
    void sparsityPatternInput(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override {
        rows.resize(0);
        cols.resize(0);
    }

    int ix() const { return ix_; }
    int iy() const { return iy_; }
    const PointT& centre() const { return centre_; }
    SCALAR a() const { return a_; }
    SCALAR b() const { return b_; }
    SCALAR angle() const { return angle_; }

private:
    friend Base;
    template <typename T, typename X, typename U, typename Out>
    void value(const X& x, const U&, Out&& g) const {
        auto c = [](const SCALAR& v) { return Base::template lift<T>(v); };
        const T dx = x(ix_) - c(centre_(0)), dy = x(iy_) - c(centre_(1));
        const T d1 = c(cos_) * dx + c(sin_) * dy;
        const T d2 = c(-sin_) * dx + c(cos_) * dy;
        g(0) = d1 * d1 * c(SCALAR(1) / (a_ * a_)) + d2 * d2 * c(SCALAR(1) / (b_ * b_));
    }
    // dg/dp = 2 R(theta) (d_1 / a^2, d_2 / b^2)'.
    template <typename X, typename U, typename J>
    void stateJacobian(const X& x, const U&, J& jacobian) const {
        const SCALAR dx = x(ix_) - centre_(0), dy = x(iy_) - centre_(1);
        const SCALAR e1 = SCALAR(2) * (cos_ * dx + sin_ * dy) / (a_ * a_);
        const SCALAR e2 = SCALAR(2) * (-sin_ * dx + cos_ * dy) / (b_ * b_);
        jacobian.setZero();
        jacobian(0, ix_) = cos_ * e1 - sin_ * e2;
        jacobian(0, iy_) = sin_ * e1 + cos_ * e2;
    }
    template <typename X, typename U, typename J>
    void inputJacobian(const X&, const U&, J& jacobian) const {
        jacobian.setZero();
    }

    int ix_, iy_;
    PointT centre_;
    SCALAR a_, b_, angle_, cos_, sin_;
};

}  // namespace optcon
}  // namespace ct
