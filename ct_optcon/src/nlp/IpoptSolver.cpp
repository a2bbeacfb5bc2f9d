#include <ct/core/common/Error.h>
#include <ct/optcon/nlp/IpoptSolver.h>

#ifdef CT_WITH_IPOPT
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpJournalist.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#endif

#include <algorithm>
#include <string>

namespace ct {
namespace optcon {

#ifdef CT_WITH_IPOPT

namespace {

using Ipopt::Index;
using Ipopt::Number;
using MapVec = Eigen::Map<Eigen::VectorXd>;
using MapConstVec = Eigen::Map<const Eigen::VectorXd>;
using MapVecI = Eigen::Map<Eigen::VectorXi>;

//! Keeps what Ipopt prints to its journal, for the derivative checker's verdict.
class CaptureJournal : public Ipopt::Journal {
public:
    CaptureJournal() : Ipopt::Journal("ct-capture", Ipopt::J_ITERSUMMARY) {}
    std::string text;

protected:
    void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
        text += str;
    }
    void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* format,
                    va_list ap) override {
        va_list copy;
        va_copy(copy, ap);
        const int length = std::vsnprintf(nullptr, 0, format, copy);
        va_end(copy);
        if (length <= 0)
            return;
        std::string line(static_cast<size_t>(length) + 1, '\0');
        std::vsnprintf(&line[0], line.size(), format, ap);
        line.pop_back();
        text += line;
    }
    void FlushBufferImpl() override {}
};

/**
 * The Nlp as Ipopt's TNLP. Evaluation errors (a ct::Error from the program, non-finite values)
 * return false, which makes Ipopt shorten the step; the first message is kept for the report.
 */
class NlpAdapter : public Ipopt::TNLP {
public:
    explicit NlpAdapter(std::shared_ptr<Nlp> nlp) : nlp_(std::move(nlp)) {}

    bool warmStart = false;
    bool exactHessian = false;
    std::string firstError;
    std::vector<NlpIterationRecord>* records = nullptr;
    Number finalObjective = 0.0;

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                      IndexStyleEnum& index_style) override {
        return guard([&] {
            n = static_cast<Index>(nlp_->getVarCount());
            m = static_cast<Index>(nlp_->getConstraintsCount());
            nnz_jac_g = static_cast<Index>(nlp_->getNonZeroJacobianCount());
            nnz_h_lag = exactHessian ? static_cast<Index>(nlp_->getNonZeroHessianCount()) : 0;
            index_style = TNLP::C_STYLE;
        });
    }
    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                         Number* g_u) override {
        return guard([&] {
            MapVec xl(x_l, n), xu(x_u, n), gl(g_l, m), gu(g_u, m);
            nlp_->getVariableBounds(xl, xu, static_cast<size_t>(n));
            nlp_->getConstraintBounds(gl, gu, static_cast<size_t>(m));
        });
    }
    bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                            Index m, bool init_lambda, Number* lambda) override {
        return guard([&] {
            const OptVector& w = *nlp_->getOptVector();
            if (init_x) {
                MapVec xs(x, n);
                if (warmStart)
                    xs = w.getOptimizationVars();
                else
                    nlp_->getInitialGuess(static_cast<size_t>(n), xs);
            }
            const bool haveMultipliers = w.getConstraintMultipliers().size() == m &&
                                         w.getLowerBoundMultipliers().size() == n;
            if (init_z || init_lambda) {
                if (!haveMultipliers)
                    throw ct::Error("Ipopt asked for multipliers that no solve produced");
                if (init_z) {
                    MapVec(z_L, n) = w.getLowerBoundMultipliers();
                    MapVec(z_U, n) = w.getUpperBoundMultipliers();
                }
                if (init_lambda)
                    MapVec(lambda, m) = w.getConstraintMultipliers();
            }
        });
    }
    bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override {
        return guard([&] {
            point(n, x, new_x);
            obj_value = nlp_->evaluateCostFun();
        });
    }
    bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override {
        return guard([&] {
            point(n, x, new_x);
            MapVec g(grad_f, n);
            nlp_->evaluateCostGradient(static_cast<size_t>(n), g);
        });
    }
    bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
        return guard([&] {
            point(n, x, new_x);
            MapVec values(g, m);
            nlp_->evaluateConstraints(values);
        });
    }
    bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index nele_jac, Index* iRow,
                    Index* jCol, Number* values) override {
        return guard([&] {
            if (!values) {
                MapVecI r(iRow, nele_jac), c(jCol, nele_jac);
                nlp_->getSparsityPatternJacobian(nele_jac, r, c);
                return;
            }
            point(n, x, new_x);
            MapVec v(values, nele_jac);
            nlp_->evaluateConstraintJacobian(nele_jac, v);
        });
    }
    bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m,
                const Number* lambda, bool, Index nele_hess, Index* iRow, Index* jCol,
                Number* values) override {
        return guard([&] {
            if (!values) {
                MapVecI r(iRow, nele_hess), c(jCol, nele_hess);
                nlp_->getSparsityPatternHessian(nele_hess, r, c);
                return;
            }
            point(n, x, new_x);
            MapVec v(values, nele_hess);
            MapConstVec l(lambda, m);
            nlp_->evaluateHessian(nele_hess, v, obj_factor, l);
        });
    }
    void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                           const Number* z_U, Index m, const Number*, const Number* lambda,
                           Number obj_value, const Ipopt::IpoptData*,
                           Ipopt::IpoptCalculatedQuantities*) override {
        finalObjective = obj_value;
        guard([&] {
            nlp_->extractOptimizationVars(MapConstVec(x, n), true);
            nlp_->extractIpoptSolution(MapConstVec(x, n), MapConstVec(z_L, n), MapConstVec(z_U, n),
                                       MapConstVec(lambda, m));
        });
    }
    bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr,
                               Number inf_du, Number, Number, Number, Number, Number, Index,
                               const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) override {
        if (records)
            records->push_back(NlpIterationRecord{iter, obj_value, inf_pr, inf_du});
        return true;
    }

private:
    void point(Index n, const Number* x, bool new_x) {
        nlp_->extractOptimizationVars(MapConstVec(x, n), new_x);
    }
    template <typename F>
    bool guard(F&& f) {
        try {
            f();
            return true;
        } catch (const std::exception& e) {
            if (firstError.empty())
                firstError = e.what();
            return false;
        }
    }

    std::shared_ptr<Nlp> nlp_;
};

NlpStatus statusOf(Ipopt::ApplicationReturnStatus s) {
    using namespace Ipopt;
    switch (s) {
        case Solve_Succeeded:
            return NlpStatus::SOLVED;
        case Solved_To_Acceptable_Level:
        case Feasible_Point_Found:
            return NlpStatus::ACCEPTABLE;
        case Maximum_Iterations_Exceeded:
            return NlpStatus::MAX_ITERATIONS;
        case Maximum_CpuTime_Exceeded:
            return NlpStatus::MAX_TIME;
        case Infeasible_Problem_Detected:
            return NlpStatus::INFEASIBLE;
        default:
            return NlpStatus::FAILED;
    }
}

std::string messageOf(Ipopt::ApplicationReturnStatus s) {
    using namespace Ipopt;
    switch (s) {
        case Solve_Succeeded:
            return "Ipopt: optimal solution found";
        case Solved_To_Acceptable_Level:
            return "Ipopt: solved to an acceptable level";
        case Infeasible_Problem_Detected:
            return "Ipopt: converged to a point of local infeasibility";
        case Search_Direction_Becomes_Too_Small:
            return "Ipopt: the search direction became too small";
        case Diverging_Iterates:
            return "Ipopt: the iterates diverge";
        case User_Requested_Stop:
            return "Ipopt: stopped on request";
        case Feasible_Point_Found:
            return "Ipopt: feasible point found";
        case Maximum_Iterations_Exceeded:
            return "Ipopt: maximum number of iterations exceeded";
        case Restoration_Failed:
            return "Ipopt: the restoration phase failed (the constraints may be infeasible)";
        case Error_In_Step_Computation:
            return "Ipopt: error in the step computation";
        case Maximum_CpuTime_Exceeded:
            return "Ipopt: maximum CPU time exceeded";
        case Not_Enough_Degrees_Of_Freedom:
            return "Ipopt: not enough degrees of freedom (more equality constraints than "
                   "variables)";
        case Invalid_Problem_Definition:
            return "Ipopt: invalid problem definition";
        case Invalid_Option:
            return "Ipopt: invalid option (is the linear solver available?)";
        case Invalid_Number_Detected:
            return "Ipopt: an evaluation returned a non-finite number";
        default:
            return "Ipopt: internal error or exception (status " + std::to_string(int(s)) + ")";
    }
}

}  // namespace

struct IpoptSolver::Impl {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    Ipopt::SmartPtr<NlpAdapter> adapter;
    Ipopt::SmartPtr<CaptureJournal> journal;
};

IpoptSolver::IpoptSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings)
    : NlpSolver(std::move(nlp), settings), impl_(std::make_unique<Impl>()) {
    impl_->adapter = new NlpAdapter(nlp_);
    impl_->adapter->records = &records_;
    configure(settings);
}

IpoptSolver::~IpoptSolver() = default;

bool IpoptSolver::isAvailable() {
    return true;
}

void IpoptSolver::configure(const NlpSolverSettings& settings) {
    settings.validate();
    settings_ = settings;
    const IpoptSettings& s = settings_.ipoptSettings_;
    if (s.hessian_approximation_ == "exact" && !nlp_->hasHessian())
        throw ct::Error(
            "IpoptSolver: hessian_approximation_ is 'exact' but the program provides no Hessian "
            "of the Lagrangian; use 'limited-memory'");
    // A fresh application: options set before do not linger (warm start, iteration limits).
    impl_->app = IpoptApplicationFactory();
    // The derivative checker's verdict is read from a journal of our own; only then is one kept
    // (formatting every iteration's output costs time in MPC loops).
    impl_->journal = nullptr;
    if (s.derivativeTest_ != "none") {
        impl_->journal = new CaptureJournal();
        impl_->app->Jnlst()->AddJournal(Ipopt::GetRawPtr(impl_->journal));
    }
    Ipopt::SmartPtr<Ipopt::OptionsList> o = impl_->app->Options();
    o->SetNumericValue("tol", s.tol_);
    o->SetNumericValue("constr_viol_tol", s.constr_viol_tol_);
    o->SetIntegerValue("max_iter", s.max_iter_);
    o->SetNumericValue("resto.tol", s.restoTol_);
    o->SetNumericValue("acceptable_tol", s.acceptableTol_);
    o->SetNumericValue("resto.acceptable_tol", s.restoAcceptableTol_);
    o->SetStringValue("linear_scaling_on_demand", s.linear_scaling_on_demand_);
    o->SetStringValue("hessian_approximation", s.hessian_approximation_);
    o->SetStringValue("nlp_scaling_method", s.nlp_scaling_method_);
    o->SetIntegerValue("print_level", s.printLevel_);
    o->SetStringValue("print_user_options", s.print_user_options_);
    o->SetIntegerValue("print_frequency_iter", s.print_frequency_iter_);
    o->SetStringValue("derivative_test", s.derivativeTest_);
    o->SetNumericValue("derivative_test_tol", s.derivativeTestTol_);
    o->SetNumericValue("derivative_test_perturbation", s.derivativeTestPerturbation_);
    o->SetNumericValue("point_perturbation_radius", s.point_perturbation_radius_);
    o->SetStringValue("linear_system_scaling", s.linearSystemScaling_);
    o->SetStringValue("linear_solver", s.linear_solver_);
    o->SetNumericValue("max_cpu_time", s.maxCpuTime_);
    if (s.printLevel_ == 0)
        o->SetStringValue("sb", "yes");  // no banner either
    const Ipopt::ApplicationReturnStatus init = impl_->app->Initialize();
    if (init != Ipopt::Solve_Succeeded)
        throw ct::Error("IpoptSolver: Ipopt failed to initialise (" + messageOf(init) + ")");
    impl_->adapter->exactHessian = s.hessian_approximation_ == "exact";
    impl_->adapter->warmStart = false;
    isInitialized_ = true;
}

void IpoptSolver::prepareWarmStart(size_t maxIterations) {
    if (status_ == NlpStatus::NOT_STARTED)
        throw ct::Error("IpoptSolver::prepareWarmStart: no solve to start from yet");
    Ipopt::SmartPtr<Ipopt::OptionsList> o = impl_->app->Options();
    o->SetStringValue("warm_start_init_point", "yes");
    o->SetNumericValue("warm_start_bound_push", 1e-9);
    o->SetNumericValue("warm_start_slack_bound_push", 1e-9);
    o->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    o->SetNumericValue("mu_init", 1e-6);
    if (maxIterations > size_t(1000000))
        throw ct::Error("IpoptSolver::prepareWarmStart: maxIterations must be <= 1e6, got " +
                        std::to_string(maxIterations));
    o->SetIntegerValue("max_iter", static_cast<int>(maxIterations));
    impl_->adapter->warmStart = true;
}

bool IpoptSolver::solve() {
    // The bounds are checked here, not inside Ipopt: Ipopt 3.11 leaks its index arrays when
    // get_bounds_info fails, and the message is clearer from here.
    {
        const Eigen::Index n = static_cast<Eigen::Index>(nlp_->getVarCount());
        const Eigen::Index m = static_cast<Eigen::Index>(nlp_->getConstraintsCount());
        Eigen::VectorXd lb(std::max<Eigen::Index>(n, m)), ub(lb.size());
        MapVec gl(lb.data(), m), gu(ub.data(), m);
        nlp_->getConstraintBounds(gl, gu, static_cast<size_t>(m));
    }
    NlpAdapter& a = *impl_->adapter;
    a.firstError.clear();
    if (Ipopt::IsValid(impl_->journal))
        impl_->journal->text.clear();
    records_.clear();
    const Ipopt::ApplicationReturnStatus s = impl_->app->OptimizeTNLP(impl_->adapter);
    status_ = statusOf(s);
    statusMessage_ = messageOf(s);
    if (!a.firstError.empty())
        statusMessage_ += "; first evaluation error: " + a.firstError;
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
    iterations_ = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
    objective_ = a.finalObjective;
    return verdict("IpoptSolver");
}

int IpoptSolver::derivativeCheckErrors() const {
    if (!Ipopt::IsValid(impl_->journal))
        return -1;
    const std::string& text = impl_->journal->text;
    if (text.find("No errors detected by derivative checker") != std::string::npos)
        return 0;
    const std::string detected = "Derivative checker detected ";
    const size_t at = text.find(detected);
    if (at == std::string::npos)
        return -1;
    return std::atoi(text.c_str() + at + detected.size());
}

#else  // CT_WITH_IPOPT

struct IpoptSolver::Impl {};

IpoptSolver::IpoptSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings)
    : NlpSolver(std::move(nlp), settings) {
    throw ct::Error("IpoptSolver: ct was built without Ipopt (CT_WITH_IPOPT=OFF)");
}
IpoptSolver::~IpoptSolver() = default;
bool IpoptSolver::isAvailable() {
    return false;
}
void IpoptSolver::configure(const NlpSolverSettings&) {}
bool IpoptSolver::solve() {
    return false;
}
void IpoptSolver::prepareWarmStart(size_t) {}
int IpoptSolver::derivativeCheckErrors() const {
    return -1;
}

#endif  // CT_WITH_IPOPT

}  // namespace optcon
}  // namespace ct
