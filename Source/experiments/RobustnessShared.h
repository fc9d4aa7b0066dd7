#pragma once
// What the two robustness experiments (paper section "Robustness and Scope": Tables "alpha",
// "contactdist", "lookupcontact", "lookuparm", "gcells") share: a trained network held as data so
// that every parallel job builds its own controller, the mid-stroke contact disturbance and its two
// scoring windows, the nominal values of the frozen-inputs ablation, and per-seed statistics.
// The protocol choices are in docs/robustness.md.

#include "experiments/Distributions.h"
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "control/Episode.h"
#include "learning/Architecture.h"
#include "learning/NeuralController.h"
#include "learning/TrainingData.h"

namespace arco {

// A recurrent controller carries state, so one instance cannot serve two threads; the weights are
// kept here and each job asks for a fresh controller.
struct TrainedNetwork {
    Architecture architecture = Architecture::Mlp;
    int stringIndex = 2;          // into kOpenStrings
    std::uint64_t seed = 0;
    Eigen::VectorXd parameters;
    ModelScaling scaling;
    std::string origin;           // where it came from, for the notes ("shipped", "trained")
    double selectionScore = 0.0;  // board score (mean % Helmholtz over the four starts) when selected by it
    std::array<EpisodeSummary, 4> selectionEpisodes{};  // its four starts at the nominal alpha_tip, when selected

    std::unique_ptr<NeuralController> controller() const;
};

// Trains `architecture` with the project's trainer and default settings but for the seed.
TrainedNetwork trainNetwork(const TrainingData& data, Architecture architecture, int stringIndex, std::uint64_t seed);

// The friction characteristic is multiplied by `frictionScale` from the first control step that
// begins at s >= onsetPosition to the end of the stroke (rosin depleting, the contact heating).
struct ContactDisturbance {
    double frictionScale = 1.0;
    double onsetPosition = 0.5;
};

// One stroke under a contact disturbance, scored over both of the paper's windows.
struct ContactEpisodeScore {
    EpisodeSummary summary;        // the whole stroke
    int onsetStep = -1;            // first step played under the reduced friction; -1: never reached
    int onsetSteps = 0;            // steps from the onset on
    double onsetHelmholtz = 0.0;   // % of those steps in Helmholtz (0 when none)
    double strokeHelmholtz = 0.0;  // % of all steps in Helmholtz
    Regime onsetRegime = Regime::Helmholtz;  // the commonest regime from the onset on (what the string does instead)
};

// Throws std::invalid_argument for the disturbance start (its bow-speed override is another protocol).
ContactEpisodeScore runContactEpisode(const BowedStringSetup& setup, BowController& controller, EpisodeStart start,
                                      const ContactDisturbance& disturbance, const ControlSettings& control = {});


// Mean, sample standard deviation, count of positive values, and the two-sided p of a one-sample
// t test against zero (NaN below two values or with no spread).
struct SeedStatistics {
    int count = 0;
    int positive = 0;
    double mean = 0.0;
    double sd = 0.0;
    double p = 0.0;
};
SeedStatistics seedStatistics(const std::vector<double>& values);

// "0.50": the row-id form of a friction factor or alpha_tip.
std::string twoDecimals(double x);

} // namespace arco
