#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ParallelFor.h"
#include "ShootingIterate.h"
#include "StageEvaluator.h"

namespace ct {
namespace optcon {

/**
 * @brief The shooting of the shooting solvers: rolls out the shots of an iterate, in parallel
 * over shots, under a given start state and policy.
 *
 * Shot j covers stages k = jL .. min(K, (j+1)L) - 1 (L stages, the last shot shorter): it starts
 * at x_{jL} = start(jL), and inside it u_k = control(k, x_k), x_{k+1} = F(x_k, u_k); the defect
 * at its end is d_k = F(x_k, u_k) - x_{k+1} (the next shot's start), zero inside shots and after
 * the last stage, where the rollout ends in x_K. The stage costs and Phi(x_K) are written too.
 * One shot over the horizon is single shooting (iLQR), one stage per shot is GNMS.
 * `start(k0, x)` writes the start of the shot at stage k0, `control(k, x, scratch, u)` the control
 * at stage k (scratch: a state-sized vector it may use); both are called concurrently for different
 * shots. Nothing is allocated unless a rollout fails.
 * Usage: `ShotRollout<2, 1> r; r.configure(K, L, nThreads);
 * if (!r.run(evaluators, pool, 0, start, control, iterate)) report(r.failureMessage());`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ShotRollout {
public:
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using EvaluatorT = StageEvaluator<STATE_DIM, CONTROL_DIM>;
    using Evaluators = std::vector<std::unique_ptr<EvaluatorT>>;
    using IterateT = ShootingIterate<STATE_DIM, CONTROL_DIM>;

    //! K stages in shots of `shotLength` stages (at most K), rolled out by up to nThreads threads.
    void configure(int K, int shotLength, int nThreads);
    int numStages() const { return K_; }
    int shotLength() const { return L_; }
    int numShots() const { return (K_ + L_ - 1) / L_; }
    bool isShotStart(int k) const { return k < K_ && k % L_ == 0; }

    /**
     * Rolls out shots firstShot .. numShots() - 1 into `out` (stages before them are left alone:
     * their states, controls, costs and defects must already be there), sums nothing up. Returns
     * false, with failedStage() and failureMessage() set, when the integration or a cost threw a
     * ct::Error or gave a non-finite number; other exceptions pass through.
     */
    template <typename Start, typename Control>
    bool run(Evaluators& evaluators, ParallelFor& pool, int firstShot, Start& start,
             Control& control, IterateT& out);

    //! The first stage that failed in the last run (K for the final cost), -1 if none.
    int failedStage() const { return failedStage_; }
    const std::string& failureMessage() const { return failureMessage_; }

private:
    struct Failure {
        int stage = -1;
        std::string message;
    };
    static void record(Failure& f, int stage, const char* message);
    bool reportFailures();

    int K_ = 0, L_ = 1;
    std::vector<Failure> failures_;  // one per thread: written without locks
    int failedStage_ = -1;
    std::string failureMessage_;
};

}  // namespace optcon
}  // namespace ct

#include "ShotRollout-impl.h"
