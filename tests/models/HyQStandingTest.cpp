// HyQ on its soft contacts: dropped from 3 cm above its stance under joint PD control, it comes to
// rest standing, and then the feet carry its weight.
#include <gtest/gtest.h>

#include <ct/core/integration/Integrator.h>
#include <ct/models/HyQ.h>
#include <ct/rbd/control/JointPositionPIDController.h>

using namespace ct::models;

TEST(HyQ, DroppedOnItsFeetItStands) {
    auto hyq = HyQ::system();
    ct::core::PIDController<>::parameters_t pd;
    pd.k_p = 1500.0;
    pd.k_d = 40.0;
    // State layout: joints at 6, joint velocities at 12 + 12 = 24.
    auto controller = std::make_shared<ct::rbd::JointPositionPIDController<36, 12>>(
        12, 6, 24, 12, Eigen::VectorXd(HyQ::standingJoints()), pd);
    hyq->setController(controller);
    ct::core::Integrator<36> integrator(hyq, ct::core::RK4);
    Eigen::Matrix<double, 36, 1> x = HyQ::standingState(0.59);
    integrator.integrate_n_steps(x, 0.0, 3000, 5e-4);

    const double weight = HyQ::model().totalMass() * 9.81;
    // At rest: no motion left, nearly level (the trunk's centre of mass is 2 cm behind its
    // middle), at a standing height.
    EXPECT_LT(x.tail<18>().norm(), 2e-2);
    EXPECT_LT(x.head<2>().norm(), 1e-2);
    EXPECT_GT(x(5), 0.45);
    EXPECT_LT(x(5), 0.58);
    // The contact forces carry the weight.
    Eigen::Matrix<double, 36, 1> dx;
    hyq->computeControlledDynamics(x, 0.0, hyq->getLastControlAction(), dx);
    double total = 0;
    for (const auto& f : hyq->contactForces()) {
        EXPECT_GT(f(2), 0.1 * weight);  // every foot carries some of it
        total += f(2);
    }
    EXPECT_NEAR(total, weight, 0.02 * weight);
}
