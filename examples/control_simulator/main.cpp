// A ControlSimulator loop: the oscillator runs in a simulation thread at 1 kHz while a control
// thread at 50 Hz computes a new feedback policy from each measured state and hands it over.
#include <ct/core/core.h>

#include <filesystem>
#include <iostream>

using namespace ct::core;

// Every control step: a StateFeedbackController u = u_ff + K (x - x_ref) that holds x_ref = [1, 0].
class TrackingSimulator : public ControlSimulator<2, 1> {
public:
    using ControlSimulator<2, 1>::ControlSimulator;
    ~TrackingSimulator() override { stop(); }

protected:
    void finishControllerIteration(const StateVector<2>& x, double t) override {
        (void)x;
        (void)t;
        // u_ff cancels the spring at x_ref; K adds stiffness and damping.
        StateVectorArray<2> xRef(2, StateVector<2>(1.0, 0.0));
        ControlVectorArray<1> uff(1, ControlVector<1>::Constant(4.0));
        FeedbackMatrix<2, 1> K;
        K << -6.0, -3.0;
        FeedbackArray<2, 1> Ks(1, K);
        setController(std::make_shared<StateFeedbackController<2, 1>>(xRef, uff, Ks, 0.02));
    }
};

int main(int argc, char** argv) {
    const std::string outDir = argc > 1 ? argv[1] : ".";
    std::filesystem::create_directories(outDir);

    auto oscillator = std::make_shared<SecondOrderSystem>(2.0, 0.05);  // x'' = u - 0.2 x' - 4 x
    // 3 s of simulated time at 10x real time.
    TrackingSimulator sim(1e-3, 0.02, StateVector<2>::Zero(), oscillator, RK4, 10.0);
    sim.simulate(3.0);
    sim.finish();

    const auto& xs = sim.getStateTrajectory();
    TrajectoryCsvWriter csv(sim.getTimeTrajectory());
    csv.add("x", xs, {"position", "velocity"});
    csv.write(outDir + "/control_simulator.csv");
    const StateVector<2> x = sim.getState();
    std::cout << "ControlSimulator: " << sim.numControlIterations() << " control iterations, "
              << sim.numControllerUpdates() << " controllers applied, final state ["
              << x.transpose() << "]\nwrote " << outDir << "/control_simulator.csv\n";
    return (std::abs(x(0) - 1.0) < 0.02 && sim.numControllerUpdates() > 0) ? 0 : 1;
}
