// Whole-body NMPC of the HyQ quadruped (36 states, 12 torques) through its soft contacts: a 0.5 s
// horizon of 100 stages, one GNMS iteration per 5 ms cycle on code-generated derivatives, closed
// against the templated rigid-body model on a 10x finer RK4 step. Two tasks: stand and take a
// sideways push, then squat 8 cm and rise again.
//   example_hyq_nmpc <output dir> [push|squat|both] [threads]
// Writes hyq_nmpc_<task>.csv and prints one summary line per task; the last one is
//   nmpc: rate_hz_median=<x> rate_hz_p99=<y> max_base_error_m=<z> missed_deadlines=<n>
#include <ct/models/HyQClosedLoop.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

using namespace ct::models;

namespace {
bool runTask(const HyQNmpc& nmpc, const std::string& task, const std::string& dir) {
    HyQScenario scenario;
    if (task == "push") {
        scenario.duration = 2.0;
        scenario.squatEnd = scenario.squatStart;  // no squat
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
              << " rad; wrote " << csv << "\n"
              << loop.mpc().mpcSummary() << "\n";
    // The example checks itself: the robot stays up, level and near its reference.
    const bool ok =
        r.failures == 0 && r.finalBaseError < 0.02 && r.maxTiltRad < 0.2 && r.maxBaseError < 0.15;
    std::cout << r.summaryLine() << std::endl;
    return ok;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: example_hyq_nmpc <output dir> [push|squat|both] [threads]\n";
        return 2;
    }
    const std::string dir = argv[1], which = argc > 2 ? argv[2] : "both";
    if (which != "push" && which != "squat" && which != "both") {
        std::cerr << "example_hyq_nmpc: the task must be push, squat or both, got '" << which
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
        if (which != "push")
            ok = runTask(nmpc, "squat", dir) && ok;
        if (which != "squat")
            ok = runTask(nmpc, "push", dir) && ok;
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "example_hyq_nmpc: " << e.what() << "\n";
        return 1;
    }
}
