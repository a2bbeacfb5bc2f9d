#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ct {
namespace optcon {

namespace detail {
// Dormand and Prince, "A family of embedded Runge-Kutta formulae" (1980): the 5(4) pair.
constexpr double kDopriA[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
constexpr double kDopriC[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
// The 5th-order solution minus the embedded 4th-order one.
constexpr double kDopriE[7] = {71.0 / 57600,      0,          -71.0 / 16695, 71.0 / 1920,
                               -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
constexpr double kRk4A[4][3] = {{0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 1}};
constexpr double kRk4B[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
constexpr double kRk4C[4] = {0, 0.5, 0.5, 1};
}  // namespace detail

template <int N, int M>
void ShotIntegrator<N, M>::Augmented::resize(int n, int p) {
    x.setZero(n);
    S.setZero(n, p);
    g.setZero(p);
    J = 0.0;
}

template <int N, int M>
ShotIntegrator<N, M>::ShotIntegrator(const ProblemT& problem, const DmsSettings& settings)
    : system_(problem.getNonlinearSystem()->clone()),
      linear_(problem.getLinearSystem()->clone()),
      cost_(problem.getCostFunction()->clone()),
      settings_(settings),
      n_(problem.stateDim()),
      m_(problem.controlDim()),
      linearSpline_(settings.splineType_ == DmsSettings::PIECEWISE_LINEAR) {
    p_ = n_ + m_ * (linearSpline_ ? 2 : 1);
    u0_.setZero(m_);
    u1_.setZero(m_);
    u_.setZero(m_);
    for (Augmented* a : {&z_, &y_, &zNew_})
        a->resize(n_, p_);
    for (Augmented& k : k_)
        k.resize(n_, p_);
    A_.setZero(n_, n_);
    B_.setZero(n_, m_);
    f_.setZero(n_);
}

template <int N, int M>
void ShotIntegrator<N, M>::setCostFunction(const typename ProblemT::CostPtr& cost) {
    cost_.reset(cost->clone());
}
template <int N, int M>
void ShotIntegrator<N, M>::setNonlinearSystem(const typename ProblemT::SystemPtr& system) {
    system_.reset(system->clone());
}
template <int N, int M>
void ShotIntegrator<N, M>::setLinearSystem(const typename ProblemT::LinearPtr& linear) {
    linear_.reset(linear->clone());
}

template <int N, int M>
void ShotIntegrator<N, M>::combine(const Augmented& z, double h, const double* a, int count,
                                   Augmented& out) const {
    out.x = z.x;
    for (int j = 0; j < count; ++j)
        if (a[j] != 0.0)
            out.x.noalias() += (h * a[j]) * k_[j].x;
    if (withSensitivities_) {
        out.S = z.S;
        for (int j = 0; j < count; ++j)
            if (a[j] != 0.0)
                out.S.noalias() += (h * a[j]) * k_[j].S;
    }
    if (withCost_) {
        out.J = z.J;
        for (int j = 0; j < count; ++j)
            out.J += h * a[j] * k_[j].J;
        if (withSensitivities_) {
            out.g = z.g;
            for (int j = 0; j < count; ++j)
                if (a[j] != 0.0)
                    out.g.noalias() += (h * a[j]) * k_[j].g;
        }
    }
}

template <int N, int M>
void ShotIntegrator<N, M>::derivative(const Augmented& y, double t, Augmented& k) {
    // The spline's weights of u_s and u_{s+1} at t.
    const double tau = linearSpline_ ? std::min(1.0, std::max(0.0, (t - tStart_) / h_)) : 0.0;
    const double c0 = 1.0 - tau, c1 = tau;
    // A non-finite stage state (a trial step that blew up) is not evaluated: the linearizer and
    // the cost would throw on it, where RK5 should only shorten the step.
    if (!y.x.allFinite()) {
        nonFiniteStage_ = true;
        k.x.setConstant(std::numeric_limits<double>::quiet_NaN());
        return;
    }
    if (linearSpline_)
        u_.noalias() = c0 * u0_ + c1 * u1_;
    else
        u_ = u0_;
    system_->computeControlledDynamics(y.x, t, u_, k.x);
    if (withSensitivities_) {
        linear_->getDerivatives(A_, B_, y.x, u_, t);
        k.S.noalias() = A_ * y.S;
        k.S.middleCols(n_, m_) += c0 * B_;
        if (linearSpline_)
            k.S.rightCols(m_) += c1 * B_;
    }
    if (withCost_) {
        cost_->setCurrentStateAndControl(y.x, u_, t + costOffset_);
        k.J = cost_->evaluateIntermediate();
        if (withSensitivities_) {
            const auto& lx = cost_->stateDerivativeIntermediate();
            const auto& lu = cost_->controlDerivativeIntermediate();
            k.g.noalias() = y.S.transpose() * lx;
            k.g.segment(n_, m_) += c0 * lu;
            if (linearSpline_)
                k.g.tail(m_) += c1 * lu;
        }
    }
}

template <int N, int M>
void ShotIntegrator<N, M>::rungeKuttaStep(double t, double h, bool adaptive, double* errorNorm) {
    using namespace detail;
    if (settings_.integrationType_ == DmsSettings::EULER) {
        derivative(z_, t, k_[0]);
        const double one = 1.0;
        combine(z_, h, &one, 1, zNew_);
        return;
    }
    if (!adaptive) {
        for (int s = 0; s < 4; ++s) {
            combine(z_, h, kRk4A[s], s, y_);
            derivative(y_, t + kRk4C[s] * h, k_[s]);
        }
        combine(z_, h, kRk4B, 4, zNew_);
        return;
    }
    // Dormand-Prince: stage 7 is evaluated at the new point (its error estimate needs it).
    nonFiniteStage_ = false;
    for (int s = 0; s < 7 && !nonFiniteStage_; ++s) {
        combine(z_, h, kDopriA[s], s, s == 6 ? zNew_ : y_);
        derivative(s == 6 ? zNew_ : y_, t + kDopriC[s] * h, k_[s]);
    }
    if (nonFiniteStage_) {
        *errorNorm = std::numeric_limits<double>::infinity();
        return;
    }
    double norm = 0.0;
    for (int i = 0; i < n_; ++i) {
        double e = 0.0;
        for (int s = 0; s < 7; ++s)
            e += kDopriE[s] * k_[s].x(i);
        const double scale =
            settings_.absErrTol_ +
            settings_.relErrTol_ * std::max(std::abs(z_.x(i)), std::abs(zNew_.x(i)));
        norm = std::max(norm, std::abs(h * e) / scale);
    }
    if (withCost_) {
        double e = 0.0;
        for (int s = 0; s < 7; ++s)
            e += kDopriE[s] * k_[s].J;
        const double scale = settings_.absErrTol_ +
                             settings_.relErrTol_ * std::max(std::abs(z_.J), std::abs(zNew_.J));
        norm = std::max(norm, std::abs(h * e) / scale);
    }
    *errorNorm = norm;
}

template <int N, int M>
void ShotIntegrator<N, M>::integrate(const Eigen::Ref<const Eigen::VectorXd>& x,
                                     const Eigen::Ref<const Eigen::VectorXd>& u0,
                                     const Eigen::Ref<const Eigen::VectorXd>& u1, double t,
                                     double h, bool sensitivities, bool cost,
                                     double costTimeOffset) {
    u0_ = u0;
    u1_ = u1;
    tStart_ = t;
    h_ = h;
    costOffset_ = costTimeOffset;
    withSensitivities_ = sensitivities;
    withCost_ = cost;
    z_.x = x;
    z_.J = 0.0;
    if (sensitivities) {
        z_.S.setZero();
        z_.S.leftCols(n_).setIdentity();
        z_.g.setZero();
    }
    steps_ = 0;
    const double tEnd = t + h;
    auto notFinite = [&](const char* what) {
        std::ostringstream os;
        os << "DMS shot from t = " << t << ": " << what << " after " << steps_ << " steps";
        throw ct::Error(os.str());
    };
    if (settings_.integrationType_ != DmsSettings::RK5) {
        const double stepCount = std::max(1.0, std::ceil(h / settings_.dt_sim_ - 1e-9));
        if (stepCount > double(settings_.maxStepsPerShot_)) {
            std::ostringstream os;
            os << "DMS shot of " << h << " s with dt_sim_ = " << settings_.dt_sim_ << " needs "
               << stepCount
               << " steps, more than maxStepsPerShot_ = " << settings_.maxStepsPerShot_;
            throw ct::Error(os.str());
        }
        const int steps = int(stepCount);
        const double dt = h / steps;
        for (int i = 0; i < steps; ++i) {
            rungeKuttaStep(t + i * dt, dt, false, nullptr);
            std::swap(z_, zNew_);
            ++steps_;
            if (!z_.x.allFinite())
                notFinite("the state is not finite");
        }
    } else {
        double tc = t, dt = std::min(settings_.dt_sim_, h);
        while (tc < tEnd - 1e-14 * std::max(1.0, std::abs(tEnd))) {
            // Reach the end exactly instead of leaving a sliver for a last, tiny step.
            dt = std::min(dt, tEnd - tc);
            if (tEnd - (tc + dt) < 1e-3 * dt)
                dt = tEnd - tc;
            if (steps_ >= settings_.maxStepsPerShot_)
                notFinite("RK5 needed more than maxStepsPerShot_ steps");
            if (dt < 1e-12 * h)
                notFinite("RK5's step size collapsed (stiff dynamics or tolerances too tight)");
            double err = 0.0;
            rungeKuttaStep(tc, dt, true, &err);
            if (!std::isfinite(err)) {
                dt *= 0.2;
                ++steps_;
                continue;
            }
            if (err <= 1.0) {
                tc += dt;
                std::swap(z_, zNew_);
                if (!z_.x.allFinite())
                    notFinite("the state is not finite");
            }
            ++steps_;
            const double factor = err == 0.0 ? 5.0 : 0.9 * std::pow(err, -0.2);
            dt *= std::min(5.0, std::max(0.2, factor));
        }
    }
    if (cost && !std::isfinite(z_.J))
        notFinite("the cost integral is not finite");
    if (sensitivities && (!z_.S.allFinite() || (cost && !z_.g.allFinite())))
        notFinite("the sensitivities are not finite");
}

}  // namespace optcon
}  // namespace ct
