#include "learning/models/Parameters.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace arco::models {

BlockRef ParameterLayout::add(std::string name, int rows, int cols)
{
    if (rows < 1 || cols < 1)
        throw std::invalid_argument("parameter block " + name + " must be at least 1 x 1");
    const BlockRef ref{size_, rows, cols};
    blocks_.push_back({std::move(name), rows, cols, size_});
    size_ += rows * cols;
    return ref;
}

double unitUniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void glorotUniform(Eigen::Ref<Eigen::MatrixXd> w, std::mt19937_64& rng, int fanIn, int fanOut)
{
    const double limit = std::sqrt(6.0 / static_cast<double>(fanIn + fanOut));
    for (Eigen::Index c = 0; c < w.cols(); ++c)
        for (Eigen::Index r = 0; r < w.rows(); ++r)
            w(r, c) = limit * (2.0 * unitUniform(rng) - 1.0);
}

void glorotUniform(Eigen::Ref<Eigen::MatrixXd> w, std::mt19937_64& rng)
{
    glorotUniform(w, rng, static_cast<int>(w.cols()), static_cast<int>(w.rows()));
}

void checkGradientSize(const Eigen::VectorXd& gradient, int parameterCount)
{
    if (gradient.size() != parameterCount)
        throw std::invalid_argument("backward: the gradient has " + std::to_string(gradient.size()) +
                                    " entries, the model " + std::to_string(parameterCount) + " parameters");
}

} // namespace arco::models
