#pragma once

#include <ct/core/types/ControlTrajectory.h>
#include <ct/core/types/StateTrajectory.h>

#include "TermQuadratic.h"

namespace ct {
namespace optcon {

/**
 * @brief Tracks time-varying references: l = (x - x_ref(t))' Q (x - x_ref(t)) +
 * (u - u_ref(t))' R (u - u_ref(t)), the references interpolated from trajectories (held
 * constant beyond their ends). Usage: `TermQuadTracking<2, 1> term(Q, R, xTraj, uTraj);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermQuadTracking : public TermQuadratic<STATE_DIM, CONTROL_DIM> {
public:
    using Base = TermQuadratic<STATE_DIM, CONTROL_DIM>;
    using typename Base::ControlMatrixT;
    using typename Base::ControlVectorT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using StateTrajectoryT = core::StateTrajectory<STATE_DIM>;
    using ControlTrajectoryT = core::ControlTrajectory<CONTROL_DIM>;

    TermQuadTracking(const StateMatrixT& Q, const ControlMatrixT& R, const StateTrajectoryT& x_traj,
                     const ControlTrajectoryT& u_traj, const std::string& name = "quad-tracking")
        : Base(Q, R, name) {
        setReferenceTrajectories(x_traj, u_traj);
    }
    TermQuadTracking* clone() const override { return new TermQuadTracking(*this); }

    void setReferenceTrajectories(const StateTrajectoryT& x_traj,
                                  const ControlTrajectoryT& u_traj) {
        const std::string where = "TermQuadTracking '" + this->name_ + "'";
        if (x_traj.size() == 0 || u_traj.size() == 0)
            throw ct::Error(where + ": the reference trajectories must not be empty");
        for (std::size_t k = 0; k < x_traj.size(); ++k) {
            core::checkSize(x_traj[k], this->stateDim_, where.c_str(), "x_ref(t)");
            core::checkFinite(x_traj[k], where.c_str(), "x_ref(t)");
        }
        for (std::size_t k = 0; k < u_traj.size(); ++k) {
            core::checkSize(u_traj[k], this->controlDim_, where.c_str(), "u_ref(t)");
            core::checkFinite(u_traj[k], where.c_str(), "u_ref(t)");
        }
        xTraj_ = x_traj;
        uTraj_ = u_traj;
    }

protected:
    void referenceAt(double t, StateVectorT& xr, ControlVectorT& ur) const override {
        xTraj_.eval(clamp(xTraj_, t), xr);
        uTraj_.eval(clamp(uTraj_, t), ur);
    }

private:
    template <typename Traj>
    static double clamp(const Traj& traj, double t) {
        return std::min(std::max(t, traj.startTime()), traj.finalTime());
    }
    StateTrajectoryT xTraj_;
    ControlTrajectoryT uTraj_;
};

}  // namespace optcon
}  // namespace ct
