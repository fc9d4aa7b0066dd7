#pragma once
// Supervised training of a controller network on the teacher's labels (paper section "Training"):
// z-scored inputs and outputs, Adam on the mean-squared error of the normalised outputs, early
// stopping on a held-out 15% of the trajectories, the best parameters restored.
//
// Mini-batches are of whole trajectories. A recurrent model is trained by backpropagation through
// time over each trajectory from a reset state; the feedforward one sees the same rows. A batch of
// equal-length trajectories (the generator's are all 30 steps) goes through the model's batched
// pass, forwardBatch/backwardBatch, in one call: the same summed gradient as one pass per
// trajectory, but every control step is a matrix-matrix product over the batch. Unequal lengths
// fall back to stacked rows (feedforward) or one sequence at a time (recurrent).
//
// Deterministic: the same data, settings and seed give bit-identical parameters. Single-threaded,
// so a board can run one fit per core.

#include <cstdint>
#include <functional>
#include <vector>

#include "learning/NeuralController.h"
#include "learning/Normalizer.h"
#include "learning/SequenceModel.h"
#include "learning/TrainingData.h"

namespace arco {

struct TrainingSettings {
    std::uint64_t seed = 1;         // split, initialisation and batch order all derive from it
    double validationShare = 0.15;  // of the trajectories, held out (the paper's 15%)
    // Trajectories per Adam step: 2 x 30 = 60 rows, ~213 steps per epoch on the paper's 425
    // training trajectories. An epoch costs about the same whatever the batch (~10 ms for the GRU with
    // batch 2 or 8), so smaller batches buy more updates for the same time; on the A data set they
    // reach the same validation loss in fewer epochs: with 8 the MLP ran into the 600-epoch cap, with
    // 2 it stops after ~300-370 and the GRU after ~150-170 (seeds 1 and 2).
    int batchTrajectories = 2;
    int maxEpochs = 600;
    // Epochs without a new best validation loss before stopping. 25: the validation loss of these
    // small models is noisy by a few percent from epoch to epoch, and a shorter wait stops on noise.
    int patience = 25;
    double learningRate = 1e-3;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double epsilon = 1e-8;
};

struct EpochReport {
    int epoch;              // 1-based
    double trainingLoss;    // mean over the epoch's mini-batches, each as the model stood before its step
    double validationLoss;  // on the held-out trajectories after the epoch
};

struct TrainingResult {
    int epochs = 0;                     // epochs run
    int bestEpoch = 0;                  // whose parameters the model now holds (0: the initialisation)
    double bestValidationLoss = 0.0;
    double trainingLoss = 0.0;          // of the restored (best) parameters over the whole training split
    double initialValidationLoss = 0.0; // of the freshly initialised model
    double seconds = 0.0;               // wall time of the fit
    Normalizer inputs, outputs;         // fitted on the training split; the model works in their units
    std::vector<double> trainingHistory, validationHistory;  // one entry per epoch (EpochReport's)
};

// Which trajectories train and which validate: a seeded shuffle of the indices, the first
// round(validationShare x count) (at least 1, at most count - 1) validating. Both lists ascending.
struct TrajectorySplit {
    std::vector<std::size_t> training, validation;
};
TrajectorySplit splitTrajectories(std::size_t count, double validationShare, std::uint64_t seed);

// Initialises the model from the seed and trains it; on return the model holds the best parameters.
// Losses are mean squared errors per output value in normalised units (1 = predicting the mean).
// Throws std::invalid_argument for fewer than 2 trajectories, malformed data or bad settings.
TrainingResult trainModel(SequenceModel& model, const TrainingData& data, const TrainingSettings& settings,
                          const std::function<void(const EpochReport&)>& onEpoch = {});

// The fitted normalisers in the form NeuralController takes.
ModelScaling modelScaling(const Normalizer& inputs, const Normalizer& outputs);

} // namespace arco
