#pragma once

#include <algorithm>
#include <cmath>

namespace ct {
namespace optcon {

template <int N, int M>
void ShotRollout<N, M>::configure(int K, int shotLength, int nThreads) {
    K_ = K;
    L_ = std::max(1, std::min(shotLength, K));
    failures_.assign(static_cast<std::size_t>(std::max(nThreads, 1)), Failure());
    failedStage_ = -1;
    failureMessage_.clear();
}

template <int N, int M>
void ShotRollout<N, M>::record(Failure& f, int stage, const char* message) {
    if (f.stage < 0 || stage < f.stage) {
        f.stage = stage;
        f.message = message;
    }
}

template <int N, int M>
bool ShotRollout<N, M>::reportFailures() {
    const Failure* first = nullptr;
    for (const auto& f : failures_)
        if (f.stage >= 0 && (!first || f.stage < first->stage))
            first = &f;
    if (!first)
        return false;
    failedStage_ = first->stage;
    failureMessage_ = first->message;
    return true;
}

template <int N, int M>
template <typename Start, typename Control>
bool ShotRollout<N, M>::run(Evaluators& evaluators, ParallelFor& pool, int firstShot, Start& start,
                            Control& control, IterateT& out) {
    failedStage_ = -1;
    for (auto& f : failures_)
        f.stage = -1;
    auto shot = [&](int i, int t) {
        EvaluatorT& e = *evaluators[static_cast<std::size_t>(t)];
        Failure& failure = failures_[static_cast<std::size_t>(t)];
        const int k0 = (firstShot + i) * L_, k1 = std::min(K_, k0 + L_);
        start(k0, out.x[k0]);
        for (int k = k0; k < k1; ++k) {
            control(k, out.x[k], out.d[k], out.u[k]);  // d_k is the scratch until it is set
            if (!out.u[k].allFinite()) {
                record(failure, k, "the control is not finite");
                return;
            }
            const bool lastOfShot = (k + 1 == k1) && (k1 < K_);
            StateVectorT& next = lastOfShot ? out.d[k] : out.x[k + 1];
            try {
                e.propagate(k, out.x[k], out.u[k], next);
                out.stageCost[k] = e.stageCost(k, out.x[k], out.u[k]);
                out.stageViolation[k] = e.stageViolation(k, out.x[k], out.u[k]);
            } catch (const ct::Error& error) {
                record(failure, k, error.what());  // e.g. the integrator met a non-finite state
                return;
            }
            if (!next.allFinite()) {
                record(failure, k, "the state is not finite");
                return;
            }
            if (!std::isfinite(out.stageCost[k])) {
                record(failure, k, "the stage cost is not finite");
                return;
            }
            if (!std::isfinite(out.stageViolation[k])) {
                record(failure, k, "the constraints are not finite");
                return;
            }
            if (!lastOfShot)
                out.d[k].setZero();
        }
    };
    pool.run(numShots() - firstShot, shot);
    if (reportFailures())
        return false;
    // Defects at shot ends need the next shot's start state.
    for (int s = firstShot + 1; s < numShots(); ++s) {
        const int k = s * L_ - 1;
        out.d[k] -= out.x[k + 1];
    }
    Failure& failure = failures_.front();
    try {
        out.stageCost[K_] = evaluators.front()->finalCost(out.x[K_]);
        out.stageViolation[K_] = evaluators.front()->finalViolation(out.x[K_]);
        if (!std::isfinite(out.stageCost[K_]))
            record(failure, K_, "the final cost is not finite");
        else if (!std::isfinite(out.stageViolation[K_]))
            record(failure, K_, "the terminal constraints are not finite");
    } catch (const ct::Error& error) {
        record(failure, K_, error.what());
    }
    return !reportFailures();
}

}  // namespace optcon
}  // namespace ct
