#pragma once

#include <iostream>
#include <type_traits>

#include "../../common/ConfigFile.h"
#include "../../common/MatrixChecks.h"
#include "../TermBase.h"
#include "QuadraticWeights.h"

namespace ct {
namespace optcon {

/**
 * @brief The quadratic term l = (x - x_ref)' Q (x - x_ref) + (u - u_ref)' R (u - u_ref), with no
 * factor 1/2 (the original toolbox's convention); Q and R symmetric positive semi-definite.
 *
 * The references are parameters of the traced value: setReference needs no recompilation. As in
 * the original, a fixed-size term can also be default-constructed (zero weights) and read from a
 * settings file with loadConfigFile, before it is added to a cost function.
 * Usage: `auto term = std::make_shared<TermQuadratic<2, 1>>(Q, R, x_ref, u_ref);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermQuadratic : public TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;

    //! Zero weights and references, for loadConfigFile; fixed sizes only (the file gives none).
    //! (A template, so that an explicit instantiation for dynamic sizes does not reach it.)
    template <int N = STATE_DIM, int M = CONTROL_DIM, typename = std::enable_if_t<(N > 0 && M > 0)>>
    TermQuadratic()
        : TermQuadratic(StateMatrixT::Zero(STATE_DIM, STATE_DIM),
                        ControlMatrixT::Zero(CONTROL_DIM, CONTROL_DIM)) {}
    TermQuadratic(const StateMatrixT& Q, const ControlMatrixT& R,
                  const std::string& name = "quadratic")
        : TermQuadratic(Q, R, StateVectorT::Zero(Q.rows()), ControlVectorT::Zero(R.rows()), name) {}
    TermQuadratic(const StateMatrixT& Q, const ControlMatrixT& R, const StateVectorT& x_ref,
                  const ControlVectorT& u_ref, const std::string& name = "quadratic")
        : Base(static_cast<int>(Q.rows()), static_cast<int>(R.rows()), name), Q_(Q), R_(R) {
        checkWeight(Q, 0.0, "TermQuadratic '" + name + "'", "Q");
        checkWeight(R, 0.0, "TermQuadratic '" + name + "'", "R");
        setReference(x_ref, u_ref);
        xp_.setZero(Q.rows());
        up_.setZero(R.rows());
    }
    TermQuadratic* clone() const override { return new TermQuadratic(*this); }

    void setReference(const StateVectorT& x_ref, const ControlVectorT& u_ref) {
        const std::string where = "TermQuadratic '" + this->name_ + "'::setReference";
        core::checkSize(x_ref, this->stateDim_, where.c_str(), "x_ref");
        core::checkSize(u_ref, this->controlDim_, where.c_str(), "u_ref");
        core::checkFinite(x_ref, where.c_str(), "x_ref");
        core::checkFinite(u_ref, where.c_str(), "u_ref");
        x_ref_ = x_ref;
        u_ref_ = u_ref;
    }
    /**
     * Reads this term from the block `termName` of an INFO or JSON file, as the cost-function
     * loader does: weights.Q and weights.R (required), weights.x_des and weights.u_des (optional),
     * and the block's `name` (else termName). Call it before the term is added to a cost function.
     * A missing file or block, or bad weights, throw a ct::Error naming the file, block and key;
     * the term is then unchanged.
     */
    void loadConfigFile(const std::string& filename, const std::string& termName,
                        bool verbose = false) {
        const boost::property_tree::ptree tree = readConfigFile(filename);
        const std::string where = "cost file '" + filename + "', block '" + termName + "'";
        const auto block = tree.get_child_optional(termName);
        if (!block)
            throw ct::Error(where + ": no such block");
        const auto weights = block->get_child_optional("weights");
        if (!weights)
            throw ct::Error(where + ", key 'weights': missing required key");
        const QuadraticWeights w =
            readQuadraticWeights(*weights, this->stateDim_, this->controlDim_, where, "quadratic");
        setReference(w.x_des, w.u_des);
        Q_ = w.Q;
        R_ = w.R;
        this->name_ = block->get<std::string>("name", termName);
        if (verbose)
            std::cout << "TermQuadratic '" << this->name_ << "' loaded from " << filename
                      << ":\nQ =\n"
                      << Q_ << "\nR =\n"
                      << R_ << "\nx_des = " << x_ref_.transpose()
                      << "\nu_des = " << u_ref_.transpose() << std::endl;
    }
    const StateMatrixT& Q() const { return Q_; }
    const ControlMatrixT& R() const { return R_; }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double t) override {
        reference(t);
        return value<double>(x, u, xr_, ur_);
    }
    void addQuadraticApproximation(const StateVectorT& x, const ControlVectorT& u, double t,
                                   double weight, ApproximationT& a) override {
        reference(t);
        dx_ = x - xr_;
        du_ = u - ur_;
        a.value += weight * (dx_.dot(Q_ * dx_) + du_.dot(R_ * du_));
        a.lx.noalias() += (2.0 * weight) * (Q_ * dx_);
        a.lu.noalias() += (2.0 * weight) * (R_ * du_);
        a.lxx += (2.0 * weight) * Q_;
        a.luu += (2.0 * weight) * R_;
    }
    bool hasAnalyticDerivatives() const override { return true; }

    int parameterDim() const override { return this->stateDim_ + this->controlDim_; }
    void parameters(double t, double* p) const override {
        referenceAt(t, xp_, up_);
        for (int i = 0; i < this->stateDim_; ++i)
            p[i] = xp_(i);
        for (int i = 0; i < this->controlDim_; ++i)
            p[this->stateDim_ + i] = up_(i);
    }
    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector& p) const override {
        const TracedState xr = p.head(this->stateDim_);
        const TracedControl ur = p.segment(this->stateDim_, this->controlDim_);
        return value<core::ADCGScalar>(x, u, xr, ur);
    }
    bool isTraceable() const override { return true; }

protected:
    //! The reference at time t; TermQuadTracking makes it time-varying.
    virtual void referenceAt(double /*t*/, StateVectorT& xr, ControlVectorT& ur) const {
        xr = x_ref_;
        ur = u_ref_;
    }

private:
    void reference(double t) { referenceAt(t, xr_, ur_); }
    template <typename T>
    T value(const Eigen::Matrix<T, STATE_DIM, 1>& x, const Eigen::Matrix<T, CONTROL_DIM, 1>& u,
            const Eigen::Matrix<T, STATE_DIM, 1>& xr,
            const Eigen::Matrix<T, CONTROL_DIM, 1>& ur) const {
        const Eigen::Matrix<T, STATE_DIM, 1> dx = x - xr;
        const Eigen::Matrix<T, CONTROL_DIM, 1> du = u - ur;
        T sum(0.0);
        // Explicit loops skip zero weights, so the traced graph has only the real terms.
        for (int i = 0; i < this->stateDim_; ++i)
            for (int j = 0; j < this->stateDim_; ++j)
                if (Q_(i, j) != 0.0)
                    sum += dx(i) * T(Q_(i, j)) * dx(j);
        for (int i = 0; i < this->controlDim_; ++i)
            for (int j = 0; j < this->controlDim_; ++j)
                if (R_(i, j) != 0.0)
                    sum += du(i) * T(R_(i, j)) * du(j);
        return sum;
    }

    StateMatrixT Q_;
    ControlMatrixT R_;
    StateVectorT x_ref_, xr_, dx_;
    ControlVectorT u_ref_, ur_, du_;
    // Scratch of the const parameters(); each thread works on its own clone.
    mutable StateVectorT xp_;
    mutable ControlVectorT up_;
};

}  // namespace optcon
}  // namespace ct
