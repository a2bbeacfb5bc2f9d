// ControlSimulator: a sampled control loop in scaled real time, thread-safe controller hand-over.
#include <gtest/gtest.h>

#include <atomic>

#include "../TestSystems.h"

using namespace ct::core;

namespace {
// x' = -x + u
struct FirstOrder : ControlledSystem<1, 1> {
    FirstOrder* clone() const override { return new FirstOrder(*this); }
    void computeControlledDynamics(const StateVector<1>& x, const double& t,
                                   const ControlVector<1>& u, StateVector<1>& dx) override {
        if (t > failAfter)
            throw ct::Error("FirstOrder: injected failure");
        dx(0) = -x(0) + u(0);
    }
    double failAfter = 1e9;
};

// Sampled proportional control u = k (r - x): closed-loop equilibrium x = k r / (1 + k). With k = 1
// the sampled loop is stable for any sampling period, so scheduling jitter cannot break it.
class PSimulator : public ControlSimulator<1, 1> {
public:
    using ControlSimulator<1, 1>::ControlSimulator;
    ~PSimulator() override { stop(); }

protected:
    void finishControllerIteration(const StateVector<1>& x, double) override {
        ControlVector<1> u;
        u << gain * (reference - x(0));
        setController(std::make_shared<ConstantController<1, 1>>(u));
    }

public:
    double gain = 1.0, reference = 1.0;
};
}  // namespace

TEST(ControlSimulator, SampledLoopReachesTheClosedLoopEquilibrium) {
    auto plant = std::make_shared<FirstOrder>();
    PSimulator sim(1e-3, 1e-2, StateVector<1>::Zero(), plant, RK4, 20.0);
    sim.simulate(4.0);
    sim.finish();
    EXPECT_GT(sim.numControllerUpdates(), 0u);
    EXPECT_GT(sim.numControlIterations(), 0u);
    EXPECT_NEAR(sim.getTime(), 4.0, 1e-9);
    EXPECT_EQ(sim.getStateTrajectory().size(), 4001u);
    EXPECT_NEAR(sim.getState()(0), 0.5, 0.02);
}

TEST(ControlSimulator, HandOverFromAnotherThreadWhileRunning) {
    auto plant = std::make_shared<FirstOrder>();
    // 2 s of simulated time at 4x real time: 0.5 s of wall time, long enough that a slow (TSan,
    // loaded CI) main thread still hands over while the run is in progress.
    ControlSimulator<1, 1> sim(1e-3, 1e-2, StateVector<1>::Zero(), plant, RK4, 4.0);
    sim.simulate(2.0);
    // Hammer the hand-over from this thread until the simulation has taken several of them; TSan
    // checks that it is race-free.
    while (sim.isRunning() && sim.numControllerUpdates() < 20) {
        sim.setController(
            std::make_shared<ConstantController<1, 1>>(ControlVector<1>::Constant(2.0)));
        (void)sim.getState();
    }
    sim.finish();
    EXPECT_GT(sim.numControllerUpdates(), 0u);
    // With u = 2 held from some point on, x moves towards 2 and never exceeds it.
    EXPECT_GT(sim.getState()(0), 0.0);
    EXPECT_LT(sim.getState()(0), 2.0);
}

TEST(ControlSimulator, StopEndsARunEarly) {
    auto plant = std::make_shared<FirstOrder>();
    ControlSimulator<1, 1> sim(1e-3, 1e-2, StateVector<1>::Zero(), plant, RK4, 1.0);
    sim.simulate(1000.0);
    sim.stop();
    EXPECT_FALSE(sim.isRunning());
    EXPECT_LT(sim.getTime(), 1000.0);
}

TEST(ControlSimulator, ErrorsInTheSimulationThreadReachFinish) {
    auto plant = std::make_shared<FirstOrder>();
    plant->failAfter = 0.05;
    ControlSimulator<1, 1> sim(1e-3, 1e-2, StateVector<1>::Zero(), plant, RK4, 100.0);
    sim.simulate(1.0);
    EXPECT_THROW(sim.finish(), ct::Error);
    EXPECT_LT(sim.getTime(), 0.06);
}

TEST(ControlSimulator, RejectsBadSettings) {
    auto plant = std::make_shared<FirstOrder>();
    const StateVector<1> x0 = StateVector<1>::Zero();
    EXPECT_THROW((ControlSimulator<1, 1>(0.0, 0.01, x0, plant)), ct::Error);
    EXPECT_THROW((ControlSimulator<1, 1>(0.001, -1.0, x0, plant)), ct::Error);
    EXPECT_THROW((ControlSimulator<1, 1>(0.001, 0.01, x0, nullptr)), ct::Error);
    EXPECT_THROW((ControlSimulator<1, 1>(0.001, 0.01, x0, plant, RK4, 0.0)), ct::Error);
    EXPECT_THROW((ControlSimulator<1, 1>(0.001, 0.01, StateVector<1>::Constant(NAN), plant)),
                 ct::Error);
    ControlSimulator<1, 1> sim(0.001, 0.01, x0, plant);
    EXPECT_THROW(sim.simulate(-1.0), ct::Error);
    EXPECT_THROW(sim.setController(nullptr), ct::Error);
}
