#pragma once

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace ct {
namespace optcon {

namespace lq_subproblem_detail {
inline double seconds(std::chrono::steady_clock::time_point a,
                      std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}
}  // namespace lq_subproblem_detail

template <int N, int M>
void LQSubproblem<N, M>::configure(int K, int stateDim, int controlDim,
                                   const RiccatiRegularization& reg) {
    K_ = K;
    problem_ = std::make_shared<ProblemT>(K, stateDim, controlDim);
    stageReady_ = std::vector<std::atomic<int>>(static_cast<std::size_t>(K) + 1);
    if (!solver_)
        solver_ = std::make_shared<GNRiccatiSolver<N, M>>();
    solver_->setRegularization(reg);
    solver_->setProblem(problem_);
    failedPhase_ = Phase::NONE;
}

template <int N, int M>
void LQSubproblem<N, M>::setSolver(const std::shared_ptr<SolverT>& solver) {
    if (!solver)
        throw ct::Error("NLOptConSolver::setLQSolver: the LQ solver is null");
    solver->setRegularization(solver_->getRegularization());
    solver->setProblem(problem_);
    solver_ = solver;
}

template <int N, int M>
template <typename Derived>
LQStepModel LQSubproblem<N, M>::step(const Eigen::MatrixBase<Derived>& dx0,
                                     bool fixedInitialState) {
    problem_->dx0_ = dx0;
    solver_->computeStatesAndControls();
    return lqStepModel(*problem_, solver_->getSolutionState(), solver_->getSolutionControl(),
                       fixedInitialState, false);
}

template <int N, int M>
double LQSubproblem<N, M>::stepCurvature(bool fixedInitialState) const {
    return lqStepModel(*problem_, solver_->getSolutionState(), solver_->getSolutionControl(),
                       fixedInitialState, true)
        .curvature;
}

template <int N, int M>
template <typename Linearize>
void LQSubproblem<N, M>::prepare(ParallelFor& pool, bool pipelined, Linearize& linearize) {
    failedPhase_ = Phase::NONE;
    timeLinearization_ = timeLQSolve_ = 0.0;
    if (pipelined && pool.size() > 1 && solver_->supportsStagewiseBackwardPass()) {
        preparePipelined(pool, linearize);
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
        pool.run(K_ + 1, linearize);
    } catch (...) {
        failedPhase_ = Phase::LINEARIZATION;
        throw;
    }
    const auto t1 = std::chrono::steady_clock::now();
    timeLinearization_ = lq_subproblem_detail::seconds(t0, t1);
    try {
        solver_->solve();
    } catch (...) {
        failedPhase_ = Phase::FACTORIZATION;
        throw;
    }
    timeLQSolve_ = lq_subproblem_detail::seconds(t1, std::chrono::steady_clock::now());
}

template <int N, int M>
template <typename Linearize>
void LQSubproblem<N, M>::preparePipelined(ParallelFor& pool, Linearize& linearize) {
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
    auto claim = [&](int t) {
        // Checked before taking a number, so that a long wait cannot wind the counter around.
        if (nextStage.load(std::memory_order_relaxed) < 0)
            return false;
        const int k = nextStage.fetch_sub(1, std::memory_order_relaxed);
        if (k < 0)
            return false;
        try {
            linearize(k, t);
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
        if (i != 0) {
            while (claim(t)) {
            }
            return;
        }
        auto waitFor = [&](int k) {
            while (!stageReady_[static_cast<std::size_t>(k)].load(std::memory_order_acquire))
                if (!claim(t))
                    std::this_thread::yield();
            return !linearizationFailed.load();
        };
        // A failed linearisation ends the pass (reported below); a failed backward stage
        // throws out of the pool, which waits for the others to finish their claims.
        if (!waitFor(K_))
            return;
        solver_->beginBackwardPass();
        for (int k = K_ - 1; k >= 0; --k) {
            if (!waitFor(k))
                return;
            solver_->backwardStage(k);
        }
    };
    try {
        pool.run(pool.size(), role);
    } catch (...) {
        failedPhase_ = Phase::FACTORIZATION;
        throw;
    }
    if (foreignException) {
        failedPhase_ = Phase::LINEARIZATION;
        std::rethrow_exception(foreignException);
    }
    if (linearizationFailed) {
        failedPhase_ = Phase::LINEARIZATION;
        throw ct::Error(linearizationError);
    }
    try {
        solver_->endBackwardPass();
    } catch (...) {
        failedPhase_ = Phase::FACTORIZATION;
        throw;
    }
    // The phases overlap: the linearisation's time runs until its last stage is done, the LQ
    // solve's from then on (the backward pass's remainder).
    const double total = lq_subproblem_detail::seconds(t0, clock::now());
    timeLinearization_ = std::min(total, 1e-9 * double(linearizationNs.load()));
    timeLQSolve_ = total - timeLinearization_;
}

}  // namespace optcon
}  // namespace ct
