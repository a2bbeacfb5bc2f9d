#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

namespace ct {
namespace optcon {

template <int N, int M>
struct NLOptConSolver<N, M>::Worker {
    std::shared_ptr<core::ControlledSystem<N, M>> system;
    std::shared_ptr<core::ConstantController<N, M>> controller;
    std::unique_ptr<core::Integrator<N>> integrator;
    std::shared_ptr<core::LinearSystem<N, M>> linearSystem;
    std::unique_ptr<core::SensitivityApproximation<N, M>> approximation;
    std::unique_ptr<core::SensitivityIntegrator<N, M>> sensitivity;
    std::unique_ptr<CostFunctionQuadratic<N, M>> cost;
    ControlVectorT zeroControl;
};

namespace nloc_detail {
inline double seconds(std::chrono::steady_clock::time_point a,
                      std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}
}  // namespace nloc_detail

template <int N, int M>
NLOptConSolver<N, M>::NLOptConSolver(const ProblemT& problem, const NLOptConSettings& settings)
    : problem_(problem), settings_(settings) {
    configure(settings);
}

template <int N, int M>
NLOptConSolver<N, M>::~NLOptConSolver() = default;

template <int N, int M>
void NLOptConSolver<N, M>::configure(const NLOptConSettings& settings) {
    settings.validate();
    checkSettingsFit(problem_.getTimeHorizon(), settings);  // before anything changes
    settings_ = settings;
    build();
}

template <int N, int M>
int NLOptConSolver<N, M>::checkSettingsFit(double tf, const NLOptConSettings& s) {
    const int K = static_cast<int>(std::lround(tf / s.dt));
    if (K < 1 || std::abs(K * s.dt - tf) > 1e-9 * std::max(1.0, tf)) {
        std::ostringstream os;
        os << "NLOptConSolver: the time horizon " << tf << " is not a positive multiple of dt "
           << s.dt;
        throw ct::Error(os.str());
    }
    if (s.useSensitivityIntegrator) {
        const auto t = s.integrator;
        if (t != core::EULER && t != core::EULERCT && t != core::RK4 && t != core::RK4CT &&
            t != core::EULER_SYM)
            throw ct::Error(
                "NLOptConSolver: useSensitivityIntegrator supports the integrators "
                "EULER, EULERCT, RK4, RK4CT and EULER_SYM, not " +
                core::toString(t));
    }
    return K;
}

template <int N, int M>
void NLOptConSolver<N, M>::build() {
    initialized_ = prepared_ = false;  // until the new workspaces exist and a guess is set
    problem_.verify();
    K_ = checkSettingsFit(problem_.getTimeHorizon(), settings_);
    shotLength_ = std::min(settings_.shotLength(K_), K_);
    const int n = problem_.stateDim(), m = problem_.controlDim();

    workers_.clear();
    for (int t = 0; t < settings_.nThreads; ++t) {
        auto w = std::make_unique<Worker>();
        w->system.reset(problem_.getNonlinearSystem()->clone());
        w->controller = std::make_shared<core::ConstantController<N, M>>(ControlVectorT::Zero(m));
        w->system->setController(w->controller);
        w->integrator = std::make_unique<core::Integrator<N>>(w->system, settings_.integrator);
        w->linearSystem.reset(problem_.getLinearSystem()->clone());
        if (settings_.useSensitivityIntegrator)
            w->sensitivity = std::make_unique<core::SensitivityIntegrator<N, M>>(
                settings_.dt, w->system, w->linearSystem, settings_.integrator, settings_.K_sim);
        else
            w->approximation = std::make_unique<core::SensitivityApproximation<N, M>>(
                settings_.dt, w->linearSystem, settings_.discretization);
        w->cost.reset(problem_.getCostFunction()->clone());
        w->zeroControl = ControlVectorT::Zero(m);
        workers_.push_back(std::move(w));
    }
    pool_ = std::make_unique<ParallelFor>(settings_.nThreads);

    const std::size_t K = static_cast<std::size_t>(K_);
    x_.assign(K + 1, StateVectorT::Zero(n));
    xc_ = x_;
    u_.assign(K, ControlVectorT::Zero(m));
    uc_ = u_;
    d_.assign(K, StateVectorT::Zero(n));
    dc_ = d_;
    stageCost_.assign(K + 1, 0.0);
    stageCostC_ = stageCost_;

    lq_ = std::make_shared<LQOCProblem<N, M>>(K_, n, m);
    stageReady_ = std::vector<std::atomic<int>>(K + 1);
    RiccatiRegularization reg;
    reg.epsilon = settings_.epsilon;
    reg.fixedHessianCorrection = settings_.fixedHessianCorrection;
    if (!lqSolver_)
        lqSolver_ = std::make_shared<GNRiccatiSolver<N, M>>();
    lqSolver_->setRegularization(reg);
    lqSolver_->setProblem(lq_);

    records_.clear();
    records_.reserve(static_cast<std::size_t>(std::max(settings_.max_iterations, 1)) + 1);
    initialized_ = prepared_ = false;
    status_ = SolverStatus::NOT_STARTED;
    iteration_ = 0;
}

template <int N, int M>
void NLOptConSolver<N, M>::propagate(Worker& w, int k, const StateVectorT& x,
                                     const ControlVectorT& u, StateVectorT& xNext) {
    if (w.sensitivity) {
        w.sensitivity->propagateControlledDynamics(x, k, u, xNext);
    } else {
        w.controller->setControl(u);
        xNext = x;
        w.integrator->integrate_n_steps(xNext, k * settings_.dt,
                                        static_cast<std::size_t>(settings_.K_sim),
                                        settings_.dt / settings_.K_sim);
    }
}

template <int N, int M>
double NLOptConSolver<N, M>::stageCost(Worker& w, int k, const StateVectorT& x,
                                       const ControlVectorT& u) {
    w.cost->setCurrentStateAndControl(x, u, costTimeOffset_ + k * settings_.dt);
    return settings_.dt * w.cost->evaluateIntermediate();
}

template <int N, int M>
double NLOptConSolver<N, M>::finalCost(Worker& w, const StateVectorT& x) {
    w.cost->setCurrentStateAndControl(x, w.zeroControl, costTimeOffset_ + K_ * settings_.dt);
    return w.cost->evaluateTerminal();
}

template <int N, int M>
void NLOptConSolver<N, M>::linearizeStage(Worker& w, int k) {
    auto& lq = *lq_;
    const double dt = settings_.dt;
    if (k == K_) {
        w.cost->setCurrentStateAndControl(x_[k], w.zeroControl, costTimeOffset_ + K_ * dt);
        const auto& a = w.cost->terminal();
        lq.Q_[k] = a.lxx;
        lq.qv_[k] = a.lx;
        lq.q_[k] = a.value;
        return;
    }
    if (w.sensitivity)
        w.sensitivity->getAandB(x_[k], u_[k], k, lq.A_[k], lq.B_[k]);
    else
        w.approximation->getAandB(x_[k], u_[k], k, lq.A_[k], lq.B_[k]);
    lq.b_[k] = d_[k];
    w.cost->setCurrentStateAndControl(x_[k], u_[k], costTimeOffset_ + k * dt);
    const auto& a = w.cost->intermediate();
    lq.Q_[k] = dt * a.lxx;
    lq.P_[k] = dt * a.lux;
    lq.R_[k] = dt * a.luu;
    lq.qv_[k] = dt * a.lx;
    lq.rv_[k] = dt * a.lu;
    lq.q_[k] = dt * a.value;
}

template <int N, int M>
bool NLOptConSolver<N, M>::rolloutCandidate(double alpha, bool useStep) {
    const auto& dx = lqSolver_->getSolutionState();
    const auto& L = lqSolver_->getFeedback();
    const auto& lv = lqSolver_->get_lv();
    const int numShots = (K_ + shotLength_ - 1) / shotLength_;
    std::atomic<bool> finite{true};
    auto shot = [&](int s, int t) {
        Worker& w = *workers_[static_cast<std::size_t>(t)];
        const int k0 = s * shotLength_, k1 = std::min(K_, k0 + shotLength_);
        xc_[k0] = (k0 == 0) ? problem_.getInitialState() : x_[k0];
        if (useStep && k0 > 0)
            xc_[k0].noalias() += alpha * dx[k0];
        for (int k = k0; k < k1; ++k) {
            uc_[k] = u_[k];
            if (useStep) {
                uc_[k].noalias() += alpha * lv[k];
                dc_[k] = xc_[k] - x_[k];  // dc_ as scratch for the state deviation
                uc_[k].noalias() += L[k] * dc_[k];
            }
            const bool lastOfShot = (k + 1 == k1) && (k1 < K_);
            StateVectorT& next = lastOfShot ? dc_[k] : xc_[k + 1];
            try {
                propagate(w, k, xc_[k], uc_[k], next);
            } catch (const ct::Error&) {
                finite = false;  // a non-finite state: the integrator stopped
                return;
            }
            stageCostC_[k] = stageCost(w, k, xc_[k], uc_[k]);
            if (!lastOfShot)
                dc_[k].setZero();
        }
    };
    try {
        pool_->run(numShots, shot);
    } catch (const ct::Error&) {
        return false;
    }
    if (!finite.load())
        return false;
    // Defects at shot ends need the next shot's start state.
    for (int s = 1; s < numShots; ++s) {
        const int k = s * shotLength_ - 1;
        dc_[k] -= xc_[k + 1];
    }
    try {
        stageCostC_[K_] = finalCost(*workers_[0], xc_[K_]);
    } catch (const ct::Error&) {
        return false;
    }
    for (int k = 0; k <= K_; ++k)
        if (!std::isfinite(stageCostC_[k]) || (k < K_ && !uc_[k].allFinite()))
            return false;
    return true;
}

template <int N, int M>
double NLOptConSolver<N, M>::candidateCostAndDefects(double& defectNorm) const {
    double cost = 0.0;
    for (double c : stageCostC_)
        cost += c;
    defectNorm = 0.0;
    for (const auto& d : dc_)
        defectNorm += d.template lpNorm<1>();
    return cost;
}

template <int N, int M>
void NLOptConSolver<N, M>::acceptCandidate() {
    cost_ = candidateCostAndDefects(defectNorm_);
    x_.swap(xc_);
    u_.swap(uc_);
    d_.swap(dc_);
    stageCost_.swap(stageCostC_);
}

template <int N, int M>
void NLOptConSolver<N, M>::setInitialGuess(const PolicyT& initialGuess) {
    const char* where = "NLOptConSolver::setInitialGuess";
    if (initialGuess.empty())
        throw ct::Error(std::string(where) + ": the initial guess is empty");
    const auto& xr = initialGuess.x_ref();
    const auto& uff = initialGuess.uff();
    const auto& Kfb = initialGuess.K();
    if (static_cast<int>(uff.size()) != K_) {
        std::ostringstream os;
        os << where << ": the initial guess has " << uff.size() << " control entries, the problem "
           << K_ << " stages (tf / dt)";
        throw ct::Error(os.str());
    }
    const int n = problem_.stateDim(), m = problem_.controlDim();
    if (xr.front().size() != n || uff.front().size() != m)
        throw ct::Error(std::string(where) +
                        ": the initial guess has the wrong state or control "
                        "dimension");
    // Shots are independent: they roll out in parallel, each from its own start.
    const int numShots = (K_ + shotLength_ - 1) / shotLength_;
    auto shot = [&](int s, int t) {
        Worker& w = *workers_[static_cast<std::size_t>(t)];
        const int k0 = s * shotLength_, k1 = std::min(K_, k0 + shotLength_);
        xc_[k0] = (k0 == 0) ? problem_.getInitialState() : xr[k0];
        for (int k = k0; k < k1; ++k) {
            dc_[k] = xc_[k] - xr[k];  // dc_ as scratch for the state deviation
            uc_[k] = uff[k];
            uc_[k].noalias() += Kfb[k] * dc_[k];
            const bool lastOfShot = (k + 1 == k1) && (k1 < K_);
            StateVectorT& next = lastOfShot ? dc_[k] : xc_[k + 1];
            try {
                propagate(w, k, xc_[k], uc_[k], next);
            } catch (const ct::Error& e) {
                throw ct::Error(std::string(where) +
                                ": the rollout of the initial guess failed at "
                                "stage " +
                                std::to_string(k) + ": " + e.what());
            }
            if (lastOfShot)
                dc_[k] -= xr[k + 1];
            else
                dc_[k].setZero();
            stageCostC_[k] = stageCost(w, k, xc_[k], uc_[k]);
        }
    };
    pool_->run(numShots, shot);
    Worker& w = *workers_[0];
    stageCostC_[K_] = finalCost(w, xc_[K_]);
    acceptCandidate();
    if (!std::isfinite(cost_))
        throw ct::Error(std::string(where) + ": the cost of the initial guess is not finite");
    initialized_ = true;
    prepared_ = false;
    status_ = SolverStatus::NOT_STARTED;
    iteration_ = 0;
    records_.clear();
}

template <int N, int M>
bool NLOptConSolver<N, M>::shiftIterate(int stages) {
    if (!initialized_ || shotLength_ != 1 || stages <= 0 || stages >= K_)
        return false;
    const int keep = K_ - stages;
    for (int k = 0; k < keep; ++k) {
        xc_[k] = x_[k + stages];
        uc_[k] = u_[k + stages];
        dc_[k] = d_[k + stages];
        stageCostC_[k] = stageCost_[k + stages];
    }
    // The tail holds the last state and control, each stage its own shot; the last one ends
    // where its rollout does (no defect), as in setInitialGuess.
    Worker& w = *workers_[0];
    for (int k = keep; k < K_; ++k) {
        xc_[k] = x_[K_];
        uc_[k] = u_[K_ - 1];
    }
    try {
        for (int k = keep; k < K_; ++k) {
            StateVectorT& next = (k + 1 < K_) ? dc_[k] : xc_[K_];
            propagate(w, k, xc_[k], uc_[k], next);
            if (k + 1 < K_)
                dc_[k] -= x_[K_];
            else
                dc_[k].setZero();
            stageCostC_[k] = stageCost(w, k, xc_[k], uc_[k]);
        }
        stageCostC_[K_] = finalCost(w, xc_[K_]);
    } catch (const ct::Error& e) {
        throw ct::Error(std::string("NLOptConSolver::shiftIterate: the rollout of the new tail "
                                    "failed: ") +
                        e.what());
    }
    double defects = 0.0;
    if (!std::isfinite(candidateCostAndDefects(defects)))  // checked before anything moves
        throw ct::Error(
            "NLOptConSolver::shiftIterate: the cost of the shifted iterate is not finite");
    acceptCandidate();
    prepared_ = false;
    status_ = SolverStatus::NOT_STARTED;
    iteration_ = 0;
    records_.clear();
    return true;
}

template <int N, int M>
void NLOptConSolver<N, M>::prepareIteration() {
    if (!initialized_)
        throw ct::Error("NLOptConSolver: no initial guess (call setInitialGuess first)");
    current_ = IterationRecord();
    if (pool_->size() > 1 && settings_.pipelineBackwardPass &&
        lqSolver_->supportsStagewiseBackwardPass()) {
        prepareIterationPipelined();
        prepared_ = true;
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto stage = [&](int k, int t) { linearizeStage(*workers_[static_cast<std::size_t>(t)], k); };
    try {
        pool_->run(K_ + 1, stage);
    } catch (const ct::Error& e) {
        lastError_ = std::string("linearisation failed: ") + e.what();
        status_ = SolverStatus::NON_FINITE;
        prepared_ = false;
        throw;
    }
    const auto t1 = std::chrono::steady_clock::now();
    current_.timeLinearization = nloc_detail::seconds(t0, t1);
    try {
        lqSolver_->solve();
    } catch (const ct::Error& e) {
        lastError_ = e.what();
        status_ = SolverStatus::DIVERGED;
        prepared_ = false;
        throw;
    }
    current_.timeLQSolve = nloc_detail::seconds(t1, std::chrono::steady_clock::now());
    prepared_ = true;
}

template <int N, int M>
void NLOptConSolver<N, M>::prepareIterationPipelined() {
    // The backward pass needs stage k only when it gets there, so it runs behind the
    // linearisation instead of after it: stages are claimed from the last one down; one thread
    // runs the Riccati recursion and, while its next stage is not ready, linearises one itself.
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    std::atomic<int> nextStage{K_}, linearized{0};
    std::atomic<bool> linearizationFailed{false};
    std::atomic<long long> linearizationNs{0};
    for (auto& r : stageReady_)
        r.store(0, std::memory_order_relaxed);
    // The first failure, written once by the thread that failed first. Any exception is caught
    // so that the stage is still marked ready: the backward pass must never wait for a stage
    // that nobody will deliver.
    std::string linearizationError;
    std::exception_ptr foreignException;  // not a ct::Error: rethrown as it is
    std::mutex errorMutex;
    auto claim = [&](Worker& w) {
        // Checked before taking a number, so that a long wait cannot wind the counter around.
        if (nextStage.load(std::memory_order_relaxed) < 0)
            return false;
        const int k = nextStage.fetch_sub(1, std::memory_order_relaxed);
        if (k < 0)
            return false;
        try {
            linearizeStage(w, k);
        } catch (const ct::Error& e) {
            std::lock_guard<std::mutex> lock(errorMutex);
            if (!linearizationFailed.exchange(true))
                linearizationError = e.what();
        } catch (...) {
            std::lock_guard<std::mutex> lock(errorMutex);
            if (!linearizationFailed.exchange(true))
                foreignException = std::current_exception();
        }
        stageReady_[static_cast<std::size_t>(k)].store(1, std::memory_order_release);
        if (linearized.fetch_add(1) + 1 == K_ + 1)
            linearizationNs.store(
                std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - t0).count());
        return true;
    };
    auto role = [&](int i, int t) {
        Worker& w = *workers_[static_cast<std::size_t>(t)];
        if (i != 0) {
            while (claim(w)) {
            }
            return;
        }
        auto waitFor = [&](int k) {
            while (!stageReady_[static_cast<std::size_t>(k)].load(std::memory_order_acquire))
                if (!claim(w))
                    std::this_thread::yield();
            return !linearizationFailed.load();
        };
        // A failed linearisation ends the pass (reported below); a failed backward stage
        // throws out of the pool, which waits for the others to finish their claims.
        if (!waitFor(K_))
            return;
        lqSolver_->beginBackwardPass();
        for (int k = K_ - 1; k >= 0; --k) {
            if (!waitFor(k))
                return;
            lqSolver_->backwardStage(k);
        }
    };
    try {
        pool_->run(pool_->size(), role);
    } catch (const ct::Error& e) {
        lastError_ = e.what();
        status_ = SolverStatus::DIVERGED;
        prepared_ = false;
        throw;
    }
    if (foreignException) {
        lastError_ = "linearisation failed (not a ct::Error)";
        status_ = SolverStatus::NON_FINITE;
        prepared_ = false;
        std::rethrow_exception(foreignException);
    }
    if (linearizationFailed) {
        lastError_ = "linearisation failed: " + linearizationError;
        status_ = SolverStatus::NON_FINITE;
        prepared_ = false;
        throw ct::Error(lastError_);
    }
    // The phases overlap: the linearisation's time runs until its last stage is done, the LQ
    // solve's from then on (the backward pass's remainder).
    const double total = nloc_detail::seconds(t0, clock::now());
    current_.timeLinearization = std::min(total, 1e-9 * double(linearizationNs.load()));
    current_.timeLQSolve = total - current_.timeLinearization;
}

template <int N, int M>
bool NLOptConSolver<N, M>::finishIteration() {
    if (!prepared_) {
        try {
            prepareIteration();
        } catch (const ct::Error&) {
            return false;  // status and message are set
        }
    }
    prepared_ = false;
    const auto t0 = std::chrono::steady_clock::now();
    lq_->dx0_ = problem_.getInitialState() - x_[0];
    lqSolver_->computeStatesAndControls();
    const auto& dx = lqSolver_->getSolutionState();
    const auto& du = lqSolver_->getSolutionControl();
    double dmerit = 0.0;
    bool finite = true;
    // A new initial state is taken in full at every step size, so dx_0 is not part of the
    // directional derivative along alpha.
    const bool x0Changed = (problem_.getInitialState() - x_[0]).cwiseAbs().maxCoeff() > 0.0;
    for (int k = 0; k <= K_; ++k) {
        finite = finite && dx[k].allFinite();
        if (k > 0 || !x0Changed)
            dmerit += lq_->qv_[k].dot(dx[k]);
        if (k < K_) {
            finite = finite && du[k].allFinite();
            dmerit += lq_->rv_[k].dot(du[k]);
        }
    }
    const double rho = settings_.meritFunctionRho;
    dmerit -= rho * defectNorm_;
    const auto t1 = std::chrono::steady_clock::now();
    current_.timeLQSolve += nloc_detail::seconds(t0, t1);
    ++iteration_;
    current_.iteration = iteration_;
    if (!finite || !std::isfinite(dmerit)) {
        status_ = SolverStatus::NON_FINITE;
        lastError_ = "the LQ step is not finite";
        record();
        return false;
    }

    const auto& ls = settings_.lineSearchSettings;
    using TYPE = LineSearchSettings::TYPE;
    // The baseline: the current iterate, or, after a change of the initial state, the current
    // policy rolled out from the new one (alpha = 0), which every candidate must beat.
    double merit0 = getMerit();
    bool baselineFromNewStart = false;
    if (x0Changed && rolloutCandidate(0.0, true)) {
        double dn = 0.0;
        merit0 = candidateCostAndDefects(dn) + rho * dn;
        baselineFromNewStart = true;
    }
    double alpha = ls.alpha_0, meritNew = merit0, firstMerit = merit0;
    bool accepted = false, anyFinite = false;
    int steps = 0;
    auto tPrev = t1;
    for (; steps < (ls.type == TYPE::NONE ? 1 : ls.maxIterations); ++steps) {
        const bool ok = rolloutCandidate(alpha, true);
        double dn = 0.0;
        const double c = ok ? candidateCostAndDefects(dn) : 0.0;
        const double merit = ok ? c + rho * dn : std::numeric_limits<double>::infinity();
        const auto tNow = std::chrono::steady_clock::now();
        (steps == 0 ? current_.timeRollout : current_.timeLineSearch) +=
            nloc_detail::seconds(tPrev, tNow);
        tPrev = tNow;
        if (steps == 0)
            firstMerit = merit;
        if (ok) {
            anyFinite = true;
            const bool decrease = merit < merit0;
            const bool armijo =
                dmerit < 0.0 ? merit <= merit0 + ls.armijo_parameter * alpha * dmerit : decrease;
            bool accept = false;
            switch (ls.type) {
                case TYPE::NONE:
                    accept = true;
                    break;
                case TYPE::SIMPLE:
                    accept = decrease;
                    break;
                case TYPE::ARMIJO:
                    accept = armijo;
                    break;
                case TYPE::GOLDSTEIN:
                    accept =
                        armijo && (steps == 0 || dmerit >= 0.0 ||
                                   merit >= merit0 + (1.0 - ls.armijo_parameter) * alpha * dmerit);
                    break;
            }
            if (ls.debugPrint)
                std::cout << "line search: alpha " << alpha << ", merit " << merit << " (was "
                          << merit0 << ")" << (accept ? " accepted" : "") << "\n";
            if (accept) {
                acceptCandidate();
                meritNew = getMerit();
                accepted = true;
                break;
            }
        }
        alpha *= ls.n_alpha;
    }
    current_.lineSearchSteps = steps + (accepted ? 1 : 0);
    current_.alpha = accepted ? alpha : 0.0;

    if (accepted) {
        const double improvement = merit0 - meritNew;
        const bool smallChange = std::abs(improvement) <= settings_.min_cost_improvement;
        status_ = (smallChange && defectNorm_ <= settings_.maxDefectSum) ? SolverStatus::CONVERGED
                                                                         : SolverStatus::ITERATING;
    } else if (!anyFinite) {
        status_ = SolverStatus::NON_FINITE;
        lastError_ = "every line-search candidate had a non-finite rollout or cost";
    } else {
        // At the optimum no step decreases the merit beyond rounding: that is convergence.
        const double noise = 1e-13 * std::max(1.0, std::abs(merit0));
        const bool atOptimum =
            std::abs(firstMerit - merit0) <= std::max(settings_.min_cost_improvement, noise) &&
            std::abs(dmerit) <= std::max(settings_.min_cost_improvement, noise);
        status_ = (atOptimum && defectNorm_ <= settings_.maxDefectSum)
                      ? SolverStatus::CONVERGED
                      : SolverStatus::LINE_SEARCH_FAILED;
        if (status_ == SolverStatus::LINE_SEARCH_FAILED)
            lastError_ = "no step size decreased the merit function";
    }
    if (!accepted && baselineFromNewStart && rolloutCandidate(0.0, true)) {
        // Move onto the new initial state anyway, so that the next iteration starts from it.
        acceptCandidate();
    }
    record();
    if (settings_.debugPrint)
        std::cout << "NLOptConSolver iteration " << iteration_ << ": cost " << cost_ << ", defects "
                  << defectNorm_ << ", alpha " << current_.alpha << ", " << toString(status_)
                  << "\n";
    return status_ == SolverStatus::ITERATING;
}

template <int N, int M>
void NLOptConSolver<N, M>::record() {
    current_.cost = cost_;
    current_.merit = getMerit();
    current_.defectNorm = defectNorm_;
    // A bounded log: the oldest record goes, so that long MPC runs never reallocate.
    if (records_.size() == records_.capacity())
        records_.erase(records_.begin());
    records_.push_back(current_);
}

template <int N, int M>
bool NLOptConSolver<N, M>::runIteration() {
    try {
        prepareIteration();
    } catch (const ct::Error&) {
        return false;
    }
    return finishIteration();
}

template <int N, int M>
bool NLOptConSolver<N, M>::solve() {
    if (!initialized_)
        throw ct::Error("NLOptConSolver::solve: no initial guess (call setInitialGuess first)");
    records_.clear();
    iteration_ = 0;
    status_ = SolverStatus::ITERATING;
    for (int i = 0; i < settings_.max_iterations && runIteration(); ++i) {
    }
    if (status_ == SolverStatus::ITERATING)
        status_ = SolverStatus::MAX_ITERATIONS;
    if (settings_.printSummary)
        std::cout << summary();
    return status_ == SolverStatus::CONVERGED;
}

template <int N, int M>
const typename NLOptConSolver<N, M>::PolicyT& NLOptConSolver<N, M>::getSolution() {
    const auto& L = lqSolver_->getFeedback();
    gains_.assign(L.begin(), L.end());  // reuses its storage
    policy_.update(x_, u_, gains_, settings_.dt, 0.0);
    return policy_;
}

template <int N, int M>
core::StateTrajectory<N> NLOptConSolver<N, M>::getStateTrajectory() const {
    return core::StateTrajectory<N>(x_, settings_.dt, 0.0);
}

template <int N, int M>
core::ControlTrajectory<M> NLOptConSolver<N, M>::getControlTrajectory() const {
    return core::ControlTrajectory<M>(u_, settings_.dt, 0.0);
}

template <int N, int M>
std::string NLOptConSolver<N, M>::summary() const {
    std::ostringstream os;
    os << "NLOptConSolver (" << toString(settings_.nlocp_algorithm);
    if (settings_.nlocp_algorithm == NLOptConSettings::GNMS && shotLength_ > 1)
        os << "(" << shotLength_ << ")";
    os << ", K = " << K_ << ", " << settings_.nThreads << " thread(s)): " << toString(status_)
       << "\n";
    os << " iter          cost         merit    defects    alpha  ls   rollout[ms]  lin[ms]   "
          "lq[ms]  search[ms]\n";
    for (const auto& r : records_) {
        os << std::setw(5) << r.iteration << std::setw(14) << std::setprecision(7) << r.cost
           << std::setw(14) << r.merit << std::setw(11) << std::setprecision(3) << r.defectNorm
           << std::setw(9) << std::setprecision(3) << r.alpha << std::setw(4) << r.lineSearchSteps
           << std::fixed << std::setprecision(3) << std::setw(14) << 1e3 * r.timeRollout
           << std::setw(9) << 1e3 * r.timeLinearization << std::setw(9) << 1e3 * r.timeLQSolve
           << std::setw(12) << 1e3 * r.timeLineSearch << std::defaultfloat << "\n";
    }
    return os.str();
}

template <int N, int M>
void NLOptConSolver<N, M>::changeTimeHorizon(double tf) {
    if (!(tf > 0.0) || !std::isfinite(tf))
        throw ct::Error("NLOptConSolver::changeTimeHorizon: tf must be finite and > 0, got " +
                        std::to_string(tf));
    checkSettingsFit(tf, settings_);  // throws before anything changes
    problem_.setTimeHorizon(tf);
    build();
}

template <int N, int M>
void NLOptConSolver<N, M>::setCostTimeOffset(double t0) {
    if (!std::isfinite(t0))
        throw ct::Error("NLOptConSolver::setCostTimeOffset: the offset is not finite");
    costTimeOffset_ = t0;
    prepared_ = false;  // the cost expansion of a prepared iteration used the old clock
}

template <int N, int M>
void NLOptConSolver<N, M>::changeInitialState(const StateVectorT& x0) {
    problem_.setInitialState(x0);  // the next finishIteration steps to it
}

template <int N, int M>
void NLOptConSolver<N, M>::changeCostFunction(const typename ProblemT::CostPtr& cost) {
    problem_.setCostFunction(cost);
    for (auto& w : workers_)
        w->cost.reset(cost->clone());
    prepared_ = false;
    if (initialized_) {
        // The merit baseline must be the current iterate scored with the new cost.
        if (!rolloutCandidate(0.0, false))
            throw ct::Error(
                "NLOptConSolver::changeCostFunction: the new cost is not finite on "
                "the current trajectory");
        acceptCandidate();
    }
}

template <int N, int M>
void NLOptConSolver<N, M>::changeNonlinearSystem(const typename ProblemT::SystemPtr& system) {
    problem_.setNonlinearSystem(system);
    const bool had = initialized_;
    const StateArrayT x = x_;
    const ControlArrayT u = u_;
    build();
    if (had) {
        // Keep the iterate; recompute its defects and cost with the new dynamics.
        FeedbackArrayT K(static_cast<std::size_t>(K_),
                         FeedbackMatrixT::Zero(problem_.controlDim(), problem_.stateDim()));
        setInitialGuess(PolicyT(x, u, K, settings_.dt));
    }
}

template <int N, int M>
void NLOptConSolver<N, M>::setLQSolver(const std::shared_ptr<LQOCSolver<N, M>>& lqSolver) {
    if (!lqSolver)
        throw ct::Error("NLOptConSolver::setLQSolver: the LQ solver is null");
    lqSolver->setRegularization(lqSolver_->getRegularization());
    lqSolver->setProblem(lq_);
    lqSolver_ = lqSolver;
    prepared_ = false;
}

template <int N, int M>
void NLOptConSolver<N, M>::changeLinearSystem(const typename ProblemT::LinearPtr& linearSystem) {
    problem_.setLinearSystem(linearSystem);
    for (auto& w : workers_) {
        w->linearSystem.reset(linearSystem->clone());
        if (settings_.useSensitivityIntegrator)
            w->sensitivity = std::make_unique<core::SensitivityIntegrator<N, M>>(
                settings_.dt, w->system, w->linearSystem, settings_.integrator, settings_.K_sim);
        else
            w->approximation = std::make_unique<core::SensitivityApproximation<N, M>>(
                settings_.dt, w->linearSystem, settings_.discretization);
    }
    prepared_ = false;
}

}  // namespace optcon
}  // namespace ct
