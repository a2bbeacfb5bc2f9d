#pragma once

namespace ct {
namespace core {

template <int N, int M, typename S>
typename SensitivityIntegrator<N, M, S>::Scheme SensitivityIntegrator<N, M, S>::schemeOf(
    IntegrationType type) {
    switch (type) {
        case EULER:
        case EULERCT:
            return Scheme::EULER;
        case RK4:
        case RK4CT:
            return Scheme::RK4;
        case EULER_SYM:
            return Scheme::SYMPLECTIC_EULER;
        default:
            break;
    }
    throw ct::Error("SensitivityIntegrator: " + toString(type) +
                    " has no exact sensitivities here; use EULER, RK4 or EULER_SYM");
}

template <int N, int M, typename S>
const typename SensitivityIntegrator<N, M, S>::SystemT& SensitivityIntegrator<N, M, S>::nonNull(
    const std::shared_ptr<SystemT>& system) {
    if (!system)
        throw ct::Error("SensitivityIntegrator: the system is null");
    return *system;
}

template <int N, int M, typename S>
SensitivityIntegrator<N, M, S>::SensitivityIntegrator(
    const S& dt, const std::shared_ptr<SystemT>& system,
    const std::shared_ptr<LinearSystemT>& linearSystem, IntegrationType type, int K_sim,
    int positionDim, const S& startTime)
    : Base(nonNull(system).stateDim(), nonNull(system).controlDim()),
      system_(system->clone()),
      linearSystem_(linearSystem
                        ? linearSystem->clone()
                        : throw ct::Error("SensitivityIntegrator: the linear system is null")),
      dt_(dt),
      scheme_(schemeOf(type)),
      K_sim_(K_sim),
      positionDim_(positionDim),
      startTime_(startTime) {
    const char* where = "SensitivityIntegrator";
    checkPositiveFinite(dt, where, "dt");
    if (K_sim < 1) {
        std::ostringstream os;
        os << where << ": K_sim (substeps per step) must be >= 1, got " << K_sim;
        throw ct::Error(os.str());
    }
    const int n = this->stateDim(), m = this->controlDim();
    if (linearSystem_->stateDim() != n || linearSystem_->controlDim() != m) {
        std::ostringstream os;
        os << where << ": the linear system is " << linearSystem_->stateDim() << "x"
           << linearSystem_->controlDim() << ", the system " << n << "x" << m;
        throw ct::Error(os.str());
    }
    if (scheme_ == Scheme::SYMPLECTIC_EULER && (positionDim <= 0 || positionDim >= n)) {
        std::ostringstream os;
        os << where << ": EULER_SYM needs the position dimension p of x = [p; v], 0 < p < " << n
           << ", got " << positionDim;
        throw ct::Error(os.str());
    }
    for (StateVectorT* v : {&x_, &xStage_, &f_, &k1_, &k2_, &k3_, &k4_})
        v->setZero(n);
    for (StateMatrixT* a : {&Phi_, &PhiStage_, &Jx1_, &Jx2_, &Jx3_, &Jx4_, &Ajac_})
        a->setZero(n, n);
    for (StateControlMatrixT* b : {&Gamma_, &GammaStage_, &Ju1_, &Ju2_, &Ju3_, &Ju4_, &Bjac_})
        b->setZero(n, m);
}

template <int N, int M, typename S>
SensitivityIntegrator<N, M, S>::SensitivityIntegrator(const SensitivityIntegrator& other)
    : Base(other),
      system_(other.system_->clone()),
      linearSystem_(other.linearSystem_->clone()),
      dt_(other.dt_),
      scheme_(other.scheme_),
      K_sim_(other.K_sim_),
      positionDim_(other.positionDim_),
      startTime_(other.startTime_),
      x_(other.x_),
      xStage_(other.xStage_),
      f_(other.f_),
      k1_(other.k1_),
      k2_(other.k2_),
      k3_(other.k3_),
      k4_(other.k4_),
      Phi_(other.Phi_),
      PhiStage_(other.PhiStage_),
      Jx1_(other.Jx1_),
      Jx2_(other.Jx2_),
      Jx3_(other.Jx3_),
      Jx4_(other.Jx4_),
      Ajac_(other.Ajac_),
      Gamma_(other.Gamma_),
      GammaStage_(other.GammaStage_),
      Ju1_(other.Ju1_),
      Ju2_(other.Ju2_),
      Ju3_(other.Ju3_),
      Ju4_(other.Ju4_),
      Bjac_(other.Bjac_) {}

template <int N, int M, typename S>
void SensitivityIntegrator<N, M, S>::jacobiansAt(const StateVectorT& x, const S& t,
                                                 const ControlVectorT& u) {
    linearSystem_->getDerivatives(Ajac_, Bjac_, x, u, t);
}

template <int N, int M, typename S>
void SensitivityIntegrator<N, M, S>::substep(StateVectorT& x, const S& t, const S& h,
                                             const ControlVectorT& u, bool sens) {
    switch (scheme_) {
        case Scheme::EULER: {
            system_->computeControlledDynamics(x, t, u, f_);
            if (sens) {
                // Phi+ = (I + h A) Phi, Gamma+ = (I + h A) Gamma + h B
                jacobiansAt(x, t, u);
                assignProduct(Jx1_, Ajac_, Phi_);
                assignProduct(Ju1_, Ajac_, Gamma_);
                Phi_ += h * Jx1_;
                Gamma_ += h * (Ju1_ + Bjac_);
            }
            x += h * f_;
            break;
        }
        case Scheme::RK4: {
            const S h2 = h * S(0.5);
            const S tHalf = t + h2, tEnd = t + h;
            // Stage i: k_i = f(x_i), dk_i/dz = A(x_i) dx_i/dz (+ B(x_i) for u).
            auto stage = [&](const StateVectorT& xi, const S& ti, StateVectorT& k, StateMatrixT& Jx,
                             StateControlMatrixT& Ju, const StateMatrixT& Pi,
                             const StateControlMatrixT& Gi) {
                system_->computeControlledDynamics(xi, ti, u, k);
                if (sens) {
                    jacobiansAt(xi, ti, u);
                    assignProduct(Jx, Ajac_, Pi);
                    Ju = Bjac_;
                    addProduct(Ju, Ajac_, Gi);
                }
            };
            stage(x, t, k1_, Jx1_, Ju1_, Phi_, Gamma_);
            xStage_ = x + h2 * k1_;
            if (sens) {
                PhiStage_ = Phi_ + h2 * Jx1_;
                GammaStage_ = Gamma_ + h2 * Ju1_;
            }
            stage(xStage_, tHalf, k2_, Jx2_, Ju2_, PhiStage_, GammaStage_);
            xStage_ = x + h2 * k2_;
            if (sens) {
                PhiStage_ = Phi_ + h2 * Jx2_;
                GammaStage_ = Gamma_ + h2 * Ju2_;
            }
            stage(xStage_, tHalf, k3_, Jx3_, Ju3_, PhiStage_, GammaStage_);
            xStage_ = x + h * k3_;
            if (sens) {
                PhiStage_ = Phi_ + h * Jx3_;
                GammaStage_ = Gamma_ + h * Ju3_;
            }
            stage(xStage_, tEnd, k4_, Jx4_, Ju4_, PhiStage_, GammaStage_);
            const S h6 = h / S(6);
            x += h6 * (k1_ + S(2) * (k2_ + k3_) + k4_);
            if (sens) {
                Phi_ += h6 * (Jx1_ + S(2) * (Jx2_ + Jx3_) + Jx4_);
                Gamma_ += h6 * (Ju1_ + S(2) * (Ju2_ + Ju3_) + Ju4_);
            }
            break;
        }
        case Scheme::SYMPLECTIC_EULER: {
            const Eigen::Index np = positionDim_, nv = x.size() - positionDim_;
            // v+ = v + h f_v(p, v): the velocity rows of f at x.
            system_->computeControlledDynamics(x, t, u, f_);
            if (sens) {
                jacobiansAt(x, t, u);
                Jx1_.bottomRows(nv).noalias() = Ajac_.bottomRows(nv) * Phi_;
                Ju1_.bottomRows(nv) = Bjac_.bottomRows(nv);
                Ju1_.bottomRows(nv).noalias() += Ajac_.bottomRows(nv) * Gamma_;
                Phi_.bottomRows(nv) += h * Jx1_.bottomRows(nv);
                Gamma_.bottomRows(nv) += h * Ju1_.bottomRows(nv);
            }
            x.tail(nv) += h * f_.tail(nv);
            // p+ = p + h f_p(p, v+): the position rows of f at the updated x.
            system_->computeControlledDynamics(x, t, u, f_);
            if (sens) {
                jacobiansAt(x, t, u);
                Jx1_.topRows(np).noalias() = Ajac_.topRows(np) * Phi_;
                Ju1_.topRows(np) = Bjac_.topRows(np);
                Ju1_.topRows(np).noalias() += Ajac_.topRows(np) * Gamma_;
                Phi_.topRows(np) += h * Jx1_.topRows(np);
                Gamma_.topRows(np) += h * Ju1_.topRows(np);
            }
            x.head(np) += h * f_.head(np);
            break;
        }
    }
}

template <int N, int M, typename S>
void SensitivityIntegrator<N, M, S>::run(const StateVectorT& x, const int n,
                                         const ControlVectorT& u, bool sens) {
    const char* where = "SensitivityIntegrator";
    checkSize(x, this->stateDim(), where, "state x");
    checkSize(u, this->controlDim(), where, "control u");
    checkFinite(x, where, "state x");
    checkFinite(u, where, "control u");
    x_ = x;
    if (sens) {
        Phi_.setIdentity();
        Gamma_.setZero();
    }
    const S h = dt_ / S(double(K_sim_));
    const S t0 = startTime_ + S(double(n)) * dt_;
    for (int s = 0; s < K_sim_; ++s)
        substep(x_, t0 + S(double(s)) * h, h, u, sens);
    if (!allFinite(x_)) {
        std::ostringstream os;
        os << where << ": the state became non-finite over stage " << n;
        throw ct::Error(os.str());
    }
}

template <int N, int M, typename S>
void SensitivityIntegrator<N, M, S>::getAandB(const StateVectorT& x, const ControlVectorT& u,
                                              const int n, StateMatrixT& A,
                                              StateControlMatrixT& B) {
    run(x, n, u, true);
    A = Phi_;
    B = Gamma_;
}

template <int N, int M, typename S>
void SensitivityIntegrator<N, M, S>::propagateControlledDynamics(const StateVectorT& x, const int n,
                                                                 const ControlVectorT& u,
                                                                 StateVectorT& xNext) {
    run(x, n, u, false);
    xNext = x_;
}

}  // namespace core
}  // namespace ct
