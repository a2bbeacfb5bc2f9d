#pragma once

#include <cstddef>
#include <sstream>
#include <vector>

#include "../common/Error.h"

namespace ct {
namespace core {

/**
 * @brief A sequence of values at discrete sample points (states, controls, gains, times).
 *
 * It is a std::vector (size, operator[], front, back, push_back, constructor (n, value)) with a
 * few helpers that trajectories and solvers use. Eigen fixed-size members are aligned through
 * C++17 aligned new. Usage: `DiscreteArray<StateVector<2>> xs(11, StateVector<2>::Zero());`
 */
template <typename T>
class DiscreteArray : public std::vector<T> {
public:
    using Base = std::vector<T>;
    using Base::Base;

    DiscreteArray() = default;
    DiscreteArray(const Base& other) : Base(other) {}
    DiscreteArray(Base&& other) noexcept : Base(std::move(other)) {}

    //! The underlying std::vector.
    Base& toImplementation() { return *this; }
    const Base& toImplementation() const { return *this; }

    //! Removes the first n entries (used to shift policies in receding-horizon loops).
    void eraseFront(std::size_t n) {
        if (n > this->size()) {
            std::ostringstream os;
            os << "DiscreteArray::eraseFront: cannot erase " << n << " of " << this->size()
               << " entries";
            throw ct::Error(os.str());
        }
        this->erase(this->begin(), this->begin() + static_cast<std::ptrdiff_t>(n));
    }

    //! Adds the same offset to every entry.
    template <typename U>
    void addOffset(const U& offset) {
        for (auto& v : *this)
            v += offset;
    }

    //! Bounds-checked access that names the index and the size on failure.
    T& checkedAt(std::size_t i) {
        checkIndex(i);
        return (*this)[i];
    }
    const T& checkedAt(std::size_t i) const {
        checkIndex(i);
        return (*this)[i];
    }

private:
    void checkIndex(std::size_t i) const {
        if (i >= this->size()) {
            std::ostringstream os;
            os << "DiscreteArray: index " << i << " out of range for size " << this->size();
            throw ct::Error(os.str());
        }
    }
};

}  // namespace core
}  // namespace ct
