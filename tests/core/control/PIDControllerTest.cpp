#include <ct/core/core.h>
#include <gtest/gtest.h>

#include <algorithm>

using namespace ct::core;

namespace {
// First-order plant tau y' = -y + k u, sampled every dt with the input held (exact ZOH update).
struct FirstOrderPlant {
    double tau = 0.5, k = 2.0, y = 0.0;
    void step(double u, double dt) {
        const double a = std::exp(-dt / tau);
        y = a * y + (1.0 - a) * k * u;
    }
};

struct LoopResult {
    double finalY, maxY, maxU, minU;
};

LoopResult runLoop(PIDController<>& pid, double setpoint, double duration) {
    FirstOrderPlant plant;
    pid.setDesiredState(setpoint);
    const double dt = pid.getParameters().dt;
    LoopResult r{0, -1e9, -1e9, 1e9};
    const int steps = static_cast<int>(duration / dt);
    for (int i = 0; i < steps; ++i) {
        const double u = pid.computeControl(plant.y, i * dt);
        r.maxU = std::max(r.maxU, u);
        r.minU = std::min(r.minU, u);
        plant.step(u, dt);
        r.maxY = std::max(r.maxY, plant.y);
    }
    r.finalY = plant.y;
    return r;
}
}  // namespace

TEST(PIDController, ProportionalActionOnTheFirstSample) {
    PIDController<>::parameters_t p;
    p.k_p = 2.0;
    p.k_i = 0.0;
    p.k_d = 0.5;
    p.dt = 0.1;
    PIDController<> pid(p);
    pid.setDesiredState(1.0);
    EXPECT_DOUBLE_EQ(pid.computeControl(0.25, 0.0), 2.0 * 0.75);
    // Second sample: measurement rose by 0.1 in 0.1 s, so de/dt = -1 and the D term is -0.5.
    EXPECT_DOUBLE_EQ(pid.computeControl(0.35, 0.1), 2.0 * 0.65 - 0.5);
    EXPECT_DOUBLE_EQ(pid.computeControl(0.35, 0.0, 0.2), 2.0 * 0.65);
}

TEST(PIDController, PIReachesTheSetpointOfAFirstOrderPlant) {
    PIDController<>::parameters_t p;
    p.k_p = 1.0;
    p.k_i = 2.0;
    p.k_d = 0.0;
    p.dt = 0.01;
    PIDController<> pid(p);
    const LoopResult r = runLoop(pid, 1.5, 10.0);
    // Integral action removes the steady-state error that P alone leaves (1.5 / (1 + k k_p)).
    EXPECT_NEAR(r.finalY, 1.5, 1e-4);
    // The integral settles at the input that holds the setpoint: u = y / k = 0.75 = k_i I.
    EXPECT_NEAR(p.k_i * pid.integralTerm(), 0.75, 1e-3);
}

TEST(PIDController, SaturationAndAntiWindup) {
    PIDController<>::parameters_t p;
    p.k_p = 2.0;
    p.k_i = 4.0;
    p.dt = 0.01;
    p.uMin = -1.0;
    p.uMax = 1.0;

    p.antiWindup = true;
    PIDController<> withAW(p);
    const LoopResult a = runLoop(withAW, 1.8, 15.0);
    p.antiWindup = false;
    PIDController<> withoutAW(p);
    const LoopResult b = runLoop(withoutAW, 1.8, 15.0);

    for (const LoopResult& r : {a, b}) {
        EXPECT_LE(r.maxU, 1.0);
        EXPECT_GE(r.minU, -1.0);
        EXPECT_NEAR(r.finalY, 1.8, 1e-3);
    }
    // The wound-up integral overshoots much more.
    EXPECT_LT(a.maxY - 1.8, 0.5 * (b.maxY - 1.8));
}

TEST(PIDController, RejectsBadParameters) {
    PIDController<>::parameters_t p;
    p.dt = 0.0;
    EXPECT_THROW(PIDController<>{p}, ct::Error);
    p.dt = 0.01;
    p.uMin = 1.0;
    p.uMax = -1.0;
    EXPECT_THROW(PIDController<>{p}, ct::Error);
    p.uMin = -1.0;
    p.uMax = 1.0;
    p.k_p = std::nan("");
    EXPECT_THROW(PIDController<>{p}, ct::Error);
    p.k_p = 1.0;
    PIDController<> pid(p);
    EXPECT_THROW(pid.computeControl(std::nan(""), 0.0), ct::Error);
    EXPECT_THROW(pid.setDesiredState(INFINITY), ct::Error);
}
