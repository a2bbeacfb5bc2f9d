#include <ct/optcon/common/ConfigFile.h>
#include <ct/optcon/common/SettingsReader.h>
#include <ct/optcon/mpc/MpcSettings.h>
#include <sstream>

namespace ct {
namespace optcon {

std::string toString(MPC_MODE mode) {
    switch (mode) {
        case FIXED_FINAL_TIME:
            return "FIXED_FINAL_TIME";
        case CONSTANT_RECEDING_HORIZON:
            return "CONSTANT_RECEDING_HORIZON";
        case FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON:
            return "FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON";
        case RECEDING_HORIZON_WITH_FIXED_FINAL_TIME:
            return "RECEDING_HORIZON_WITH_FIXED_FINAL_TIME";
    }
    return "unknown";
}

void mpc_settings::validate() const {
    std::ostringstream os;
    if (mpc_mode < FIXED_FINAL_TIME || mpc_mode > RECEDING_HORIZON_WITH_FIXED_FINAL_TIME)
        os << "unknown mpc_mode " << int(mpc_mode);
    else if (!(stateForwardIntegration_dt_ >= 1e-6) || !std::isfinite(stateForwardIntegration_dt_))
        os << "stateForwardIntegration_dt_ must be finite and >= 1e-6 s (a smaller step means "
              "millions of integration steps per cycle), got "
           << stateForwardIntegration_dt_;
    else if (!(delayMeasurementMultiplier_ >= 0.0) || !std::isfinite(delayMeasurementMultiplier_))
        os << "delayMeasurementMultiplier_ must be finite and >= 0, got "
           << delayMeasurementMultiplier_;
    else if (fixedDelayUs_ < 0 || additionalDelayUs_ < 0)
        os << "fixedDelayUs_ and additionalDelayUs_ must be >= 0";
    else if (!(minimumTimeHorizonMpc_ >= 0.0) || !std::isfinite(minimumTimeHorizonMpc_))
        os << "minimumTimeHorizonMpc_ must be finite and >= 0, got " << minimumTimeHorizonMpc_;
    else if (maxIterationsPerCycle_ < 1 || maxIterationsPerCycle_ > 100000)
        os << "maxIterationsPerCycle_ must be in [1, 100000], got " << maxIterationsPerCycle_;
    else if (!(deadlineUs_ >= 0.0) || !std::isfinite(deadlineUs_))
        os << "deadlineUs_ must be finite and >= 0, got " << deadlineUs_;
    else if (stateForwardIntegration_ && postTruncation_)
        os << "stateForwardIntegration_ and postTruncation_ exclude each other";
    if (!os.str().empty())
        throw ct::Error("mpc_settings: " + os.str());
}

void mpc_settings::load(const std::string& filename, const std::string& ns) {
    const auto tree = readConfigFile(filename);
    const auto block = tree.get_child_optional(ns);
    if (!block)
        throw ct::Error("settings file '" + filename + "': no block named '" + ns + "'");
    const detail::Reader r(filename, ns);
    mpc_settings s = *this;
    const std::map<std::string, MPC_MODE> modes = {
        {"fixed_final_time", FIXED_FINAL_TIME},
        {"constant_receding_horizon", CONSTANT_RECEDING_HORIZON},
        {"fixed_final_time_with_min_time_horizon", FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON},
        {"receding_horizon_with_fixed_final_time", RECEDING_HORIZON_WITH_FIXED_FINAL_TIME},
        // The original toolbox's files give the enum's value.
        {"0", FIXED_FINAL_TIME},
        {"1", CONSTANT_RECEDING_HORIZON},
        {"2", FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON},
        {"3", RECEDING_HORIZON_WITH_FIXED_FINAL_TIME}};
    const std::map<std::string, core::IntegrationType> integrators = {
        {"euler", core::EULER}, {"rk4", core::RK4}, {"ode45", core::ODE45}};
    const auto flag = [&](bool& target, const char* key) {
        return std::make_pair(std::string(key), std::function<void(const std::string&)>(
                                                    [&target, &r, key](const std::string& v) {
                                                        target = r.boolean(key, v);
                                                    }));
    };
    detail::Handlers handlers = {
        {"mpc_mode", [&](const std::string& v) { s.mpc_mode = r.choice("mpc_mode", v, modes); }},
        // The key as earlier versions of ct wrote it.
        {"mpc_mode_", [&](const std::string& v) { s.mpc_mode = r.choice("mpc_mode_", v, modes); }},
        {"stateForwardIntegratorType_",
         [&](const std::string& v) {
             s.stateForwardIntegratorType_ =
                 r.choice("stateForwardIntegratorType_", v, integrators);
         }},
        {"stateForwardIntegration_dt_",
         [&](const std::string& v) {
             s.stateForwardIntegration_dt_ = r.number("stateForwardIntegration_dt_", v);
         }},
        {"delayMeasurementMultiplier_",
         [&](const std::string& v) {
             s.delayMeasurementMultiplier_ = r.number("delayMeasurementMultiplier_", v);
         }},
        {"fixedDelayUs_",
         [&](const std::string& v) { s.fixedDelayUs_ = r.integer("fixedDelayUs_", v); }},
        {"additionalDelayUs_",
         [&](const std::string& v) { s.additionalDelayUs_ = r.integer("additionalDelayUs_", v); }},
        {"minimumTimeHorizonMpc_",
         [&](const std::string& v) {
             s.minimumTimeHorizonMpc_ = r.number("minimumTimeHorizonMpc_", v);
         }},
        {"maxIterationsPerCycle_",
         [&](const std::string& v) {
             s.maxIterationsPerCycle_ = r.integer("maxIterationsPerCycle_", v);
         }},
        {"deadlineUs_", [&](const std::string& v) { s.deadlineUs_ = r.number("deadlineUs_", v); }},
    };
    handlers.insert(flag(s.stateForwardIntegration_, "stateForwardIntegration_"));
    handlers.insert(flag(s.measureDelay_, "measureDelay_"));
    handlers.insert(flag(s.postTruncation_, "postTruncation_"));
    handlers.insert(flag(s.coldStart_, "coldStart_"));
    handlers.insert(flag(s.useExternalTiming_, "useExternalTiming_"));
    detail::apply(*block, handlers, r);
    s.validate();
    *this = s;
}

}  // namespace optcon
}  // namespace ct
