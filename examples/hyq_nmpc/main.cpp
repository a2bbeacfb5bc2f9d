// Whole-body NMPC of the HyQ quadruped (36 states, 12 torques) through its soft contacts: a 0.5 s
// horizon of 100 explicit-Euler stages, one GNMS iteration per 5 ms cycle on code-generated
// derivatives, closed against the templated rigid-body model on a 10x finer RK4 step. Three
// tasks: squat 8 cm and
// rise; squat 10 cm and jump (an 8 cm reference arc, about a quarter second in the air); stand
// through a sideways push.
//   example_hyq_nmpc <output dir> [push|squat|jump|all] [threads]
// Writes hyq_nmpc_<task>.csv and prints one summary line per task; the last one (over all the
// tasks' cycles for "all") is
//   nmpc: rate_hz_median=<x> rate_hz_p99=<y> max_base_error_m=<z> missed_deadlines=<n>
#include <ct/models/HyQClosedLoop.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

using namespace ct::models;

namespace {
// Runs one task, prints its summary and adds its cycles to `all`; true if the robot stayed up,
// level and near its reference.
bool runTask(const HyQNmpc& nmpc, const std::string& task, const std::string& dir,
             ct::optcon::MpcTimings& all, double& maxBaseError) {
    HyQScenario scenario;
    if (task == "push") {
        scenario.duration = 2.0;
        scenario.squatEnd = scenario.squatStart;  // no squat
    } else if (task == "jump") {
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
              << r.longestFlight << " s, largest torque " << r.maxTorque << " Nm; wrote " << csv
              << "\n"
              << loop.mpc().mpcSummary() << "\n";
    std::cout << r.summaryLine() << std::endl;
    for (const auto& sample : loop.log())
        all.record(sample.solveSeconds, 0.0);
    maxBaseError = std::max(maxBaseError, r.maxBaseError);
    // The example checks itself; the jump must leave the ground.
    return r.failures == 0 && r.finalBaseError < 0.02 && r.maxTiltRad < 0.2 &&
           r.maxBaseError < 0.15 && (task != "jump" || r.longestFlight > 0.1);
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: example_hyq_nmpc <output dir> [push|squat|jump|all] [threads]\n";
        return 2;
    }
    const std::string dir = argv[1], which = argc > 2 ? argv[2] : "all";
    if (which != "push" && which != "squat" && which != "jump" && which != "all") {
        std::cerr << "example_hyq_nmpc: the task must be push, squat, jump or all, got '" << which
                  << "'\n";
        return 2;
    }
    try {
        std::filesystem::create_directories(dir);
        HyQNmpcSettings settings;
        if (argc > 3)
            settings.nThreads = std::atoi(argv[3]);
        HyQNmpc nmpc(settings);
        bool ok = true;
        ct::optcon::MpcTimings all(settings.dt);
        double maxBaseError = 0.0;
        for (const char* task : {"squat", "jump", "push"})
            if (which == "all" || which == task)
                ok = runTask(nmpc, task, dir, all, maxBaseError) && ok;
        if (which == "all") {  // over every cycle of the three tasks
            HyQClosedLoop::Result total;
            total.rateHzMedian = 1.0 / all.percentile(0.5);
            total.rateHzP99 = 1.0 / all.percentile(0.99);
            total.maxBaseError = maxBaseError;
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
