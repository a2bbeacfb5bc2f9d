#pragma once

#include <string>

namespace ct {
namespace core {

/**
 * @brief The integration schemes an Integrator offers.
 *
 * Fixed step: EULER, RK4, MODIFIED_MIDPOINT (Boost.Odeint, floating-point scalars), EULERCT and
 * RK4CT (ct's own, any scalar incl. AD). Adaptive, error-controlled (Boost.Odeint): ODE45
 * (Dormand-Prince 5(4)), RK5VARIABLE (Cash-Karp 5(4)), RK78 (Fehlberg 7(8)), BULIRSCHSTOER.
 * Symplectic, for SymplecticSystem: EULER_SYM (semi-implicit Euler, any scalar) and RK_SYM
 * (McLachlan's 4th-order symplectic RKN, Boost.Odeint). Usage: `Integrator<2> i(sys, ODE45);`
 */
enum IntegrationType {
    EULER,
    RK4,
    MODIFIED_MIDPOINT,
    ODE45,
    RK5VARIABLE,
    RK78,
    BULIRSCHSTOER,
    EULERCT,
    RK4CT,
    EULER_SYM,
    RK_SYM
};

//! The enum's name as text ("RK4"), for messages and logs.
inline std::string toString(IntegrationType type) {
    switch (type) {
        case EULER:
            return "EULER";
        case RK4:
            return "RK4";
        case MODIFIED_MIDPOINT:
            return "MODIFIED_MIDPOINT";
        case ODE45:
            return "ODE45";
        case RK5VARIABLE:
            return "RK5VARIABLE";
        case RK78:
            return "RK78";
        case BULIRSCHSTOER:
            return "BULIRSCHSTOER";
        case EULERCT:
            return "EULERCT";
        case RK4CT:
            return "RK4CT";
        case EULER_SYM:
            return "EULER_SYM";
        case RK_SYM:
            return "RK_SYM";
    }
    return "unknown IntegrationType " + std::to_string(static_cast<int>(type));
}

//! True for the error-controlled schemes, whose step size adapts to the tolerances.
inline bool isAdaptive(IntegrationType type) {
    return type == ODE45 || type == RK5VARIABLE || type == RK78 || type == BULIRSCHSTOER;
}

//! True for the schemes that need a SymplecticSystem.
inline bool isSymplectic(IntegrationType type) {
    return type == EULER_SYM || type == RK_SYM;
}

//! True for the schemes implemented with Boost.Odeint (floating-point scalars only).
inline bool usesOdeint(IntegrationType type) {
    return type != EULERCT && type != RK4CT && type != EULER_SYM;
}

}  // namespace core
}  // namespace ct
