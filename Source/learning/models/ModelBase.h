#pragma once
// What the six architectures share: the block list of their flat parameter vector, and the
// single-sequence training pass expressed as the batched one with B = 1 (one code path to get the
// gradients right, and forward() on a T x 7 matrix is exactly forwardBatch() with one sequence).
//
// Internal layout of the training caches (all architectures): feature-major, one column per row of
// the input, time-major across the batch, so column t*B + b is step t of sequence b. One control step
// of the whole batch is then a contiguous block of B columns, and every input-side product over the
// whole sequence is a single matrix-matrix product.
//
// Threads: training (forward/backward) and inference (resetState/step) use separate storage, but a
// model is not safe to use from two threads at once. step() is [audio thread]-safe: no allocation,
// no locks, no exceptions.

#include <string>
#include <vector>

#include "learning/SequenceModel.h"
#include "learning/models/Parameters.h"

namespace arco::models {

class ModelBase : public SequenceModel {
public:
    std::vector<ParameterBlock> blocks() const final { return layout_.blocks(); }

    Eigen::MatrixXd forward(const Eigen::MatrixXd& x) final { return forwardBatch(x, 1); }
    void backward(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient) final { backwardBatch(dLossdY, gradient); }
    int inputCount() const final { return inputs_; }

protected:
    // Call once the layout is complete: sizes the flat vector (zeros until initialise()).
    void allocateParameters() { parameters_ = Eigen::VectorXd::Zero(layout_.size()); }

    // Records the batch shape of a forward pass after checking it.
    void beginForward(const Eigen::MatrixXd& x, int batchSize);
    // Checks dLossdY and the gradient against the last forward pass.
    void beginBackward(const Eigen::MatrixXd& dLossdY, const Eigen::VectorXd& gradient) const;

    // Sets the input width (>= 1) before the layout is built; the constructors take it as an optional
    // last argument whose default, kModelInputs, is the paper's 7 features.
    void setInputCount(int inputs);

    ParameterLayout layout_;
    int inputs_ = kModelInputs;
    int batch_ = 0;  // B of the last forward pass (0: none yet)
    int steps_ = 0;  // T
    int columns() const { return batch_ * steps_; }
};

} // namespace arco::models
