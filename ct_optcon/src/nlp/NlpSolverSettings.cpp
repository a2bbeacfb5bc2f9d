#include <ct/core/common/Error.h>
#include <ct/optcon/common/ConfigFile.h>
#include <ct/optcon/common/SettingsReader.h>
#include <ct/optcon/nlp/NlpSolverSettings.h>

#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace ct {
namespace optcon {

namespace {

using boost::property_tree::ptree;
using detail::apply;
using detail::Handlers;
using detail::Reader;

void checkChoice(const std::string& value, const std::set<std::string>& options,
                 const char* member) {
    if (options.count(value))
        return;
    std::string known;
    for (const auto& o : options)
        known += (known.empty() ? "" : ", ") + o;
    throw ct::Error(std::string("IpoptSettings: ") + member + " is '" + value +
                    "', expected one of: " + known);
}

void checkPositive(double v, const char* owner, const char* member) {
    if (!(v > 0.0) || !std::isfinite(v)) {
        std::ostringstream os;
        os << owner << ": " << member << " must be finite and > 0, got " << v;
        throw ct::Error(os.str());
    }
}

// Limits past which a run would take hours or exhaust memory: a clear error instead.
constexpr int kMaxIterations = 1000000;

}  // namespace

std::string toString(NlpSolverType type) {
    switch (type) {
        case NlpSolverType::IPOPT:
            return "IPOPT";
        case NlpSolverType::SNOPT:
            return "SNOPT";
        case NlpSolverType::NLOPT:
            return "NLOPT";
    }
    return "unknown";
}

std::string toString(NloptAlgorithm algorithm) {
    switch (algorithm) {
        case NloptAlgorithm::SLSQP:
            return "SLSQP";
        case NloptAlgorithm::MMA:
            return "MMA";
        case NloptAlgorithm::AUGLAG:
            return "AUGLAG";
    }
    return "unknown";
}

void IpoptSettings::validate() const {
    checkPositive(tol_, "IpoptSettings", "tol_");
    checkPositive(constr_viol_tol_, "IpoptSettings", "constr_viol_tol_");
    checkPositive(restoTol_, "IpoptSettings", "restoTol_");
    checkPositive(acceptableTol_, "IpoptSettings", "acceptableTol_");
    checkPositive(restoAcceptableTol_, "IpoptSettings", "restoAcceptableTol_");
    checkPositive(derivativeTestTol_, "IpoptSettings", "derivativeTestTol_");
    checkPositive(derivativeTestPerturbation_, "IpoptSettings", "derivativeTestPerturbation_");
    if (!(point_perturbation_radius_ >= 0.0) || !std::isfinite(point_perturbation_radius_))
        throw ct::Error("IpoptSettings: point_perturbation_radius_ must be finite and >= 0, got " +
                        std::to_string(point_perturbation_radius_));
    checkPositive(maxCpuTime_, "IpoptSettings", "maxCpuTime_");
    if (max_iter_ < 0 || max_iter_ > kMaxIterations)
        throw ct::Error("IpoptSettings: max_iter_ must be in [0, " +
                        std::to_string(kMaxIterations) + "], got " + std::to_string(max_iter_));
    if (printLevel_ < 0 || printLevel_ > 12)
        throw ct::Error("IpoptSettings: printLevel_ must be in [0, 12], got " +
                        std::to_string(printLevel_));
    if (print_frequency_iter_ < 1)
        throw ct::Error("IpoptSettings: print_frequency_iter_ must be >= 1, got " +
                        std::to_string(print_frequency_iter_));
    checkChoice(hessian_approximation_, {"exact", "limited-memory"}, "hessian_approximation_");
    checkChoice(derivativeTest_, {"none", "first-order", "second-order", "only-second-order"},
                "derivativeTest_");
    checkChoice(linear_scaling_on_demand_, {"yes", "no"}, "linear_scaling_on_demand_");
    checkChoice(print_user_options_, {"yes", "no"}, "print_user_options_");
    checkChoice(nlp_scaling_method_,
                {"none", "user-scaling", "gradient-based", "equilibration-based"},
                "nlp_scaling_method_");
    checkChoice(linearSystemScaling_, {"none", "mc19", "slack-based"}, "linearSystemScaling_");
    checkChoice(linear_solver_,
                {"mumps", "ma27", "ma57", "ma77", "ma86", "ma97", "pardiso", "wsmp"},
                "linear_solver_");
}

void NloptSettings::validate() const {
    checkPositive(ftol_rel_, "NloptSettings", "ftol_rel_");
    checkPositive(xtol_rel_, "NloptSettings", "xtol_rel_");
    checkPositive(constraintTol_, "NloptSettings", "constraintTol_");
    if (maxEvaluations_ < 1 || maxEvaluations_ > 100 * kMaxIterations)
        throw ct::Error("NloptSettings: maxEvaluations_ must be in [1, 1e8], got " +
                        std::to_string(maxEvaluations_));
    if (!(maxTimeSeconds_ >= 0.0) || !std::isfinite(maxTimeSeconds_))
        throw ct::Error("NloptSettings: maxTimeSeconds_ must be finite and >= 0, got " +
                        std::to_string(maxTimeSeconds_));
    if (printLevel_ < 0)
        throw ct::Error("NloptSettings: printLevel_ must be >= 0, got " +
                        std::to_string(printLevel_));
}

void NlpSolverSettings::validate() const {
    if (solverType_ == NlpSolverType::SNOPT)
        throw ct::Error(
            "NlpSolverSettings: solverType_ SNOPT is not available (SNOPT is commercial and not "
            "packaged for Debian); use IPOPT or NLOPT");
    if (solverType_ != NlpSolverType::IPOPT && solverType_ != NlpSolverType::NLOPT)
        throw ct::Error("NlpSolverSettings: unknown solverType_ " +
                        std::to_string(static_cast<int>(solverType_)));
    ipoptSettings_.validate();
    nloptSettings_.validate();
}

void NlpSolverSettings::load(const std::string& filename, bool verbose, const std::string& ns) {
    const ptree tree = readConfigFile(filename);
    const auto block = tree.get_child_optional(ns);
    if (!block)
        throw ct::Error("settings file '" + filename + "': no block named '" + ns + "'");
    NlpSolverSettings s = *this;
    const Reader r(filename, ns);
    const std::map<std::string, NlpSolverType> types = {{"ipopt", NlpSolverType::IPOPT},
                                                        {"snopt", NlpSolverType::SNOPT},
                                                        {"nlopt", NlpSolverType::NLOPT}};
    const Handlers top = {
        {"solverType",
         [&](const std::string& v) { s.solverType_ = r.choice("solverType", v, types); }},
        {"useGeneratedCostGradient",
         [&](const std::string& v) {
             s.useGeneratedCostGradient_ = r.boolean("useGeneratedCostGradient", v);
         }},
        {"useGeneratedConstraintJacobian", [&](const std::string& v) {
             s.useGeneratedConstraintJacobian_ = r.boolean("useGeneratedConstraintJacobian", v);
         }}};
    auto ipopt = [&](const ptree& sub) {
        const Reader ri(filename, ns + ".ipopt");
        IpoptSettings& p = s.ipoptSettings_;
        auto num = [&](const char* key, double& target) {
            return std::make_pair(std::string(key), std::function<void(const std::string&)>(
                                                        [&ri, key, &target](const std::string& v) {
                                                            target = ri.number(key, v);
                                                        }));
        };
        auto integer = [&](const char* key, int& target) {
            return std::make_pair(std::string(key), std::function<void(const std::string&)>(
                                                        [&ri, key, &target](const std::string& v) {
                                                            target = ri.integer(key, v);
                                                        }));
        };
        auto text = [&](const char* key, std::string& target) {
            return std::make_pair(std::string(key),
                                  std::function<void(const std::string&)>(
                                      [&target](const std::string& v) { target = v; }));
        };
        const Handlers h = {num("tol", p.tol_),
                            num("constr_viol_tol", p.constr_viol_tol_),
                            integer("max_iter", p.max_iter_),
                            num("restoTol", p.restoTol_),
                            num("acceptableTol", p.acceptableTol_),
                            num("restoAcceptableTol", p.restoAcceptableTol_),
                            text("linear_scaling_on_demand", p.linear_scaling_on_demand_),
                            text("hessian_approximation", p.hessian_approximation_),
                            text("nlp_scaling_method", p.nlp_scaling_method_),
                            integer("printLevel", p.printLevel_),
                            text("print_user_options", p.print_user_options_),
                            integer("print_frequency_iter", p.print_frequency_iter_),
                            text("derivativeTest", p.derivativeTest_),
                            num("derivativeTestTol", p.derivativeTestTol_),
                            num("derivativeTestPerturbation", p.derivativeTestPerturbation_),
                            num("point_perturbation_radius", p.point_perturbation_radius_),
                            text("linearSystemScaling", p.linearSystemScaling_),
                            text("linear_solver", p.linear_solver_),
                            num("maxCpuTime", p.maxCpuTime_)};
        apply(sub, h, ri);
    };
    auto nlopt = [&](const ptree& sub) {
        const Reader rn(filename, ns + ".nlopt");
        NloptSettings& p = s.nloptSettings_;
        const std::map<std::string, NloptAlgorithm> algorithms = {
            {"slsqp", NloptAlgorithm::SLSQP},
            {"mma", NloptAlgorithm::MMA},
            {"auglag", NloptAlgorithm::AUGLAG}};
        const Handlers h = {
            {"algorithm",
             [&](const std::string& v) { p.algorithm_ = rn.choice("algorithm", v, algorithms); }},
            {"ftol_rel", [&](const std::string& v) { p.ftol_rel_ = rn.number("ftol_rel", v); }},
            {"xtol_rel", [&](const std::string& v) { p.xtol_rel_ = rn.number("xtol_rel", v); }},
            {"constraintTol",
             [&](const std::string& v) { p.constraintTol_ = rn.number("constraintTol", v); }},
            {"maxEvaluations",
             [&](const std::string& v) { p.maxEvaluations_ = rn.integer("maxEvaluations", v); }},
            {"maxTimeSeconds",
             [&](const std::string& v) { p.maxTimeSeconds_ = rn.number("maxTimeSeconds", v); }},
            {"printLevel",
             [&](const std::string& v) { p.printLevel_ = rn.integer("printLevel", v); }}};
        apply(sub, h, rn);
    };
    apply(*block, top, r, {{"ipopt", ipopt}, {"nlopt", nlopt}});
    detail::acceptLoaded(*this, s, filename, ns);
    if (verbose)
        print();
}

void NlpSolverSettings::print(std::ostream& os) const {
    const IpoptSettings& i = ipoptSettings_;
    const NloptSettings& n = nloptSettings_;
    os << "NlpSolverSettings: solver " << toString(solverType_) << "\n"
       << "  ipopt: tol " << i.tol_ << ", constr_viol_tol " << i.constr_viol_tol_ << ", max_iter "
       << i.max_iter_ << ", hessian_approximation " << i.hessian_approximation_
       << ", linear_solver " << i.linear_solver_ << ", printLevel " << i.printLevel_
       << ", derivativeTest " << i.derivativeTest_ << "\n"
       << "  nlopt: algorithm " << toString(n.algorithm_) << ", ftol_rel " << n.ftol_rel_
       << ", xtol_rel " << n.xtol_rel_ << ", constraintTol " << n.constraintTol_
       << ", maxEvaluations " << n.maxEvaluations_ << "\n";
}

}  // namespace optcon
}  // namespace ct
