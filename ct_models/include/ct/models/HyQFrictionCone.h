#pragma once

#include <ct/optcon/constraint/term/ConstraintBase.h>

#include "HyQGenerated.h"

namespace ct {
namespace models {

/**
 * @brief The friction cone of HyQ's four feet, linearised as a pyramid: for each foot's contact
 * force f (world frame), f_x - mu f_z, -f_x - mu f_z, f_y - mu f_z, -f_y - mu f_z <= 0 (16 rows,
 * a function of the state only, through HyQContactForces' generated code and Jacobian).
 *
 * The soft contact model makes the tangential force a damper on the foot's slip, so nothing in
 * the dynamics keeps it inside the cone: this term asks the plan for forces that real ground
 * friction could give. A foot in the air has f = 0, which satisfies every row. It evaluates
 * generated code, so it goes in a ConstraintContainerAnalytical (it cannot be traced).
 * Usage: `general->addIntermediateConstraint(std::make_shared<HyQFrictionCone>(0.7), false);`
 */
class HyQFrictionCone : public optcon::ConstraintBase<Eigen::Dynamic, Eigen::Dynamic> {
public:
    using Base = optcon::ConstraintBase<Eigen::Dynamic, Eigen::Dynamic>;
    static constexpr int kRows = 16;

    //! mu > 0 and finite (a ct::Error otherwise).
    explicit HyQFrictionCone(double frictionCoefficient);
    HyQFrictionCone* clone() const override { return new HyQFrictionCone(*this); }
    double frictionCoefficient() const { return mu_; }

    VectorXs evaluate(const StateVectorT& x, const ControlVectorT& u, double t) override;
    void evaluateInto(const StateVectorT& x, const ControlVectorT& u, double t,
                      Eigen::Ref<VectorXs> g) override;
    MatrixXs jacobianState(const StateVectorT& x, const ControlVectorT& u, double t) override;
    MatrixXs jacobianInput(const StateVectorT& x, const ControlVectorT& u, double t) override;
    void jacobianStateInto(const StateVectorT& x, const ControlVectorT& u, double t,
                           Eigen::Ref<MatrixXs> J) override;
    void jacobianInputInto(const StateVectorT& x, const ControlVectorT& u, double t,
                           Eigen::Ref<MatrixXs> J) override;
    size_t getNumNonZerosJacobianState() const override;
    size_t getNumNonZerosJacobianInput() const override { return 0; }
    void sparsityPatternState(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override;
    void sparsityPatternInput(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override;

private:
    //! Whether row r of the cone depends on state j (a union of its force rows' patterns).
    bool rowDependsOn(int r, int j) const;

    double mu_;
    HyQContactForces forces_;
};

}  // namespace models
}  // namespace ct
