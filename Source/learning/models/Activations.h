#pragma once
// Elementwise nonlinearities shared by the training pass and the inference step, so the two paths
// evaluate the same formula. Written through exp because Eigen 3.4 vectorises exp for double but
// not tanh (a packet tanh exists only for float, and only under fast-math), and the activations are
// a large part of a small network's cost.
//
// Accuracy: both forms are within a few ulp of 1 in absolute terms (tanh near 0 loses relative
// accuracy but not absolute accuracy, which is what the outputs carry). Both saturate correctly:
// exp overflowing to +inf gives exactly -1 / 0, exp underflowing to 0 gives exactly 1.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace arco::models {

// 1 / (1 + exp(-x))
template <typename Derived>
auto sigmoid(const Eigen::ArrayBase<Derived>& x)
{
    return 1.0 / (1.0 + (-x).exp());
}

// tanh x = 1 - 2 / (1 + exp(2x))
template <typename Derived>
auto tanhViaExp(const Eigen::ArrayBase<Derived>& x)
{
    return 1.0 - 2.0 / (1.0 + (2.0 * x).exp());
}

// log(1 + exp(x)) without overflow for large x and without losing small values for very negative x.
inline double softplus(double x) { return std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x))); }

// (d softplus / dx is sigmoid(x).)

} // namespace arco::models
