#pragma once
// What every controller network provides: a flat parameter vector; a training forward pass over a
// sequence of (normalised) feature vectors from a zero state, and its backward pass
// (backpropagation through time for the recurrent ones); and an allocation-free inference step.
// Normalisation (z-scoring of inputs and outputs) lives outside the model, in the trainer and in
// NeuralController.

#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "learning/Architecture.h"

namespace arco {

// A named block of the flat parameter vector: rows x cols, column-major, starting at offset.
struct ParameterBlock {
    std::string name;  // e.g. "W_in", "b_z", "layer1.W_h"
    int rows;
    int cols;
    int offset;
};

class SequenceModel {
public:
    virtual ~SequenceModel() = default;

    virtual Architecture architecture() const = 0;
    // Columns of the feature rows the model reads: kModelInputs (z) unless it was built for a subset
    // of the features (the feature ablation, learning/FeatureSubset.h).
    virtual int inputCount() const { return kModelInputs; }
    int parameterCount() const { return static_cast<int>(parameters_.size()); }
    Eigen::VectorXd& parameters() { return parameters_; }
    const Eigen::VectorXd& parameters() const { return parameters_; }
    virtual std::vector<ParameterBlock> blocks() const = 0;

    // Fills the parameters with a seeded initialisation (Glorot-style for weights, zero biases,
    // and whatever the architecture needs, e.g. gate biases).
    virtual void initialise(std::mt19937_64& rng) = 0;

    // Training. x is T x 7 (normalised features, one row per control step, a sequence that starts
    // from a reset state); returns T x 2. Caches what backward() needs.
    virtual Eigen::MatrixXd forward(const Eigen::MatrixXd& x) = 0;
    // Given dL/dY (T x 2) for the last forward(), ADDS dL/dparameters into gradient.
    virtual void backward(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient) = 0;

    // Batched training over B sequences of equal length T, each from a reset state. Time-major
    // layout: row t*B + b of x ((T*B) x 7) is step t of sequence b, and the result ((T*B) x 2) and
    // dLossdY use the same rows. With B = 1 this is forward()/backward(). The gradient ADDED is the
    // sum over the B sequences, and a recurrent model turns each control step into one
    // matrix-matrix product over the batch instead of B matrix-vector products.
    // The default replays forward()/backward() one sequence at a time (it keeps a copy of x for
    // that); the models in learning/models override both with the real batched pass.
    virtual Eigen::MatrixXd forwardBatch(const Eigen::MatrixXd& x, int batchSize)
    {
        checkBatchShape(x, batchSize, kModelInputs);
        const Eigen::Index steps = x.rows() / batchSize;
        Eigen::MatrixXd y(x.rows(), kModelOutputs);
        Eigen::MatrixXd sequence(steps, kModelInputs);
        for (int b = 0; b < batchSize; ++b) {
            for (Eigen::Index t = 0; t < steps; ++t)
                sequence.row(t) = x.row(t * batchSize + b);
            const Eigen::MatrixXd ySequence = forward(sequence);
            for (Eigen::Index t = 0; t < steps; ++t)
                y.row(t * batchSize + b) = ySequence.row(t);
        }
        replayInput_ = x;
        replayBatchSize_ = batchSize;
        return y;
    }
    virtual void backwardBatch(const Eigen::MatrixXd& dLossdY, Eigen::VectorXd& gradient)
    {
        if (replayBatchSize_ == 0 || dLossdY.rows() != replayInput_.rows() || dLossdY.cols() != kModelOutputs)
            throw std::invalid_argument("backwardBatch: dLossdY does not match the last forwardBatch");
        const int batchSize = replayBatchSize_;
        const Eigen::Index steps = replayInput_.rows() / batchSize;
        Eigen::MatrixXd sequence(steps, kModelInputs), dSequence(steps, kModelOutputs);
        for (int b = 0; b < batchSize; ++b) {
            for (Eigen::Index t = 0; t < steps; ++t) {
                sequence.row(t) = replayInput_.row(t * batchSize + b);
                dSequence.row(t) = dLossdY.row(t * batchSize + b);
            }
            forward(sequence);  // restores this sequence's cached activations
            backward(dSequence, gradient);
        }
    }

    // Inference: fixed-size storage, no allocation. resetState() at the start of a stroke; step()
    // maps one normalised feature vector to one normalised output, carrying the state.
    virtual void resetState() = 0;
    virtual void step(const double* input, double* output) = 0;

    // Multiply-accumulates per inference step (for Table "archcost").
    virtual long macsPerStep() const = 0;

protected:
    // Throws std::invalid_argument unless m is (T*B) x cols with T >= 1 and B >= 1.
    static void checkBatchShape(const Eigen::MatrixXd& m, int batchSize, int cols)
    {
        if (batchSize < 1 || m.cols() != cols || m.rows() == 0 || m.rows() % batchSize != 0)
            throw std::invalid_argument("sequence model: expected (T*B) x " + std::to_string(cols) +
                                        " with T, B >= 1, got " + std::to_string(m.rows()) + " x " +
                                        std::to_string(m.cols()) + " for B = " + std::to_string(batchSize));
    }

    Eigen::VectorXd parameters_;

private:
    Eigen::MatrixXd replayInput_;  // only for the default forwardBatch/backwardBatch
    int replayBatchSize_ = 0;
};

std::unique_ptr<SequenceModel> makeModel(Architecture architecture);

} // namespace arco
