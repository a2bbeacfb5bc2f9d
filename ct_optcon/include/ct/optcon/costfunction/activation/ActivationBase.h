#pragma once

namespace ct {
namespace optcon {

/**
 * @brief A time activation a(t) that scales a cost term: L(x, u, t) = a(t) l(x, u, t).
 *
 * The default is always active, a(t) = 1. Activations depend on time only, so every derivative
 * engine treats them as a known factor. Usage: `term->setTimeActivation(activation);`
 */
class ActivationBase {
public:
    virtual ~ActivationBase() = default;
    virtual ActivationBase* clone() const { return new ActivationBase(*this); }
    virtual double computeActivation(double /*t*/) const { return 1.0; }
    //! False where a(t) = 0, so that a container can skip the term.
    virtual bool isActive(double t) const { return computeActivation(t) != 0.0; }
};

}  // namespace optcon
}  // namespace ct
