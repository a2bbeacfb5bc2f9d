#pragma once

namespace ct {
namespace core {

/**
 * @brief What structure a system's dynamics have, so that integrators can exploit it.
 *
 * GENERAL: x' = f(x, t). SECOND_ORDER: q'' = g(q, q', t) stacked as x = [q; q']. SYMPLECTIC:
 * positions and velocities updated separately (semi-implicit integration applies).
 * Usage: `if (system->getType() == SYMPLECTIC) ...`
 */
enum SYSTEM_TYPE { GENERAL = 0, SECOND_ORDER = 1, SYMPLECTIC = 2 };

}  // namespace core
}  // namespace ct
