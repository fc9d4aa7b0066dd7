#include "learning/Trainer.h"

#include "util/SplitMix64.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace arco {

namespace {

using SplitMix = SplitMix64;

// Independent streams for the three uses of the seed, so changing e.g. the batch size cannot
// change the split or the initialisation.
enum class Stream : std::uint64_t { Split = 1, Initialisation = 2, BatchOrder = 3 };
std::uint64_t streamSeed(std::uint64_t seed, Stream s)
{
    SplitMix mix(seed ^ (0xa0761d6478bd642full * static_cast<std::uint64_t>(s)));
    return mix.next();
}

template <class T>
void shuffle(std::vector<T>& v, SplitMix& rng)
{
    for (std::size_t i = v.size(); i > 1; --i)
        std::swap(v[i - 1], v[rng.index(i)]);
}

void validate(const TrainingData& data, const TrainingSettings& s, int inputs)
{
    auto fail = [](const std::string& what) { throw std::invalid_argument("training: " + what); };
    if (data.trajectories.size() < 2)
        fail("needs at least 2 trajectories (one to train on, one to validate)");
    for (const Trajectory& t : data.trajectories)
        if (t.features.cols() != inputs || t.increments.cols() != kModelOutputs ||
            t.features.rows() != t.increments.rows() || t.features.rows() == 0)
            fail("a trajectory is not T x " + std::to_string(inputs) +
                 " features (the model's inputs) with T x 2 increments, T >= 1");
    if (!(s.validationShare > 0.0 && s.validationShare < 1.0))
        fail("validation share must be in (0, 1)");
    if (s.batchTrajectories < 1 || s.maxEpochs < 0 || s.patience < 1)
        fail("batch size and patience must be >= 1, max epochs >= 0");
    if (!(s.learningRate > 0.0) || !(s.beta1 >= 0.0 && s.beta1 < 1.0) || !(s.beta2 >= 0.0 && s.beta2 < 1.0) ||
        !(s.epsilon > 0.0))
        fail("Adam needs lr > 0, betas in [0, 1), epsilon > 0");
}

// One split of the data in the model's units.
struct NormalisedSet {
    std::vector<Eigen::MatrixXd> x, y;  // per trajectory: T x 7, T x 2
    Eigen::Index rows = 0;
};

NormalisedSet normalise(const TrainingData& data, const std::vector<std::size_t>& indices, const Normalizer& in,
                        const Normalizer& out)
{
    NormalisedSet set;
    for (std::size_t i : indices) {
        set.x.push_back(in.apply(data.trajectories[i].features));
        set.y.push_back(out.apply(data.trajectories[i].increments));
        set.rows += set.x.back().rows();
    }
    return set;
}

// Sum of squared differences, as a plain loop: Eigen's vectorised reductions trip a false
// -Wmaybe-uninitialized in GCC 12 with AVX-512.
double squaredError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
    double sum = 0.0;
    const double* x = a.data();
    const double* y = b.data();
    for (Eigen::Index k = 0; k < a.size(); ++k)
        sum += (x[k] - y[k]) * (x[k] - y[k]);
    return sum;
}

void requireOutputShape(const Eigen::MatrixXd& y, const Eigen::MatrixXd& target)
{
    if (y.rows() != target.rows() || y.cols() != kModelOutputs)
        throw std::logic_error("training: the model's forward pass did not return one row of 2 per input row");
}

// The passes over a group of trajectories, with buffers that live as long as the fit (resizing a
// buffer to the size it has does not reallocate, so equal-sized batches allocate nothing here).
class BatchRunner {
public:
    BatchRunner(SequenceModel& model, bool recurrent) : model_(model), recurrent_(recurrent) {}

    // Sum of squared errors over the trajectories set.x[order[k]], k in [first, last); when
    // gradient is given, ADDS d(scale * that sum)/dparameters into it.
    double run(const NormalisedSet& set, const std::vector<std::size_t>& order, std::size_t first, std::size_t last,
               double scale, Eigen::VectorXd* gradient)
    {
        const auto count = static_cast<int>(last - first);
        const Eigen::Index steps = set.x[order[first]].rows();
        bool equalLengths = true;
        for (std::size_t k = first; k < last; ++k)
            equalLengths = equalLengths && set.x[order[k]].rows() == steps;

        if (equalLengths) {
            // The batched path: time-major, row t*B + b is step t of sequence b.
            x_.resize(steps * count, model_.inputCount());
            y_.resize(steps * count, kModelOutputs);
            for (int b = 0; b < count; ++b) {
                const Eigen::MatrixXd& xs = set.x[order[first + static_cast<std::size_t>(b)]];
                const Eigen::MatrixXd& ys = set.y[order[first + static_cast<std::size_t>(b)]];
                for (Eigen::Index t = 0; t < steps; ++t) {
                    x_.row(t * count + b) = xs.row(t);
                    y_.row(t * count + b) = ys.row(t);
                }
            }
            return pass(count, scale, gradient);
        }
        if (!recurrent_) {
            // Rows are independent: one below the other is one sequence of them all.
            Eigen::Index rows = 0;
            for (std::size_t k = first; k < last; ++k)
                rows += set.x[order[k]].rows();
            x_.resize(rows, model_.inputCount());
            y_.resize(rows, kModelOutputs);
            Eigen::Index r = 0;
            for (std::size_t k = first; k < last; ++k) {
                const Eigen::Index t = set.x[order[k]].rows();
                x_.middleRows(r, t) = set.x[order[k]];
                y_.middleRows(r, t) = set.y[order[k]];
                r += t;
            }
            return pass(1, scale, gradient);
        }
        // Recurrent with unequal lengths: one sequence at a time.
        double sum = 0.0;
        for (std::size_t k = first; k < last; ++k) {
            x_ = set.x[order[k]];
            y_ = set.y[order[k]];
            sum += pass(1, scale, gradient);
        }
        return sum;
    }

private:
    double pass(int batch, double scale, Eigen::VectorXd* gradient)
    {
        const Eigen::MatrixXd y = model_.forwardBatch(x_, batch);
        requireOutputShape(y, y_);
        const double sum = squaredError(y, y_);
        if (gradient) {
            dLossdY_.resize(y.rows(), kModelOutputs);
            dLossdY_.noalias() = scale * (y - y_);
            model_.backwardBatch(dLossdY_, *gradient);
        }
        return sum;
    }

    SequenceModel& model_;
    bool recurrent_;
    Eigen::MatrixXd x_, y_, dLossdY_;
};

// Mean squared error per output value over a whole set (no gradient), in one batched pass.
double evaluate(BatchRunner& runner, const NormalisedSet& set, const std::vector<std::size_t>& all)
{
    return runner.run(set, all, 0, all.size(), 0.0, nullptr) / static_cast<double>(set.rows * kModelOutputs);
}

class Adam {
public:
    Adam(Eigen::Index n, const TrainingSettings& s) : m_(Eigen::VectorXd::Zero(n)), v_(Eigen::VectorXd::Zero(n)), s_(s) {}
    void step(Eigen::VectorXd& parameters, const Eigen::VectorXd& gradient)
    {
        ++t_;
        const double c1 = 1.0 / (1.0 - std::pow(s_.beta1, static_cast<double>(t_)));
        const double c2 = 1.0 / (1.0 - std::pow(s_.beta2, static_cast<double>(t_)));
        // A scalar loop with std::sqrt: Eigen's AVX-512 sqrt is an rsqrt approximation under its
        // default EIGEN_FAST_MATH, and a ~1400-element update costs nothing next to the passes.
        for (Eigen::Index k = 0; k < parameters.size(); ++k) {
            const double g = gradient[k];
            m_[k] = s_.beta1 * m_[k] + (1.0 - s_.beta1) * g;
            v_[k] = s_.beta2 * v_[k] + (1.0 - s_.beta2) * g * g;
            parameters[k] -= s_.learningRate * (m_[k] * c1) / (std::sqrt(v_[k] * c2) + s_.epsilon);
        }
    }

private:
    Eigen::VectorXd m_, v_;
    const TrainingSettings& s_;
    long t_ = 0;
};

} // namespace

TrajectorySplit splitTrajectories(std::size_t count, double validationShare, std::uint64_t seed)
{
    if (count < 2)
        throw std::invalid_argument("training: needs at least 2 trajectories to split");
    std::vector<std::size_t> order(count);
    for (std::size_t i = 0; i < count; ++i)
        order[i] = i;
    SplitMix rng(streamSeed(seed, Stream::Split));
    shuffle(order, rng);
    const auto wanted = static_cast<std::size_t>(std::llround(validationShare * static_cast<double>(count)));
    const std::size_t validation = std::clamp<std::size_t>(wanted, 1, count - 1);
    TrajectorySplit split;
    split.validation.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(validation));
    split.training.assign(order.begin() + static_cast<std::ptrdiff_t>(validation), order.end());
    std::sort(split.validation.begin(), split.validation.end());
    std::sort(split.training.begin(), split.training.end());
    return split;
}

TrainingResult trainModel(SequenceModel& model, const TrainingData& data, const TrainingSettings& settings,
                          const std::function<void(const EpochReport&)>& onEpoch)
{
    const auto started = std::chrono::steady_clock::now();
    validate(data, settings, model.inputCount());
    TrainingResult result;

    const TrajectorySplit split = splitTrajectories(data.trajectories.size(), settings.validationShare, settings.seed);
    std::vector<const Eigen::MatrixXd*> trainX, trainY;
    for (std::size_t i : split.training) {
        trainX.push_back(&data.trajectories[i].features);
        trainY.push_back(&data.trajectories[i].increments);
    }
    result.inputs = Normalizer::fit(trainX);
    result.outputs = Normalizer::fit(trainY);
    const NormalisedSet train = normalise(data, split.training, result.inputs, result.outputs);
    const NormalisedSet validation = normalise(data, split.validation, result.inputs, result.outputs);

    std::mt19937_64 initRng(streamSeed(settings.seed, Stream::Initialisation));
    model.initialise(initRng);
    const bool recurrent = isRecurrent(model.architecture());
    Eigen::VectorXd& parameters = model.parameters();
    const Eigen::Index n = parameters.size();
    if (n == 0)
        throw std::logic_error("training: the model has no parameters after initialise()");

    // Everything the loop touches is sized here.
    Eigen::VectorXd gradient(n), best = parameters;
    Adam adam(n, settings);
    BatchRunner runner(model, recurrent);
    const auto batchSize = static_cast<std::size_t>(settings.batchTrajectories);
    std::vector<std::size_t> order(train.x.size()), allTraining(train.x.size()), allValidation(validation.x.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        order[k] = allTraining[k] = k;
    for (std::size_t k = 0; k < allValidation.size(); ++k)
        allValidation[k] = k;
    SplitMix batchRng(streamSeed(settings.seed, Stream::BatchOrder));

    result.initialValidationLoss = evaluate(runner, validation, allValidation);
    result.bestValidationLoss = std::isfinite(result.initialValidationLoss) ? result.initialValidationLoss
                                                                            : std::numeric_limits<double>::infinity();
    result.bestEpoch = 0;
    result.trainingHistory.reserve(static_cast<std::size_t>(settings.maxEpochs));
    result.validationHistory.reserve(static_cast<std::size_t>(settings.maxEpochs));

    for (int epoch = 1; epoch <= settings.maxEpochs; ++epoch) {
        shuffle(order, batchRng);
        double epochSum = 0.0;
        for (std::size_t first = 0; first < order.size(); first += batchSize) {
            const std::size_t last = std::min(order.size(), first + batchSize);
            Eigen::Index rows = 0;
            for (std::size_t k = first; k < last; ++k)
                rows += train.x[order[k]].rows();
            // The batch loss is sum(err^2) / (rows * 2), so dL/dY = err / rows.
            gradient.setZero();
            epochSum += runner.run(train, order, first, last, 1.0 / static_cast<double>(rows), &gradient);
            adam.step(parameters, gradient);
        }

        const EpochReport report{epoch, epochSum / static_cast<double>(train.rows * kModelOutputs),
                                 evaluate(runner, validation, allValidation)};
        result.epochs = epoch;
        result.trainingHistory.push_back(report.trainingLoss);
        result.validationHistory.push_back(report.validationLoss);
        if (report.validationLoss < result.bestValidationLoss) {
            result.bestValidationLoss = report.validationLoss;
            result.bestEpoch = epoch;
            best = parameters;
        }
        if (onEpoch)
            onEpoch(report);
        if (epoch - result.bestEpoch >= settings.patience)
            break;
    }

    parameters = best;
    result.trainingLoss = evaluate(runner, train, allTraining);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

ModelScaling modelScaling(const Normalizer& inputs, const Normalizer& outputs)
{
    if (inputs.columns() != kModelInputs || outputs.columns() != kModelOutputs)
        throw std::invalid_argument("model scaling needs a 7-column input and a 2-column output normalizer");
    ModelScaling s{inputs, outputs};
    return s;
}

} // namespace arco
