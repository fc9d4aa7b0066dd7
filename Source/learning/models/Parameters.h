#pragma once
// The flat parameter vector as named matrices: a layout that hands out consecutive column-major
// blocks (so blocks() tiles the vector with no gaps), Eigen::Map views onto a block (so the flat
// vector IS the storage of every weight matrix, and the trainer's Adam step is the model's update),
// and the seeded initialisers shared by the architectures.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "learning/SequenceModel.h"

namespace arco::models {

// Where one block lives in the flat vector. Views are rebuilt from it at every use rather than
// stored, so they stay valid whatever the caller does to the vector's storage.
struct BlockRef {
    int offset = 0;
    int rows = 0;
    int cols = 0;
    int size() const { return rows * cols; }
};

class ParameterLayout {
public:
    // Appends a rows x cols block right after the previous one.
    BlockRef add(std::string name, int rows, int cols);
    int size() const { return size_; }
    const std::vector<ParameterBlock>& blocks() const { return blocks_; }

private:
    std::vector<ParameterBlock> blocks_;
    int size_ = 0;
};

using MatrixView = Eigen::Map<Eigen::MatrixXd>;
using ConstMatrixView = Eigen::Map<const Eigen::MatrixXd>;
using VectorView = Eigen::Map<Eigen::VectorXd>;
using ConstVectorView = Eigen::Map<const Eigen::VectorXd>;

inline ConstMatrixView view(const Eigen::VectorXd& flat, const BlockRef& b)
{
    return ConstMatrixView(flat.data() + b.offset, b.rows, b.cols);
}
inline MatrixView view(Eigen::VectorXd& flat, const BlockRef& b)
{
    return MatrixView(flat.data() + b.offset, b.rows, b.cols);
}
// A bias or other single-column block as a vector.
inline ConstVectorView vectorView(const Eigen::VectorXd& flat, const BlockRef& b)
{
    return ConstVectorView(flat.data() + b.offset, b.size());
}
inline VectorView vectorView(Eigen::VectorXd& flat, const BlockRef& b)
{
    return VectorView(flat.data() + b.offset, b.size());
}

// Uniform in [0, 1) from the top 53 bits of the engine. Not std::uniform_real_distribution, whose
// algorithm is implementation-defined: the same seed must give the same network on every platform.
double unitUniform(std::mt19937_64& rng);

// Glorot/Xavier uniform: U(-l, l), l = sqrt(6 / (fanIn + fanOut)), drawn in column-major order.
// fanOut defaults to the block's rows and fanIn to its columns (the block maps cols -> rows).
void glorotUniform(Eigen::Ref<Eigen::MatrixXd> w, std::mt19937_64& rng);
void glorotUniform(Eigen::Ref<Eigen::MatrixXd> w, std::mt19937_64& rng, int fanIn, int fanOut);

// Throws std::invalid_argument unless the gradient vector is as long as the parameters.
void checkGradientSize(const Eigen::VectorXd& gradient, int parameterCount);

} // namespace arco::models
