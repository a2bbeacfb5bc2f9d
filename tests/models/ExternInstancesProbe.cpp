// Compiled, never run: a user's file that includes only ct/models/HyQ.h, Crba.h and the Riccati
// solver's header and calls the rigid-body algorithms and the dynamic-size solver.
// CheckExternInstances.cmake reads its object file: each call must be to libct_rbd's /
// libct_optcon's instance (an undefined symbol here), not to a copy this file compiled again.
#include <ct/models/HyQ.h>
#include <ct/optcon/lq/GNRiccatiSolver.h>
#include <ct/rbd/algorithm/Crba.h>

double probeRigidBodyAlgorithms(const ct::rbd::RigidBodyModel<double>& model,
                                ct::rbd::RigidBodyData<double>& data, const Eigen::VectorXd& q) {
    const Eigen::VectorXd& tau = ct::rbd::rnea(model, data, q, q, q);
    const Eigen::VectorXd& qdd = ct::rbd::aba(model, data, q, q, tau);
    const Eigen::MatrixXd& M = ct::rbd::crba(model, data, q);
    const Eigen::MatrixXd& J = ct::rbd::frameJacobian(model, data, q, 0);
    return qdd.sum() + M.sum() + J.sum();
}

double probeRiccatiSolver(
    const std::shared_ptr<ct::optcon::LQOCProblem<Eigen::Dynamic, Eigen::Dynamic>>& problem) {
    ct::optcon::GNRiccatiSolver<Eigen::Dynamic, Eigen::Dynamic> solver;
    solver.setProblem(problem);
    solver.solve();
    return solver.getPredictedCostChange();
}
