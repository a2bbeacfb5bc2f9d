#include <ct/core/common/Error.h>
#include <ct/optcon/nlp/NloptSolver.h>

#ifdef CT_WITH_NLOPT
#include <nlopt.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

namespace ct {
namespace optcon {

#ifdef CT_WITH_NLOPT

namespace {

using MapVec = Eigen::Map<Eigen::VectorXd>;
using MapConstVec = Eigen::Map<const Eigen::VectorXd>;

}  // namespace

/**
 * The program in NLopt's form. NLopt wants each constraint as c(w) <= 0 (or = 0) with a dense
 * gradient row: rows with lb = ub give h = g - lb, the others g - ub <= 0 and lb - g <= 0 for
 * each finite bound. Values and the Jacobian are computed once per point and shared by the
 * equality and inequality callbacks.
 */
struct NloptSolver::Impl {
    explicit Impl(Nlp& program) : nlp(program) {}

    Nlp& nlp;
    int n = 0, m = 0, nnz = 0;
    Eigen::VectorXd gLb, gUb, g, jac, lastX;
    Eigen::VectorXi jRow, jCol;
    Eigen::MatrixXd dense;  // m x n Jacobian
    bool haveX = false, valuesAt = false, jacobianAt = false;
    std::vector<int> equalities;                       // rows
    std::vector<std::pair<int, double>> inequalities;  // (row, sign): sign (g - bound) <= 0
    std::vector<double> inequalityBound;
    std::string firstError;
    std::vector<NlpIterationRecord>* records = nullptr;
    double lastViolation = 0.0;
    int evaluations = 0;

    void setup() {
        n = static_cast<int>(nlp.getVarCount());
        m = static_cast<int>(nlp.getConstraintsCount());
        nnz = static_cast<int>(nlp.getNonZeroJacobianCount());
        gLb.resize(m);
        gUb.resize(m);
        MapVec lb(gLb.data(), m), ub(gUb.data(), m);
        nlp.getConstraintBounds(lb, ub, static_cast<size_t>(m));
        jRow.resize(nnz);
        jCol.resize(nnz);
        Eigen::Map<Eigen::VectorXi> r(jRow.data(), nnz), c(jCol.data(), nnz);
        nlp.getSparsityPatternJacobian(nnz, r, c);
        g.resize(m);
        jac.resize(nnz);
        dense.setZero(m, n);
        equalities.clear();
        inequalities.clear();
        inequalityBound.clear();
        for (int i = 0; i < m; ++i) {
            if (gLb(i) == gUb(i)) {
                equalities.push_back(i);
                continue;
            }
            if (std::isfinite(gUb(i))) {
                inequalities.emplace_back(i, 1.0);
                inequalityBound.push_back(gUb(i));
            }
            if (std::isfinite(gLb(i))) {
                inequalities.emplace_back(i, -1.0);
                inequalityBound.push_back(gLb(i));
            }
        }
        haveX = valuesAt = jacobianAt = false;
    }

    void at(const double* x) {
        if (haveX && std::memcmp(x, lastX.data(), sizeof(double) * size_t(n)) == 0)
            return;
        lastX = MapConstVec(x, n);
        haveX = true;
        valuesAt = jacobianAt = false;
        nlp.extractOptimizationVars(MapConstVec(x, n), true);
    }
    void values() {
        if (valuesAt)
            return;
        MapVec v(g.data(), m);
        nlp.evaluateConstraints(v);
        valuesAt = true;
        lastViolation = 0.0;
        for (int i = 0; i < m; ++i)
            lastViolation = std::max({lastViolation, g(i) - gUb(i), gLb(i) - g(i)});
    }
    void jacobian() {
        if (jacobianAt)
            return;
        MapVec v(jac.data(), nnz);
        nlp.evaluateConstraintJacobian(nnz, v);
        dense.setZero();
        for (int k = 0; k < nnz; ++k)
            dense(jRow(k), jCol(k)) += jac(k);
        jacobianAt = true;
    }

    double objective(const double* x, double* grad) {
        at(x);
        const double f = nlp.evaluateCostFun();
        if (grad) {
            MapVec gr(grad, n);
            nlp.evaluateCostGradient(static_cast<size_t>(n), gr);
        }
        ++evaluations;
        if (records) {
            double violation = lastViolation;
            if (m > 0) {
                values();
                violation = lastViolation;
            }
            records->push_back(NlpIterationRecord{evaluations, f, violation,
                                                  std::numeric_limits<double>::quiet_NaN()});
        }
        return f;
    }
    void equality(double* result, const double* x, double* grad) {
        at(x);
        values();
        for (size_t k = 0; k < equalities.size(); ++k)
            result[k] = g(equalities[k]) - gLb(equalities[k]);
        if (grad) {
            jacobian();
            for (size_t k = 0; k < equalities.size(); ++k)
                for (int j = 0; j < n; ++j)
                    grad[k * size_t(n) + size_t(j)] = dense(equalities[k], j);
        }
    }
    void inequality(double* result, const double* x, double* grad) {
        at(x);
        values();
        for (size_t k = 0; k < inequalities.size(); ++k) {
            const int row = inequalities[k].first;
            const double sign = inequalities[k].second;
            result[k] = sign * (g(row) - inequalityBound[k]);
        }
        if (grad) {
            jacobian();
            for (size_t k = 0; k < inequalities.size(); ++k)
                for (int j = 0; j < n; ++j)
                    grad[k * size_t(n) + size_t(j)] =
                        inequalities[k].second * dense(inequalities[k].first, j);
        }
    }

    // Callbacks: a ct::Error (or any exception) stops NLopt; the message is kept.
    template <typename F>
    void guarded(F&& f) {
        try {
            f();
        } catch (const nlopt::forced_stop&) {
            throw;
        } catch (const std::exception& e) {
            if (firstError.empty())
                firstError = e.what();
            throw nlopt::forced_stop();
        }
    }
    static double objectiveCallback(unsigned, const double* x, double* grad, void* data) {
        auto* self = static_cast<Impl*>(data);
        double f = 0.0;
        self->guarded([&] { f = self->objective(x, grad); });
        return f;
    }
    static void equalityCallback(unsigned, double* result, unsigned, const double* x, double* grad,
                                 void* data) {
        auto* self = static_cast<Impl*>(data);
        self->guarded([&] { self->equality(result, x, grad); });
    }
    static void inequalityCallback(unsigned, double* result, unsigned, const double* x,
                                   double* grad, void* data) {
        auto* self = static_cast<Impl*>(data);
        self->guarded([&] { self->inequality(result, x, grad); });
    }
};

NloptSolver::NloptSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings)
    : NlpSolver(std::move(nlp), settings), impl_(std::make_unique<Impl>(*nlp_)) {
    impl_->records = &records_;
    configure(settings);
}

NloptSolver::~NloptSolver() = default;

bool NloptSolver::isAvailable() {
    return true;
}

void NloptSolver::configure(const NlpSolverSettings& settings) {
    settings.validate();
    settings_ = settings;
    impl_->setup();
    if (settings_.nloptSettings_.algorithm_ == NloptAlgorithm::MMA && !impl_->equalities.empty())
        throw ct::Error("NloptSolver: MMA handles inequality constraints only, the program has " +
                        std::to_string(impl_->equalities.size()) +
                        " equality rows (lb = ub); use SLSQP or AUGLAG");
    isInitialized_ = true;
}

void NloptSolver::prepareWarmStart(size_t maxIterations) {
    if (status_ == NlpStatus::NOT_STARTED)
        throw ct::Error("NloptSolver::prepareWarmStart: no solve to start from yet");
    if (maxIterations < 1 || maxIterations > size_t(100000000))
        throw ct::Error("NloptSolver::prepareWarmStart: maxIterations must be in [1, 1e8], got " +
                        std::to_string(maxIterations));
    warmMaxEvaluations_ = static_cast<int>(maxIterations);  // for the next solve only
    warmStart_ = true;
}

bool NloptSolver::solve() {
    Impl& d = *impl_;
    NloptSettings s = settings_.nloptSettings_;
    if (warmStart_)
        s.maxEvaluations_ = warmMaxEvaluations_;
    const unsigned n = static_cast<unsigned>(d.n);
    nlopt::algorithm algorithm = nlopt::LD_SLSQP;
    if (s.algorithm_ == NloptAlgorithm::MMA)
        algorithm = nlopt::LD_MMA;
    else if (s.algorithm_ == NloptAlgorithm::AUGLAG)
        algorithm = nlopt::AUGLAG;
    nlopt::opt opt(algorithm, n);
    if (s.algorithm_ == NloptAlgorithm::AUGLAG) {
        nlopt::opt local(nlopt::LD_LBFGS, n);
        local.set_ftol_rel(s.ftol_rel_);
        local.set_xtol_rel(s.xtol_rel_);
        opt.set_local_optimizer(local);
    }
    Eigen::VectorXd lb(d.n), ub(d.n), x(d.n);
    MapVec lbm(lb.data(), d.n), ubm(ub.data(), d.n), xm(x.data(), d.n);
    nlp_->getVariableBounds(lbm, ubm, n);
    if (warmStart_)
        x = nlp_->getOptimizationVars();
    else
        nlp_->getInitialGuess(n, xm);
    // NLopt rejects a start outside the bounds; clamp it.
    x = x.cwiseMax(lb).cwiseMin(ub);
    opt.set_lower_bounds(std::vector<double>(lb.data(), lb.data() + d.n));
    opt.set_upper_bounds(std::vector<double>(ub.data(), ub.data() + d.n));
    opt.set_min_objective(&Impl::objectiveCallback, &d);
    if (!d.equalities.empty())
        opt.add_equality_mconstraint(&Impl::equalityCallback, &d,
                                     std::vector<double>(d.equalities.size(), s.constraintTol_));
    if (!d.inequalities.empty())
        opt.add_inequality_mconstraint(
            &Impl::inequalityCallback, &d,
            std::vector<double>(d.inequalities.size(), s.constraintTol_));
    opt.set_ftol_rel(s.ftol_rel_);
    opt.set_xtol_rel(s.xtol_rel_);
    opt.set_maxeval(s.maxEvaluations_);
    if (s.maxTimeSeconds_ > 0.0)
        opt.set_maxtime(s.maxTimeSeconds_);

    d.firstError.clear();
    d.haveX = false;
    d.evaluations = 0;
    records_.clear();
    std::vector<double> xs(x.data(), x.data() + d.n);
    double f = 0.0;
    nlopt::result result = nlopt::FAILURE;
    std::string failure;
    int restarts = 0;
    // NLopt's generic failure mostly comes from a line search (L-BFGS inside AUGLAG, SLSQP) that
    // cannot improve on a point that is already (near) optimal; NLopt leaves that point in xs.
    // Restarting from it either converges at once or fails again, then it is reported.
    constexpr int kMaxRestarts = 2;
    for (;;) {
        failure.clear();
        try {
            result = opt.optimize(xs, f);
        } catch (const nlopt::forced_stop&) {
            failure = d.firstError.empty() ? "forced stop" : "evaluation error: " + d.firstError;
            break;
        } catch (const nlopt::roundoff_limited&) {
            result = nlopt::ROUNDOFF_LIMITED;  // usable, only not to the tolerances
            f = opt.last_optimum_value();
        } catch (const std::runtime_error& e) {
            failure = e.what();
            if (d.firstError.empty() && restarts < kMaxRestarts &&
                d.evaluations < s.maxEvaluations_) {
                ++restarts;
                opt.set_maxeval(s.maxEvaluations_ - d.evaluations);
                continue;
            }
            if (!d.firstError.empty())
                failure += "; evaluation error: " + d.firstError;
        } catch (const std::exception& e) {
            failure = e.what();
        }
        break;
    }
    warmStart_ = false;
    iterations_ = d.evaluations;
    objective_ = f;
    if (!failure.empty()) {
        status_ = NlpStatus::FAILED;
        statusMessage_ = "NLopt " + toString(s.algorithm_) + ": " + failure + " after " +
                         std::to_string(d.evaluations) + " evaluations";
        return verdict("NloptSolver");
    }
    // The final point, its constraint values and the violation.
    const MapConstVec xFinal(xs.data(), d.n);
    d.at(xs.data());
    double violation = 0.0;
    if (d.m > 0) {
        d.values();
        violation = d.lastViolation;
    }
    const Eigen::VectorXd none = Eigen::VectorXd::Zero(d.n), noLambda = Eigen::VectorXd::Zero(d.m);
    nlp_->extractIpoptSolution(xFinal, MapConstVec(none.data(), d.n), MapConstVec(none.data(), d.n),
                               MapConstVec(noLambda.data(), d.m));
    std::ostringstream os;
    os << "NLopt " << toString(s.algorithm_) << ": ";
    switch (result) {
        case nlopt::SUCCESS:
        case nlopt::STOPVAL_REACHED:
        case nlopt::FTOL_REACHED:
        case nlopt::XTOL_REACHED:
        case nlopt::ROUNDOFF_LIMITED:
            status_ = NlpStatus::SOLVED;
            os << (result == nlopt::FTOL_REACHED       ? "converged (ftol_rel reached)"
                   : result == nlopt::XTOL_REACHED     ? "converged (xtol_rel reached)"
                   : result == nlopt::ROUNDOFF_LIMITED ? "converged to round-off"
                                                       : "converged");
            break;
        case nlopt::MAXEVAL_REACHED:
            status_ = NlpStatus::MAX_ITERATIONS;
            os << "maximum number of evaluations (" << s.maxEvaluations_ << ") reached";
            break;
        case nlopt::MAXTIME_REACHED:
            status_ = NlpStatus::MAX_TIME;
            os << "time limit reached";
            break;
        default:
            status_ = NlpStatus::FAILED;
            os << "failed (NLopt result " << int(result) << ")";
            break;
    }
    os << ", " << d.evaluations << " evaluations, f = " << f << ", max violation " << violation;
    if (restarts > 0)
        os << " (restarted " << restarts << "x after NLopt's generic failure)";
    // A stop at the tolerances with the constraints still violated is not a solution.
    if ((status_ == NlpStatus::SOLVED) && violation > 1e3 * s.constraintTol_ && violation > 1e-6) {
        status_ = NlpStatus::INFEASIBLE;
        os << " (constraints not met)";
    }
    statusMessage_ = os.str();
    if (s.printLevel_ > 0)
        std::cout << summary();
    return verdict("NloptSolver");
}

std::string NloptSolver::summary() const {
    std::ostringstream os;
    os << "  eval        objective   max violation\n";
    const size_t count = records_.size();
    const size_t stride = std::max<size_t>(1, count / 20);
    for (size_t i = 0; i < count; ++i) {
        if (i % stride != 0 && i + 1 != count)
            continue;
        const NlpIterationRecord& r = records_[i];
        os << std::setw(6) << r.iteration << "  " << std::setw(15) << std::setprecision(8)
           << r.objective << "  " << std::setw(14) << std::setprecision(3) << r.primalInfeasibility
           << "\n";
    }
    os << statusMessage_ << "\n";
    return os.str();
}

#else  // CT_WITH_NLOPT

struct NloptSolver::Impl {};

NloptSolver::NloptSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings)
    : NlpSolver(std::move(nlp), settings) {
    throw ct::Error("NloptSolver: ct was built without NLopt (CT_WITH_NLOPT=OFF)");
}
NloptSolver::~NloptSolver() = default;
bool NloptSolver::isAvailable() {
    return false;
}
void NloptSolver::configure(const NlpSolverSettings&) {}
bool NloptSolver::solve() {
    return false;
}
void NloptSolver::prepareWarmStart(size_t) {}
std::string NloptSolver::summary() const {
    return "";
}

#endif  // CT_WITH_NLOPT

}  // namespace optcon
}  // namespace ct
