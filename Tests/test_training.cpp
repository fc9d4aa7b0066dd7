// Training the controllers: the z-scoring, the trainer (split, Adam, early stopping, determinism),
// the teacher's data set and its cache. The trainer is exercised with two toy models defined here
// (one feedforward, one recurrent), so these tests do not depend on the real architectures; the
// real MLP and GRU get one run each at the end.

// GCC 12 reports a false "may be used uninitialized" inside Eigen's AVX-512 reductions; the state
// at the intrinsics headers decides, so this comes before every include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <string>

#include "control/MapFile.h"
#include "control/MapGeneration.h"
#include "control/MapLookupController.h"
#include "learning/DatasetCache.h"
#include "learning/DatasetGeneration.h"
#include "learning/Normalizer.h"
#include "learning/SequenceModel.h"
#include "learning/Trainer.h"

using namespace arco;

namespace {

// y_t = x_t W + b (+ h_t v with h_t = lambda h_{t-1} + x_t . u when recurrent). Small enough to
// train in milliseconds. It keeps SequenceModel's default forwardBatch/backwardBatch, which replay
// forward()/backward() per sequence of the documented time-major layout: the recurrent toy only
// learns its memory target if the trainer lays its batches out that way.
class ToyModel final : public SequenceModel {
public:
    explicit ToyModel(bool recurrent) : recurrent_(recurrent) { parameters_.setZero(recurrent ? 25 : 16); }

    Architecture architecture() const override { return recurrent_ ? Architecture::Gru : Architecture::Mlp; }
    std::vector<ParameterBlock> blocks() const override
    {
        std::vector<ParameterBlock> b{{"W", 7, 2, 0}, {"b", 1, 2, 14}};
        if (recurrent_) {
            b.push_back({"u", 7, 1, 16});
            b.push_back({"v", 1, 2, 23});
        }
        return b;
    }
    void initialise(std::mt19937_64& rng) override
    {
        std::normal_distribution<double> n(0.0, 0.3);
        for (Eigen::Index k = 0; k < parameters_.size(); ++k)
            parameters_[k] = (k >= 14 && k < 16) ? 0.0 : n(rng);
    }
    Eigen::MatrixXd forward(const Eigen::MatrixXd& x) override
    {
        x_ = x;
        Eigen::MatrixXd y = (x * W()).rowwise() + b();
        if (recurrent_) {
            h_.resize(x.rows());
            double h = 0.0;
            for (Eigen::Index t = 0; t < x.rows(); ++t) {
                h = kLambda * h + x.row(t).dot(u());
                h_[t] = h;
                y.row(t) += h * v();
            }
        }
        return y;
    }
    void backward(const Eigen::MatrixXd& dY, Eigen::VectorXd& g) override
    {
        Eigen::Map<Eigen::MatrixXd>(g.data(), 7, 2) += x_.transpose() * dY;
        g.segment(14, 2) += dY.colwise().sum().transpose();
        if (recurrent_) {
            double dh = 0.0;
            for (Eigen::Index t = x_.rows() - 1; t >= 0; --t) {
                dh = dY.row(t).dot(v()) + kLambda * dh;
                g.segment(16, 7) += dh * x_.row(t).transpose();
                g.segment(23, 2) += h_[t] * dY.row(t).transpose();
            }
        }
    }
    void resetState() override { state_ = 0.0; }
    void step(const double* in, double* out) override
    {
        const Eigen::Map<const Eigen::RowVectorXd> x(in, 7);
        Eigen::RowVector2d y = x * W() + b();
        if (recurrent_) {
            state_ = kLambda * state_ + x.dot(u());
            y += state_ * v();
        }
        out[0] = y[0];
        out[1] = y[1];
    }
    long macsPerStep() const override { return recurrent_ ? 23 : 14; }

private:
    static constexpr double kLambda = 0.5;
    Eigen::Map<const Eigen::MatrixXd> W() const { return {parameters_.data(), 7, 2}; }
    Eigen::Map<const Eigen::RowVectorXd> b() const { return {parameters_.data() + 14, 2}; }
    Eigen::Map<const Eigen::RowVectorXd> u() const { return {parameters_.data() + 16, 7}; }
    Eigen::Map<const Eigen::RowVectorXd> v() const { return {parameters_.data() + 23, 2}; }

    bool recurrent_;
    Eigen::MatrixXd x_;
    Eigen::VectorXd h_;
    double state_ = 0.0;
};

// Features on the real ones' scales (so normalisation matters) and a target the toy models can
// represent: a linear map of the features plus, when `memory`, a leaky sum of one of them. With
// `learnable` false the target is pure noise, which only overfitting can "fit".
TrainingData syntheticData(int trajectories, int steps, std::uint64_t seed, bool memory = false, bool learnable = true)
{
    const double mean[7] = {0.5, 2.0, 0.6, 5.0, 0.3, 1.5, 0.25};
    const double scale[7] = {0.3, 1.5, 0.3, 30.0, 0.8, 1.0, 0.1};
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    TrainingData data;
    data.seed = seed;
    data.mapIdentity = "synthetic";
    for (int i = 0; i < trajectories; ++i) {
        Trajectory t;
        t.kind = static_cast<TrajectoryKind>(i % 3);
        t.features.resize(steps, 7);
        t.increments.resize(steps, 2);
        double leaky = 0.0;
        for (int r = 0; r < steps; ++r) {
            double z[7];
            for (int k = 0; k < 7; ++k) {
                z[k] = n(rng);
                t.features(r, k) = mean[k] + scale[k] * z[k];
            }
            leaky = 0.5 * leaky + z[3];
            if (learnable) {
                t.increments(r, 0) = 0.02 * (0.8 * z[5] - 0.5 * z[2] + 0.3 * z[0]) + 0.001 + (memory ? 0.015 * leaky : 0.0);
                t.increments(r, 1) = 0.005 * (0.6 * z[6] + 0.4 * z[4] - 0.2 * z[1]) + (memory ? 0.004 * leaky : 0.0);
            } else {
                t.increments(r, 0) = 0.02 * n(rng);
                t.increments(r, 1) = 0.005 * n(rng);
            }
        }
        data.trajectories.push_back(std::move(t));
    }
    return data;
}

// A coarse (9 x 9) seconds-window map of A: enough Helmholtz cells to teach from, in well under a second.
const PlayabilityMap& coarseMapA()
{
    static const PlayabilityMap map = [] {
        MapGenerationSettings settings;
        settings.grid.forces = 9;
        settings.grid.speeds = 9;
        settings.window = secondsMapWindow();
        settings.threads = 2;
        return generateMap(BowedStringSetup{}, settings);
    }();
    return map;
}

DatasetSettings smallDataset(unsigned threads)
{
    DatasetSettings s;
    s.trajectories = 12;
    s.steps = 10;
    s.threads = threads;
    return s;
}

bool identical(const TrainingData& a, const TrainingData& b)
{
    if (a.trajectories.size() != b.trajectories.size() || a.string != b.string || a.seed != b.seed ||
        a.mapIdentity != b.mapIdentity)
        return false;
    for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
        const Trajectory& x = a.trajectories[i];
        const Trajectory& y = b.trajectories[i];
        if (x.kind != y.kind || x.features.rows() != y.features.rows() || x.features != y.features ||
            x.increments != y.increments)
            return false;
    }
    return true;
}

const MapCell& nearestCell(const PlayabilityMap& map, double contactForce, double bowSpeed)
{
    auto index = [](double x, double lo, double hi, int n) {
        return static_cast<int>(std::clamp(std::round((x - lo) / (hi - lo) * (n - 1)), 0.0, n - 1.0));
    };
    return map.at(index(contactForce, map.grid.forceMin, map.grid.forceMax, map.grid.forces),
                  index(bowSpeed, map.grid.speedMin, map.grid.speedMax, map.grid.speeds));
}

// A fresh, empty directory for one test's cache.
std::filesystem::path freshDirectory(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() /
                     ("arco-test-" + name + "-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

TrainingSettings quickTraining()
{
    TrainingSettings s;
    s.learningRate = 1e-2;
    s.maxEpochs = 150;
    s.patience = 25;
    return s;
}

// Everything a small (12 x 10) data set must satisfy whatever the exploration: shapes, finite
// features, commands in the box, kinds 5/4/3, starts and excursions where documented, and labels
// that are exactly the teacher's increment from the recorded state, clipped to the rate limits.
void checkTeacherData(const TrainingData& one, const PlayabilityMap& map, const DatasetSettings& settings)
{
    const BowedStringSetup string;
    const ControlSettings& c = settings.control;
    const CommandBox box = commandBoxFor(string.geometry.string, c.box);
    REQUIRE(one.trajectories.size() == 12);
    MapLookupController teacher(map);
    int kinds[3] = {0, 0, 0};
    double largestForceLabel = 0.0, largestSpeedLabel = 0.0;
    for (const Trajectory& t : one.trajectories) {
        ++kinds[static_cast<int>(t.kind)];
        REQUIRE(t.features.rows() == 10);
        REQUIRE(t.features.cols() == 7);
        REQUIRE(t.increments.rows() == 10);
        REQUIRE(t.increments.cols() == 2);
        CHECK(t.features.allFinite());
        CHECK(t.increments.allFinite());
        CHECK(t.features(0, kStroke) <= 0.6);
        for (Eigen::Index r = 0; r < 10; ++r) {
            const double s = t.features(r, kStroke), force = t.features(r, kFrogForce), speed = t.features(r, kBowSpeed);
            CHECK(std::fabs(t.increments(r, 0)) <= c.maxFrogForceStep);
            CHECK(std::fabs(t.increments(r, 1)) <= c.maxBowSpeedStep);
            CHECK(force >= box.frogForceMin);
            CHECK(force <= box.frogForceMax);
            CHECK(speed >= box.bowSpeedMin);
            CHECK(speed <= box.bowSpeedMax);
            CHECK(t.features(r, kRegimeLabel) >= 1.0);
            CHECK(t.features(r, kRegimeLabel) <= 6.0);
            if (r > 0)
                CHECK(s >= t.features(r - 1, kStroke));
            // The label is the teacher's increment from these commands at the next step's s, clipped.
            const double next = std::min(1.0, s + speed * c.stepSeconds / c.bowLength);
            double targetForce = force, targetSpeed = speed;
            teacher.target(next, force, speed, c, box, targetForce, targetSpeed);
            CHECK(t.increments(r, 0) == Approx(std::clamp(targetForce - force, -c.maxFrogForceStep, c.maxFrogForceStep)).margin(1e-12));
            CHECK(t.increments(r, 1) == Approx(std::clamp(targetSpeed - speed, -c.maxBowSpeedStep, c.maxBowSpeedStep)).margin(1e-12));
            largestForceLabel = std::max(largestForceLabel, std::fabs(t.increments(r, 0)));
            largestSpeedLabel = std::max(largestSpeedLabel, std::fabs(t.increments(r, 1)));
        }
        const double alpha0 = 1.0 - (1.0 - c.alphaTip) * t.features(0, kStroke);
        if (t.kind != TrajectoryKind::Recovery) {
            // Starts on a Helmholtz cell rescaled to frog force at the start s.
            CHECK(nearestCell(map, alpha0 * t.features(0, kFrogForce), t.features(0, kBowSpeed)).regime == Regime::Helmholtz);
        }
        if (t.kind == TrajectoryKind::BoundaryCrossing) {
            // Step steps/2 ran under a point of the box outside the band.
            const double s = t.features(5, kStroke);
            const double alpha = 1.0 - (1.0 - c.alphaTip) * s;
            CHECK(nearestCell(map, alpha * t.features(5, kFrogForce), t.features(5, kBowSpeed)).regime != Regime::Helmholtz);
        }
    }
    // 40/30/30 of 12.
    CHECK(kinds[static_cast<int>(TrajectoryKind::Tracking)] == 5);
    CHECK(kinds[static_cast<int>(TrajectoryKind::BoundaryCrossing)] == 4);
    CHECK(kinds[static_cast<int>(TrajectoryKind::Recovery)] == 3);
    // Somewhere the teacher asks for a full rate-limited step (recoveries start far from the band).
    CHECK(largestForceLabel == c.maxFrogForceStep);
    CHECK(largestSpeedLabel == c.maxBowSpeedStep);

}

} // namespace

TEST_CASE("the normaliser z-scores columns, inverts exactly, and survives a constant column", "[training]")
{
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::MatrixXd x(200, 3);
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
        x(r, 0) = 5.0 + 2.0 * n(rng);
        x(r, 1) = -0.01 + 0.003 * n(rng);
        x(r, 2) = 4.0;  // constant
    }
    const Normalizer norm = Normalizer::fit(x);
    const Eigen::MatrixXd z = norm.apply(x);
    CHECK(z.col(0).mean() == Approx(0.0).margin(1e-12));
    CHECK(z.col(1).mean() == Approx(0.0).margin(1e-12));
    CHECK(std::sqrt(z.col(0).array().square().mean()) == Approx(1.0));
    CHECK(std::sqrt(z.col(1).array().square().mean()) == Approx(1.0));
    CHECK(norm.stdDev()[2] == Normalizer::kStdFloor);
    CHECK(z.col(2).cwiseAbs().maxCoeff() == 0.0);
    CHECK(z.allFinite());
    CHECK((norm.invert(z) - x).cwiseAbs().maxCoeff() < 1e-12);

    // The row form (for inference) agrees with the matrix form.
    double row[3];
    const Eigen::RowVector3d r7 = x.row(7);
    norm.apply(r7.data(), row);
    for (int k = 0; k < 3; ++k)
        CHECK(row[k] == z(7, k));
    norm.invert(row, row);
    for (int k = 0; k < 3; ++k)
        CHECK(row[k] == Approx(r7[k]));

    // Fitting on blocks is fitting on their rows stacked.
    const Eigen::MatrixXd top = x.topRows(80), bottom = x.bottomRows(120);
    const Normalizer blocks = Normalizer::fit(std::vector{&top, &bottom});
    CHECK((blocks.mean() - norm.mean()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((blocks.stdDev() - norm.stdDev()).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("the split is by trajectory, 15% held out, seeded, the normalisers see only the training split",
          "[training]")
{
    const TrajectorySplit split = splitTrajectories(500, 0.15, 1);
    CHECK(split.validation.size() == 75);
    CHECK(split.training.size() == 425);
    std::set<std::size_t> all(split.training.begin(), split.training.end());
    all.insert(split.validation.begin(), split.validation.end());
    CHECK(all.size() == 500);
    CHECK(*all.rbegin() == 499);
    CHECK(splitTrajectories(500, 0.15, 1).validation == split.validation);
    CHECK(splitTrajectories(500, 0.15, 2).validation != split.validation);
    CHECK(splitTrajectories(20, 0.15, 1).validation.size() == 3);
    CHECK(splitTrajectories(2, 0.15, 1).validation.size() == 1);

    // trainModel uses this split: its normalisers are fitted on exactly those trajectories' rows.
    const TrainingData data = syntheticData(40, 12, 5);
    TrainingSettings settings = quickTraining();
    settings.maxEpochs = 1;
    settings.seed = 9;
    ToyModel model(false);
    const TrainingResult result = trainModel(model, data, settings);
    const TrajectorySplit used = splitTrajectories(40, 0.15, 9);
    CHECK(used.validation.size() == 6);
    std::vector<const Eigen::MatrixXd*> x, y;
    for (std::size_t i : used.training) {
        x.push_back(&data.trajectories[i].features);
        y.push_back(&data.trajectories[i].increments);
    }
    CHECK(result.inputs.mean() == Normalizer::fit(x).mean());
    CHECK(result.inputs.stdDev() == Normalizer::fit(x).stdDev());
    CHECK(result.outputs.mean() == Normalizer::fit(y).mean());
    CHECK(result.outputs.stdDev() == Normalizer::fit(y).stdDev());
}

TEST_CASE("training lowers the validation loss substantially on a learnable target", "[training]")
{
    for (bool recurrent : {false, true}) {
        INFO((recurrent ? "recurrent toy" : "feedforward toy"));
        const TrainingData data = syntheticData(60, 20, 11, /*memory=*/recurrent);
        ToyModel model(recurrent);
        std::vector<EpochReport> reports;
        const TrainingResult r = trainModel(model, data, quickTraining(), [&](const EpochReport& e) { reports.push_back(e); });
        INFO("initial " << r.initialValidationLoss << ", best " << r.bestValidationLoss << " at epoch " << r.bestEpoch
                        << " of " << r.epochs);
        CHECK(r.initialValidationLoss > 0.3);
        CHECK(r.bestValidationLoss < 0.02 * r.initialValidationLoss);
        CHECK(r.trainingLoss < 0.02);
        CHECK(static_cast<int>(reports.size()) == r.epochs);
        CHECK(static_cast<int>(r.validationHistory.size()) == r.epochs);
        CHECK(reports.back().validationLoss == r.validationHistory.back());
        CHECK(r.seconds > 0.0);
    }
}

TEST_CASE("trajectories of unequal length train too (stacked rows, or one sequence at a time)", "[training]")
{
    TrainingData data = syntheticData(60, 20, 13, /*memory=*/true);
    for (std::size_t i = 0; i < data.trajectories.size(); i += 2) {
        Trajectory& t = data.trajectories[i];
        t.features.conservativeResize(12, Eigen::NoChange);
        t.increments.conservativeResize(12, Eigen::NoChange);
    }
    for (bool recurrent : {false, true}) {
        ToyModel model(recurrent);
        const TrainingResult r = trainModel(model, data, quickTraining());
        INFO((recurrent ? "recurrent" : "feedforward") << ": initial " << r.initialValidationLoss << ", best "
                                                       << r.bestValidationLoss);
        CHECK(r.bestValidationLoss < (recurrent ? 0.02 : 0.5) * r.initialValidationLoss);
    }
}

TEST_CASE("early stopping stops within patience of the best epoch and restores its parameters", "[training]")
{
    // Noise targets and few rows: the validation loss bottoms out and then rises as the model overfits.
    const TrainingData data = syntheticData(14, 6, 21, false, /*learnable=*/false);
    TrainingSettings settings;
    settings.learningRate = 0.03;
    settings.batchTrajectories = 2;
    settings.maxEpochs = 400;
    settings.patience = 8;
    ToyModel model(false);
    std::map<int, Eigen::VectorXd> parametersAt;
    const TrainingResult r =
        trainModel(model, data, settings, [&](const EpochReport& e) { parametersAt[e.epoch] = model.parameters(); });
    INFO("best epoch " << r.bestEpoch << " of " << r.epochs);
    REQUIRE(r.epochs < settings.maxEpochs);
    CHECK(r.epochs - r.bestEpoch == settings.patience);
    REQUIRE(r.bestEpoch >= 1);
    const auto& h = r.validationHistory;
    CHECK(r.bestEpoch == 1 + std::min_element(h.begin(), h.end()) - h.begin());
    CHECK(r.bestValidationLoss == h[static_cast<std::size_t>(r.bestEpoch - 1)]);
    CHECK(model.parameters() == parametersAt.at(r.bestEpoch));
    CHECK(model.parameters() != parametersAt.at(r.epochs));

    // The restored model really scores the best validation loss.
    const TrajectorySplit split = splitTrajectories(data.trajectories.size(), settings.validationShare, settings.seed);
    double sum = 0.0;
    Eigen::Index rows = 0;
    for (std::size_t i : split.validation) {
        const Eigen::MatrixXd y = model.forward(r.inputs.apply(data.trajectories[i].features));
        sum += (y - r.outputs.apply(data.trajectories[i].increments)).squaredNorm();
        rows += y.rows();
    }
    CHECK(sum / (2.0 * static_cast<double>(rows)) == Approx(r.bestValidationLoss).epsilon(1e-12));
}

TEST_CASE("training is deterministic: same seed, bit-identical parameters, another seed, others", "[training]")
{
    const TrainingData data = syntheticData(30, 15, 4, /*memory=*/true);
    TrainingSettings settings = quickTraining();
    settings.maxEpochs = 40;
    for (bool recurrent : {false, true}) {
        ToyModel a(recurrent), b(recurrent), c(recurrent);
        const TrainingResult ra = trainModel(a, data, settings);
        const TrainingResult rb = trainModel(b, data, settings);
        settings.seed = 2;
        const TrainingResult rc = trainModel(c, data, settings);
        settings.seed = 1;
        CHECK(a.parameters() == b.parameters());
        CHECK(ra.validationHistory == rb.validationHistory);
        CHECK(ra.trainingHistory == rb.trainingHistory);
        CHECK(a.parameters() != c.parameters());
        CHECK(ra.validationHistory != rc.validationHistory);
    }
}

TEST_CASE("bad training inputs are refused", "[training]")
{
    ToyModel model(false);
    CHECK_THROWS_AS(trainModel(model, syntheticData(1, 5, 1), {}), std::invalid_argument);
    TrainingData bad = syntheticData(5, 5, 1);
    bad.trajectories[2].increments.resize(5, 3);
    CHECK_THROWS_AS(trainModel(model, bad, {}), std::invalid_argument);
    TrainingSettings s;
    s.validationShare = 0.0;
    CHECK_THROWS_AS(trainModel(model, syntheticData(5, 5, 1), s), std::invalid_argument);
}

TEST_CASE("the teacher's data set: shapes, kinds, labels within the rate limits, independent of threads",
          "[training]")
{
    const PlayabilityMap& map = coarseMapA();
    const BowedStringSetup string;
    const TrainingData one = generateTrainingData(string, map, smallDataset(1));
    // Progress comes from worker threads (Catch's assertions are not thread-safe): collect, check after.
    std::mutex progressMutex;
    std::size_t progressCalls = 0, lastDone = 0, reportedTotal = 0;
    const TrainingData two = generateTrainingData(string, map, smallDataset(2), [&](std::size_t done, std::size_t total) {
        std::lock_guard lock(progressMutex);
        ++progressCalls;
        lastDone = std::max(lastDone, done);
        reportedTotal = total;
    });
    CHECK(identical(one, two));
    CHECK(progressCalls == 12);
    CHECK(lastDone == 12);
    CHECK(reportedTotal == 12);

    const DatasetSettings settings = smallDataset(1);
    CHECK(one.string == 'A');
    CHECK(one.seed == 1);
    CHECK(one.mapIdentity == mapIdentity(map));
    CHECK(one.mapIdentity.rfind("A+0/seconds/fnv1a64:", 0) == 0);
    REQUIRE(one.trajectories.size() == 12);
    CHECK(one.sampleCount() == 120);

    checkTeacherData(one, map, settings);

    // Exploration moves the executed commands, so other states are visited, but every label is still
    // the teacher's answer to the state actually recorded.
    DatasetSettings explored = smallDataset(2);
    explored.explorationNoise = 0.5;
    const TrainingData noisy = generateTrainingData(string, map, explored);
    checkTeacherData(noisy, map, explored);
    CHECK_FALSE(identical(one, noisy));
    CHECK(noisy.trajectories[0].features.row(0) == one.trajectories[0].features.row(0));  // same start
    CHECK(noisy.trajectories[0].features.row(2) != one.trajectories[0].features.row(2));

    // Another seed, other data.
    DatasetSettings other = smallDataset(2);
    other.seed = 2;
    CHECK_FALSE(identical(one, generateTrainingData(string, map, other)));
}

TEST_CASE("bad data-set settings and a map without Helmholtz cells are refused", "[training]")
{
    DatasetSettings s = smallDataset(1);
    s.trackingShare = 0.8;
    s.boundaryShare = 0.3;
    CHECK_THROWS_AS(generateTrainingData({}, coarseMapA(), s), std::invalid_argument);
    PlayabilityMap noBand = coarseMapA();
    for (MapCell& cell : noBand.cells)
        cell.regime = Regime::Raucous;
    CHECK_THROWS_AS(generateTrainingData({}, noBand, smallDataset(1)), std::invalid_argument);
}

TEST_CASE("the data-set cache is reused when it matches, regenerated when anything differs or it is damaged",
          "[training]")
{
    const auto dir = freshDirectory("dataset-cache");
    const BowedStringSetup string;
    const PlayabilityMap& map = coarseMapA();
    DatasetSettings settings = smallDataset(2);
    settings.trajectories = 6;
    settings.steps = 6;
    const auto file = datasetCachePath(dir, string);
    CHECK(file.filename() == "training-A+0.arcodata");
    std::string what;
    auto load = [&](const PlayabilityMap& m, const DatasetSettings& s) { return loadOrGenerate(dir, string, m, s, &what); };

    const TrainingData first = load(map, settings);
    CHECK(what == "no cache at " + file.string() + ": generated");
    REQUIRE(std::filesystem::exists(file));
    CHECK(identical(first, generateTrainingData(string, map, settings)));

    const TrainingData reused = load(map, settings);
    CHECK(what == "reused cache " + file.string());
    CHECK(identical(first, reused));

    // The thread count does not change the data, so it does not invalidate the cache.
    DatasetSettings oneThread = settings;
    oneThread.threads = 1;
    load(map, oneThread);
    CHECK(what == "reused cache " + file.string());

    DatasetSettings otherSeed = settings;
    otherSeed.seed = 5;
    const TrainingData seeded = load(map, otherSeed);
    CHECK(what == "cache " + file.string() + " is for another seed: regenerated");
    CHECK_FALSE(identical(first, seeded));
    CHECK(seeded.seed == 5);
    load(map, otherSeed);
    CHECK(what == "reused cache " + file.string());

    PlayabilityMap otherMap = map;
    for (MapCell& cell : otherMap.cells)
        if (cell.regime == Regime::Helmholtz) {
            cell.regime = Regime::Raucous;  // one cell fewer in the band
            break;
        }
    const TrainingData remapped = load(otherMap, otherSeed);
    CHECK(what == "cache " + file.string() + " is for another map: regenerated");
    CHECK(remapped.mapIdentity == mapIdentity(otherMap));
    CHECK(remapped.mapIdentity != mapIdentity(map));

    DatasetSettings longer = otherSeed;
    longer.steps = 7;
    load(otherMap, longer);
    CHECK(what == "cache " + file.string() + " was made with other settings (steps): regenerated");
    DatasetSettings stricter = longer;
    stricter.control.maxBowSpeedStep = 0.01;
    load(otherMap, stricter);
    CHECK(what == "cache " + file.string() + " was made with other settings (control.max_bow_speed_step): regenerated");

    // The instrument's fast contact solve gives other data than the paper's exact one.
    BowedStringSetup fastString = string;
    fastString.solver.method = ContactSolveMethod::Fast;
    loadOrGenerate(dir, fastString, otherMap, stricter, &what);
    CHECK(what == "cache " + file.string() + " is for another string setup (string.solver.method): regenerated");
    load(otherMap, stricter);
    CHECK(what == "cache " + file.string() + " is for another string setup (string.solver.method): regenerated");

    // Damage: truncated, then one payload byte flipped; both are caught and regenerated.
    const TrainingData good = load(otherMap, stricter);
    REQUIRE(what == "reused cache " + file.string());
    const auto size = std::filesystem::file_size(file);
    std::filesystem::resize_file(file, size - 100);
    const TrainingData fromTruncated = load(otherMap, stricter);
    CHECK(what.rfind("cache " + file.string() + " is corrupt (", 0) == 0);
    CHECK(what.find("truncated") != std::string::npos);
    CHECK(identical(good, fromTruncated));
    CHECK(std::filesystem::file_size(file) == size);
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(static_cast<std::streamoff>(size - 200));
        f.put('\x5a');
    }
    const TrainingData fromFlipped = load(otherMap, stricter);
    CHECK(what == "cache " + file.string() + " is corrupt (payload checksum mismatch): regenerated");
    CHECK(identical(good, fromFlipped));
    // Not our file at all.
    std::ofstream(file, std::ios::trunc) << "hello\n";
    load(otherMap, stricter);
    CHECK(what.rfind("cache " + file.string() + " is corrupt (", 0) == 0);
    load(otherMap, stricter);
    CHECK(what == "reused cache " + file.string());

    // Writes go through a temporary file that is renamed: nothing else is left behind.
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir))
        ++files;
    CHECK(files == 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("the real MLP and GRU learn a learnable target through the trainer", "[training]")
{
    for (Architecture a : {Architecture::Mlp, Architecture::Gru}) {
        INFO(architectureId(a));
        // The GRU also has to learn the target's memory; the MLP cannot, so it gets none.
        const TrainingData data = syntheticData(60, 30, 17, /*memory=*/isRecurrent(a));
        std::unique_ptr<SequenceModel> model = makeModel(a);
        REQUIRE(model);
        TrainingSettings settings;
        settings.learningRate = 3e-3;
        settings.maxEpochs = 60;
        const TrainingResult r = trainModel(*model, data, settings);
        INFO("initial " << r.initialValidationLoss << ", best " << r.bestValidationLoss << " at epoch " << r.bestEpoch);
        CHECK(r.bestValidationLoss < 0.2 * r.initialValidationLoss);
        CHECK(r.bestEpoch > 0);
        CHECK(model->parameters().allFinite());
        // The trained model drives inference the same way: step() over a trajectory reproduces forward().
        const Eigen::MatrixXd x = r.inputs.apply(data.trajectories[0].features);
        const Eigen::MatrixXd y = model->forward(x);
        model->resetState();
        for (Eigen::Index t = 0; t < x.rows(); ++t) {
            const Eigen::RowVectorXd row = x.row(t);
            double out[2];
            model->step(row.data(), out);
            CHECK(out[0] == Approx(y(t, 0)).margin(1e-9));
            CHECK(out[1] == Approx(y(t, 1)).margin(1e-9));
        }
    }
}

// Not part of the suite (hidden, own tag): the full 500 x 30 data set on A from the shipped seconds
// map, and one fit of each architecture on it, timed. Run: arco_tests "[training-benchmark]".
TEST_CASE("benchmark: 500 x 30 data set on A and one fit per architecture", "[.][training-benchmark]")
{
    const auto mapFile = std::filesystem::path(__FILE__).parent_path().parent_path() / "Resources/maps/A-seconds.csv";
    const PlayabilityMap map = loadMap(mapFile);
    DatasetSettings settings;
    for (unsigned threads : {1u, 0u}) {
        settings.threads = threads;
        const auto start = std::chrono::steady_clock::now();
        const TrainingData data = generateTrainingData(BowedStringSetup{}, map, settings);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        WARN("data set 500 x 30 on A, " << (threads ? std::to_string(threads) : std::string("all")) << " thread(s): "
                                        << seconds << " s, " << data.sampleCount() << " samples");
    }
    settings.threads = 0;
    const TrainingData data = generateTrainingData(BowedStringSetup{}, map, settings);
    for (Architecture a : kArchitectures) {
        std::unique_ptr<SequenceModel> model = makeModel(a);
        const TrainingResult r = trainModel(*model, data, TrainingSettings{});
        WARN(architectureId(a) << ": " << r.seconds << " s, " << r.epochs << " epochs (best " << r.bestEpoch
                               << "), validation " << r.initialValidationLoss << " -> " << r.bestValidationLoss
                               << ", training " << r.trainingLoss << ", " << r.seconds / r.epochs * 1e3 << " ms/epoch");
    }
}
