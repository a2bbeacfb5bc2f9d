#pragma once

// What the constraint tests share: vectors from brace lists, infinity, and sparsity patterns as
// sets of (row, column). Usage: `using namespace ct_test;` then `vec({-1, kInf})`, `veci({0, 1})`.

#include <Eigen/Core>

#include <initializer_list>
#include <limits>
#include <set>
#include <utility>

namespace ct_test {

constexpr double kInf = std::numeric_limits<double>::infinity();

//! The column vector of the listed values.
template <typename Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> fromList(std::initializer_list<Scalar> values) {
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> r(static_cast<Eigen::Index>(values.size()));
    Eigen::Index i = 0;
    for (const Scalar& v : values)
        r(i++) = v;
    return r;
}
inline Eigen::VectorXd vec(std::initializer_list<double> values) {
    return fromList(values);
}
inline Eigen::VectorXi veci(std::initializer_list<int> values) {
    return fromList(values);
}

//! A sparsity pattern as the set of its (row, column) entries.
using Pattern = std::set<std::pair<int, int>>;
inline Pattern asSet(const Eigen::VectorXi& rows, const Eigen::VectorXi& cols) {
    Pattern s;
    for (Eigen::Index e = 0; e < rows.size(); ++e)
        s.insert({rows(e), cols(e)});
    return s;
}

}  // namespace ct_test
