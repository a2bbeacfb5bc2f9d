#include <ct/core/common/Error.h>
#include <ct/optcon/common/ConfigFile.h>
#include <ct/optcon/common/SettingsReader.h>
#include <ct/optcon/dms/DmsSettings.h>

#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <map>
#include <sstream>

namespace ct {
namespace optcon {

namespace {

using boost::property_tree::ptree;
using detail::apply;
using detail::Handlers;
using detail::Reader;

// Past these a solve would exhaust memory or run for hours: a clear error instead.
constexpr size_t kMaxShots = 100000;
constexpr size_t kMaxThreads = 256;

}  // namespace

std::string toString(DmsSettings::SplineType_t type) {
    return type == DmsSettings::ZERO_ORDER_HOLD ? "ZERO_ORDER_HOLD" : "PIECEWISE_LINEAR";
}

std::string toString(DmsSettings::IntegrationType_t type) {
    switch (type) {
        case DmsSettings::EULER:
            return "EULER";
        case DmsSettings::RK4:
            return "RK4";
        case DmsSettings::RK5:
            return "RK5";
    }
    return "unknown";
}

std::string toString(DmsSettings::CostEvaluationType_t type) {
    return type == DmsSettings::SIMPLE ? "SIMPLE" : "FULL";
}

void DmsSettings::validate() const {
    std::ostringstream os;
    if (N_ < 1 || N_ > kMaxShots)
        os << "N_ (shots) must be in [1, " << kMaxShots << "], got " << N_;
    else if (!(T_ > 0.0) || !std::isfinite(T_))
        os << "T_ must be finite and > 0, got " << T_;
    else if (nThreads_ < 1 || nThreads_ > kMaxThreads)
        os << "nThreads_ must be in [1, " << kMaxThreads << "], got " << nThreads_;
    else if (!(dt_sim_ > 0.0) || !std::isfinite(dt_sim_))
        os << "dt_sim_ must be finite and > 0, got " << dt_sim_;
    else if (!(absErrTol_ > 0.0) || !(relErrTol_ >= 0.0) || !std::isfinite(absErrTol_) ||
             !std::isfinite(relErrTol_))
        os << "absErrTol_ must be > 0 and relErrTol_ >= 0, got " << absErrTol_ << " and "
           << relErrTol_;
    else if (!(h_min_ > 0.0) || !std::isfinite(h_min_))
        os << "h_min_ must be finite and > 0, got " << h_min_;
    else if (maxStepsPerShot_ < 1 || maxStepsPerShot_ > 100000000)
        os << "maxStepsPerShot_ must be in [1, 1e8], got " << maxStepsPerShot_;
    else if (objectiveType_ == OPTIMIZE_GRID)
        os << "objectiveType_ OPTIMIZE_GRID (shot lengths as variables) is not available; use "
              "KEEP_TIME_AND_GRID";
    else if (splineType_ != ZERO_ORDER_HOLD && splineType_ != PIECEWISE_LINEAR)
        os << "unknown splineType_ " << int(splineType_);
    else if (integrationType_ != EULER && integrationType_ != RK4 && integrationType_ != RK5)
        os << "unknown integrationType_ " << int(integrationType_);
    else if (costEvaluationType_ != SIMPLE && costEvaluationType_ != FULL)
        os << "unknown costEvaluationType_ " << int(costEvaluationType_);
    else if (objectiveType_ != KEEP_TIME_AND_GRID)
        os << "unknown objectiveType_ " << int(objectiveType_);
    if (!os.str().empty())
        throw ct::Error("DmsSettings: " + os.str());
    solverSettings_.validate();
}

bool DmsSettings::parametersOk() const {
    try {
        validate();
        return true;
    } catch (const ct::Error&) {
        return false;
    }
}

void DmsSettings::load(const std::string& filename, bool verbose, const std::string& ns) {
    const ptree tree = readConfigFile(filename);
    const auto block = tree.get_child_optional(ns);
    if (!block)
        throw ct::Error("settings file '" + filename + "': no block named '" + ns + "'");
    const Reader r(filename, ns);
    DmsSettings s = *this;
    auto count = [&](const char* key, const std::string& v) {
        const int i = r.integer(key, v);
        if (i < 0)
            r.fail(key, "expected a count >= 0, got '" + v + "'");
        return static_cast<size_t>(i);
    };
    const std::map<std::string, SplineType_t> splines = {{"zero_order_hold", ZERO_ORDER_HOLD},
                                                         {"piecewise_linear", PIECEWISE_LINEAR}};
    const std::map<std::string, IntegrationType_t> integrators = {
        {"euler", EULER}, {"rk4", RK4}, {"rk5", RK5}};
    const std::map<std::string, CostEvaluationType_t> costs = {{"simple", SIMPLE}, {"full", FULL}};
    const std::map<std::string, ObjectiveType_t> objectives = {
        {"keep_time_and_grid", KEEP_TIME_AND_GRID}, {"optimize_grid", OPTIMIZE_GRID}};
    const Handlers h = {
        {"N", [&](const std::string& v) { s.N_ = count("N", v); }},
        {"T", [&](const std::string& v) { s.T_ = r.number("T", v); }},
        {"nThreads", [&](const std::string& v) { s.nThreads_ = count("nThreads", v); }},
        {"splineType",
         [&](const std::string& v) { s.splineType_ = r.choice("splineType", v, splines); }},
        {"costEvaluationType",
         [&](const std::string& v) {
             s.costEvaluationType_ = r.choice("costEvaluationType", v, costs);
         }},
        {"objectiveType",
         [&](const std::string& v) {
             s.objectiveType_ = r.choice("objectiveType", v, objectives);
         }},
        {"h_min", [&](const std::string& v) { s.h_min_ = r.number("h_min", v); }},
        {"integrationType",
         [&](const std::string& v) {
             s.integrationType_ = r.choice("integrationType", v, integrators);
         }},
        {"dt_sim", [&](const std::string& v) { s.dt_sim_ = r.number("dt_sim", v); }},
        {"absErrTol", [&](const std::string& v) { s.absErrTol_ = r.number("absErrTol", v); }},
        {"relErrTol", [&](const std::string& v) { s.relErrTol_ = r.number("relErrTol", v); }},
        {"maxStepsPerShot",
         [&](const std::string& v) { s.maxStepsPerShot_ = r.integer("maxStepsPerShot", v); }},
        {"printSolution",
         [&](const std::string& v) { s.printSolution_ = r.boolean("printSolution", v); }}};
    // The NLP block is read by NlpSolverSettings::load from the same file.
    bool haveNlp = false;
    auto nlp = [&](const ptree&) { haveNlp = true; };
    apply(*block, h, r, {{"nlp", nlp}});
    if (haveNlp)
        s.solverSettings_.load(filename, false, ns + ".nlp");
    detail::acceptLoaded(*this, s, filename, ns);
    if (verbose)
        print();
}

void DmsSettings::print(std::ostream& os) const {
    os << "DmsSettings: N " << N_ << ", T " << T_ << " s, nThreads " << nThreads_ << ", spline "
       << toString(splineType_) << ", cost " << toString(costEvaluationType_) << ", integrator "
       << toString(integrationType_) << ", dt_sim " << dt_sim_;
    if (integrationType_ == RK5)
        os << ", absErrTol " << absErrTol_ << ", relErrTol " << relErrTol_;
    os << "\n";
    solverSettings_.print(os);
}

}  // namespace optcon
}  // namespace ct
