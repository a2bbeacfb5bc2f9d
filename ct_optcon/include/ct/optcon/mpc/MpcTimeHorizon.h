#pragma once

#include "MpcSettings.h"

namespace ct {
namespace optcon {

/**
 * @brief The MPC horizon at time t for the mode in `settings` (see MPC_MODE), with T0 the
 * problem's horizon and t0 the time of the first cycle.
 *
 * Returns the horizon in seconds; zero or less means a fixed final time has been reached.
 * Usage: `double T = mpcTimeHorizon(settings, 0.5, 0.0, t);`
 */
double mpcTimeHorizon(const mpc_settings& settings, double T0, double t0, double t);

}  // namespace optcon
}  // namespace ct
