#include <ct/core/common/Error.h>
#include <ct/optcon/common/ConfigFile.h>
#include <ct/optcon/common/SettingsReader.h>
#include <ct/optcon/nloc/NLOptConSettings.h>

#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

namespace ct {
namespace optcon {

namespace {

using boost::property_tree::ptree;
using detail::apply;
using detail::Handlers;
using detail::Reader;

}  // namespace

std::string toString(NLOptConSettings::NLOCP_ALGORITHM algorithm) {
    switch (algorithm) {
        case NLOptConSettings::GNMS:
            return "GNMS";
        case NLOptConSettings::ILQR:
            return "ILQR";
        default:
            return "unknown";
    }
}

std::string toString(NLOptConSettings::APPROXIMATION a) {
    using A = NLOptConSettings::APPROXIMATION;
    switch (a) {
        case A::FORWARD_EULER:
            return "Forward_euler";
        case A::BACKWARD_EULER:
            return "Backward_euler";
        case A::SYMPLECTIC_EULER:
            return "Symplectic_euler";
        case A::TUSTIN:
            return "Tustin";
        case A::MATRIX_EXPONENTIAL:
            return "Matrix_exponential";
    }
    return "unknown";
}

std::string toString(LineSearchSettings::TYPE type) {
    switch (type) {
        case LineSearchSettings::TYPE::NONE:
            return "NONE";
        case LineSearchSettings::TYPE::SIMPLE:
            return "SIMPLE";
        case LineSearchSettings::TYPE::ARMIJO:
            return "ARMIJO";
        case LineSearchSettings::TYPE::GOLDSTEIN:
            return "GOLDSTEIN";
    }
    return "unknown";
}

void LineSearchSettings::validate() const {
    std::ostringstream os;
    if (!(alpha_0 > 0.0 && alpha_0 <= 1.0))
        os << "alpha_0 must be in (0, 1], got " << alpha_0;
    else if (!(n_alpha > 0.0 && n_alpha < 1.0))
        os << "n_alpha must be in (0, 1), got " << n_alpha;
    else if (maxIterations < 1)
        os << "maxIterations must be >= 1, got " << maxIterations;
    else if (!(armijo_parameter > 0.0 && armijo_parameter < 0.5))
        os << "armijo_parameter must be in (0, 0.5), got " << armijo_parameter;
    if (!os.str().empty())
        throw ct::Error("LineSearchSettings: " + os.str());
}

std::string toString(NLOptConSettings::LQOCP_SOLVER solver) {
    switch (solver) {
        case NLOptConSettings::GNRICCATI_SOLVER:
            return "GNRICCATI_SOLVER";
        case NLOptConSettings::HPIPM_SOLVER:
            return "HPIPM_SOLVER";
        case NLOptConSettings::IPM_SOLVER:
            return "IPM_SOLVER";
    }
    return "unknown";
}

int NLOptConSettings::computeK(double T) const {
    const double stages = T / dt;
    if (!std::isfinite(stages) || stages < 0.0 || stages > kMaxStages + 0.5) {
        std::ostringstream os;
        os << "NLOptConSettings::computeK: the time horizon " << T << " over dt " << dt
           << " is not between 0 and " << kMaxStages << " stages";
        throw ct::Error(os.str());
    }
    return static_cast<int>(std::lround(stages));
}

void NLOptConSettings::validate() const {
    std::ostringstream os;
    if (nlocp_algorithm != GNMS && nlocp_algorithm != ILQR)
        os << "unknown nlocp_algorithm " << static_cast<int>(nlocp_algorithm);
    else if (!(dt > 0.0) || !std::isfinite(dt))
        os << "dt must be finite and > 0, got " << dt;
    else if (K_sim < 1 || K_sim > kMaxSubsteps)
        os << "K_sim must be in [1, " << kMaxSubsteps << "], got " << K_sim;
    else if (K_shot < 1)
        os << "K_shot must be >= 1, got " << K_shot;
    else if (!(epsilon >= 0.0) || !std::isfinite(epsilon))
        os << "epsilon must be finite and >= 0, got " << epsilon;
    else if (max_iterations < 1 || max_iterations > kMaxIterations)
        os << "max_iterations must be in [1, " << kMaxIterations << "], got " << max_iterations;
    else if (!(min_cost_improvement >= 0.0))
        os << "min_cost_improvement must be >= 0, got " << min_cost_improvement;
    else if (!(maxDefectSum >= 0.0))
        os << "maxDefectSum must be >= 0, got " << maxDefectSum;
    else if (!(meritFunctionRho >= 0.0) || !std::isfinite(meritFunctionRho))
        os << "meritFunctionRho must be finite and >= 0, got " << meritFunctionRho;
    else if (!(maxConstraintViolation >= 0.0))
        os << "maxConstraintViolation must be >= 0, got " << maxConstraintViolation;
    else if (lqocp_solver != GNRICCATI_SOLVER && lqocp_solver != HPIPM_SOLVER &&
             lqocp_solver != IPM_SOLVER)
        os << "unknown lqocp_solver " << static_cast<int>(lqocp_solver);
    else if (nThreads < 1 || nThreads > kMaxThreads)
        os << "nThreads must be in [1, " << kMaxThreads << "], got " << nThreads;
    else if (nThreadsEigen < 1 || nThreadsEigen > kMaxThreads)
        os << "nThreadsEigen must be in [1, " << kMaxThreads << "], got " << nThreadsEigen;
    if (!os.str().empty())
        throw ct::Error("NLOptConSettings: " + os.str());
    lineSearchSettings.validate();
    try {
        lqoc_solver_settings.ipmSettings().validate();
    } catch (const ct::Error& e) {
        throw ct::Error(std::string("NLOptConSettings: lqoc_solver_settings: ") + e.what());
    }
}

void NLOptConSettings::load(const std::string& filename, bool verbose, const std::string& ns) {
    const ptree tree = readConfigFile(filename);
    const auto block = tree.get_child_optional(ns);
    if (!block)
        throw ct::Error("settings file '" + filename + "': no block named '" + ns + "'");
    const Reader r(filename, ns);
    NLOptConSettings s = *this;
    const std::map<std::string, core::IntegrationType> integrators = {
        {"euler", core::EULER},
        {"rk4", core::RK4},
        {"modified_midpoint", core::MODIFIED_MIDPOINT},
        {"ode45", core::ODE45},
        {"rk5variable", core::RK5VARIABLE},
        {"rk78", core::RK78},
        {"bulirschstoer", core::BULIRSCHSTOER},
        {"eulerct", core::EULERCT},
        {"rk4ct", core::RK4CT},
        {"euler_sym", core::EULER_SYM},
        {"rk_sym", core::RK_SYM}};
    using A = APPROXIMATION;
    const std::map<std::string, A> approximations = {{"forward_euler", A::FORWARD_EULER},
                                                     {"backward_euler", A::BACKWARD_EULER},
                                                     {"symplectic_euler", A::SYMPLECTIC_EULER},
                                                     {"tustin", A::TUSTIN},
                                                     {"matrix_exponential", A::MATRIX_EXPONENTIAL}};
    const std::map<std::string, NLOCP_ALGORITHM> algorithms = {{"gnms", GNMS}, {"ilqr", ILQR}};
    const std::map<std::string, LQOCP_SOLVER> lqSolvers = {{"gnriccati_solver", GNRICCATI_SOLVER},
                                                           {"hpipm_solver", HPIPM_SOLVER},
                                                           {"ipm_solver", IPM_SOLVER}};
    const Handlers handlers = {
        {"nlocp_algorithm",
         [&](const std::string& v) {
             s.nlocp_algorithm = r.choice("nlocp_algorithm", v, algorithms);
         }},
        {"integrator",
         [&](const std::string& v) { s.integrator = r.choice("integrator", v, integrators); }},
        {"discretization",
         [&](const std::string& v) {
             s.discretization = r.choice("discretization", v, approximations);
         }},
        {"useSensitivityIntegrator",
         [&](const std::string& v) {
             s.useSensitivityIntegrator = r.boolean("useSensitivityIntegrator", v);
         }},
        {"dt", [&](const std::string& v) { s.dt = r.number("dt", v); }},
        {"K_sim", [&](const std::string& v) { s.K_sim = r.integer("K_sim", v); }},
        {"K_shot", [&](const std::string& v) { s.K_shot = r.integer("K_shot", v); }},
        {"epsilon", [&](const std::string& v) { s.epsilon = r.number("epsilon", v); }},
        {"fixedHessianCorrection",
         [&](const std::string& v) {
             s.fixedHessianCorrection = r.boolean("fixedHessianCorrection", v);
         }},
        {"max_iterations",
         [&](const std::string& v) { s.max_iterations = r.integer("max_iterations", v); }},
        {"min_cost_improvement",
         [&](const std::string& v) {
             s.min_cost_improvement = r.number("min_cost_improvement", v);
         }},
        {"maxDefectSum",
         [&](const std::string& v) { s.maxDefectSum = r.number("maxDefectSum", v); }},
        {"meritFunctionRho",
         [&](const std::string& v) { s.meritFunctionRho = r.number("meritFunctionRho", v); }},
        {"maxConstraintViolation",
         [&](const std::string& v) {
             s.maxConstraintViolation = r.number("maxConstraintViolation", v);
         }},
        {"lqocp_solver",
         [&](const std::string& v) { s.lqocp_solver = r.choice("lqocp_solver", v, lqSolvers); }},
        // The original's files spell this key without the q.
        {"locp_solver",
         [&](const std::string& v) { s.lqocp_solver = r.choice("locp_solver", v, lqSolvers); }},
        {"recordSmallestEigenvalue",
         [&](const std::string& v) {
             s.recordSmallestEigenvalue = r.boolean("recordSmallestEigenvalue", v);
         }},
        {"nThreads", [&](const std::string& v) { s.nThreads = r.integer("nThreads", v); }},
        {"nThreadsEigen",
         [&](const std::string& v) { s.nThreadsEigen = r.integer("nThreadsEigen", v); }},
        {"pipelineBackwardPass",
         [&](const std::string& v) {
             s.pipelineBackwardPass = r.boolean("pipelineBackwardPass", v);
         }},
        {"printSummary",
         [&](const std::string& v) { s.printSummary = r.boolean("printSummary", v); }},
        {"debugPrint", [&](const std::string& v) { s.debugPrint = r.boolean("debugPrint", v); }},
    };
    const std::map<std::string, LineSearchSettings::TYPE> types = {
        {"none", LineSearchSettings::TYPE::NONE},
        {"simple", LineSearchSettings::TYPE::SIMPLE},
        {"armijo", LineSearchSettings::TYPE::ARMIJO},
        {"goldstein", LineSearchSettings::TYPE::GOLDSTEIN}};
    auto lineSearch = [&](const ptree& sub) {
        const Reader lr(filename, ns + ".line_search");
        LineSearchSettings& l = s.lineSearchSettings;
        const Handlers lh = {
            {"type", [&](const std::string& v) { l.type = lr.choice("type", v, types); }},
            // The original's boolean switch: active false means no line search.
            {"active",
             [&](const std::string& v) {
                 if (!lr.boolean("active", v))
                     l.type = LineSearchSettings::TYPE::NONE;
             }},
            {"alpha_0", [&](const std::string& v) { l.alpha_0 = lr.number("alpha_0", v); }},
            {"n_alpha", [&](const std::string& v) { l.n_alpha = lr.number("n_alpha", v); }},
            {"maxIterations",
             [&](const std::string& v) { l.maxIterations = lr.integer("maxIterations", v); }},
            {"armijo_parameter",
             [&](const std::string& v) { l.armijo_parameter = lr.number("armijo_parameter", v); }},
            {"debugPrint",
             [&](const std::string& v) { l.debugPrint = lr.boolean("debugPrint", v); }},
        };
        apply(sub, lh, lr);
    };
    auto lqocSolver = [&](const ptree& sub) {
        const Reader lr(filename, ns + ".lqoc_solver_settings");
        LQOCSolverSettings& l = s.lqoc_solver_settings;
        const Handlers lh = {
            {"num_lqoc_iterations",
             [&](const std::string& v) {
                 l.num_lqoc_iterations = lr.integer("num_lqoc_iterations", v);
             }},
            {"lqoc_debug_print",
             [&](const std::string& v) { l.lqoc_debug_print = lr.boolean("lqoc_debug_print", v); }},
            {"tolStationarity",
             [&](const std::string& v) {
                 l.ipm.tolStationarity = lr.number("tolStationarity", v);
             }},
            {"tolEquality",
             [&](const std::string& v) { l.ipm.tolEquality = lr.number("tolEquality", v); }},
            {"tolInequality",
             [&](const std::string& v) { l.ipm.tolInequality = lr.number("tolInequality", v); }},
            {"tolComplementarity",
             [&](const std::string& v) {
                 l.ipm.tolComplementarity = lr.number("tolComplementarity", v);
             }},
        };
        apply(sub, lh, lr);
    };
    apply(*block, handlers, r, {{"line_search", lineSearch}, {"lqoc_solver_settings", lqocSolver}});
    detail::acceptLoaded(*this, s, filename, ns);
    if (verbose)
        std::cout << "NLOptConSettings loaded from '" << filename << "':\n" << toString();
}

std::string NLOptConSettings::toString() const {
    std::ostringstream os;
    os << "  nlocp_algorithm          " << optcon::toString(nlocp_algorithm) << "\n"
       << "  integrator               " << core::toString(integrator) << "\n"
       << "  discretization           " << optcon::toString(discretization) << "\n"
       << "  useSensitivityIntegrator " << (useSensitivityIntegrator ? "true" : "false") << "\n"
       << "  dt                       " << dt << "\n"
       << "  K_sim                    " << K_sim << "\n"
       << "  K_shot                   " << K_shot << "\n"
       << "  epsilon                  " << epsilon << "\n"
       << "  max_iterations           " << max_iterations << "\n"
       << "  min_cost_improvement     " << min_cost_improvement << "\n"
       << "  maxDefectSum             " << maxDefectSum << "\n"
       << "  meritFunctionRho         " << meritFunctionRho << "\n"
       << "  maxConstraintViolation   " << maxConstraintViolation << "\n"
       << "  lqocp_solver             " << optcon::toString(lqocp_solver) << "\n"
       << "  num_lqoc_iterations      " << lqoc_solver_settings.num_lqoc_iterations << "\n"
       << "  nThreads                 " << nThreads << "\n"
       << "  pipelineBackwardPass     " << (pipelineBackwardPass ? "true" : "false") << "\n"
       << "  line_search.type         " << optcon::toString(lineSearchSettings.type) << "\n"
       << "  line_search.alpha_0      " << lineSearchSettings.alpha_0 << "\n"
       << "  line_search.n_alpha      " << lineSearchSettings.n_alpha << "\n"
       << "  line_search.maxIterations " << lineSearchSettings.maxIterations << "\n";
    return os.str();
}

}  // namespace optcon
}  // namespace ct
