// Whole-body NMPC of the HyQ quadruped (36 states, 12 torques) through its soft contacts: a 0.5 s
// horizon of 100 explicit-Euler stages, one GNMS iteration per 5 ms cycle on code-generated
// derivatives, closed against the templated rigid-body model on a 10x finer RK4 step. Four
// tasks: squat 8 cm and rise; squat 10 cm and jump (an 8 cm reference arc, about a quarter
// second in the air); stand through a sideways push; and the jump again with the robot's limits
// as constraints ("limited": joint torques at most kLimitedTorque, below the unconstrained
// jump's peak, the URDF's joint limits, and a soft friction cone on every foot).
//   example_hyq_nmpc <output dir> [push|squat|jump|limited|all] [threads]
// Writes hyq_nmpc_<task>.csv and prints one summary line per task; the last one (over all the
// tasks' cycles for "all") is
//   nmpc: rate_hz_median=<x> rate_hz_p99=<y> max_base_error_m=<z> missed_deadlines=<n>
//         max_torque_violation_nm=<v>
// where v is how far a commanded torque went beyond its limit (the plant's actuators saturate).
#include <ct/models/HyQClosedLoop.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

using namespace ct::models;

namespace {
// Nm, for every joint in the "limited" task: the unconstrained jump commands up to about 93 Nm.
constexpr double kLimitedTorque = 75.0;

// Runs one task, prints its summary and adds its cycles to `all`; true if the robot stayed up,
// level and near its reference.
bool runTask(const HyQNmpcSettings& settings, const std::string& task, const std::string& dir,
             ct::optcon::MpcTimings& all, HyQClosedLoop::Result& total) {
    HyQNmpcSettings s = settings;
    if (task == "limited") {
        s.torqueLimits = s.jointLimits = s.frictionCone = true;
        s.torqueLimit = kLimitedTorque;
    }
    const HyQNmpc nmpc(s);
    HyQScenario scenario;
    if (task == "push") {
        scenario.duration = 2.0;
        scenario.squatEnd = scenario.squatStart;  // no squat
    } else if (task == "jump" || task == "limited") {
        scenario.duration = 2.5;
        scenario.pushTime = -1.0;
        scenario.squatStart = 0.3;
        scenario.squatEnd = 1.0;
        scenario.squatDepth = 0.1;
        scenario.jumpTime = 1.0;
    } else {
        scenario.duration = 3.0;
        scenario.pushTime = -1.0;  // no push
        scenario.squatStart = 0.5;
        scenario.squatEnd = 1.7;
    }
    HyQClosedLoop loop(nmpc, scenario);
    const HyQClosedLoop::Result r = loop.run();
    const std::string csv = dir + "/hyq_nmpc_" + task + ".csv";
    loop.writeCsv(csv);
    std::cout << task << ": " << r.cycles << " cycles, failures " << r.failures
              << ", final base error " << r.finalBaseError << " m, largest tilt " << r.maxTiltRad
              << " rad, apex " << r.apexHeight << " m above the stance, longest flight "
              << r.longestFlight << " s, largest torque " << r.maxTorque
              << " Nm (beyond its limit by " << r.maxTorqueViolation << " Nm); wrote " << csv
              << "\n"
              << loop.mpc().mpcSummary() << "\n";
    std::cout << r.summaryLine() << std::endl;
    for (const auto& sample : loop.log())
        all.record(sample.solveSeconds, 0.0);
    total.maxBaseError = std::max(total.maxBaseError, r.maxBaseError);
    total.maxTorqueViolation = std::max(total.maxTorqueViolation, r.maxTorqueViolation);
    // The example checks itself; the jumps must leave the ground, the limited one within 1 Nm
    // of its torque limit.
    const bool jumps = task == "jump" || task == "limited";
    return r.failures == 0 && r.finalBaseError < 0.02 && r.maxTiltRad < 0.2 &&
           r.maxBaseError < 0.15 && (!jumps || r.longestFlight > 0.1) &&
           (task != "limited" || r.maxTorqueViolation < 1.0);
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: example_hyq_nmpc <output dir> [push|squat|jump|limited|all] "
                     "[threads]\n";
        return 2;
    }
    const std::string dir = argv[1], which = argc > 2 ? argv[2] : "all";
    if (which != "push" && which != "squat" && which != "jump" && which != "limited" &&
        which != "all") {
        std::cerr << "example_hyq_nmpc: the task must be push, squat, jump, limited or all, got '"
                  << which << "'\n";
        return 2;
    }
    try {
        std::filesystem::create_directories(dir);
        HyQNmpcSettings settings;
        if (argc > 3)
            settings.nThreads = std::atoi(argv[3]);
        settings.validate();
        bool ok = true;
        ct::optcon::MpcTimings all(settings.dt);
        HyQClosedLoop::Result total;
        for (const char* task : {"squat", "jump", "push", "limited"})
            if (which == "all" || which == task)
                ok = runTask(settings, task, dir, all, total) && ok;
        if (which == "all") {  // over every cycle of the four tasks
            total.rateHzMedian = 1.0 / all.percentile(0.5);
            total.rateHzP99 = 1.0 / all.percentile(0.99);
            total.missedDeadlines = all.missedDeadlines();
            std::cout << "all tasks, " << all.numCycles() << " cycles:\n"
                      << total.summaryLine() << std::endl;
        }
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "example_hyq_nmpc: " << e.what() << "\n";
        return 1;
    }
}
