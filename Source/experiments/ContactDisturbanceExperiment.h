#pragma once
// Paper section "A Disturbance the Commands Cannot See": the friction characteristic is reduced at
// mid-stroke, which moves the playable band while s, F_frog and v_b stay as they were. Tables
// "contactdist" (the single feedforward fit on A, full against its string-state inputs frozen),
// "lookupcontact" (seeded fits minus the map lookup on A), "lookuparm" (the lookup's own score per
// string and friction) and "gcells" (G ordered by the lookup's score), plus the paper's readings
// of them: the four-string comparison at 0.40 and the regression of the controller's score on the
// tabulation's. Every episode starts inside the band (the start Table "contactdist" scores at
// 94.8% undisturbed); the protocol choices are in docs/robustness.md.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "control/PlayabilityMap.h"
#include "experiments/ResultRow.h"
#include "experiments/RobustnessShared.h"

namespace arco {

inline constexpr std::array<double, 4> kContactFrictions{1.00, 0.70, 0.55, 0.40};
// The lookup's own table adds two factors below the grid (Table "lookuparm"); so does G's "gcells".
inline constexpr std::array<double, 6> kExtendedFrictions{1.00, 0.70, 0.55, 0.40, 0.25, 0.10};

struct ContactSettings {
    int seeds = 20;                      // seeded fits per string and architecture (seeds 1..N)
    std::vector<Architecture> architectures{Architecture::Mlp, Architecture::Gru, Architecture::MinGru};
    std::string strings = "GDAE";        // strings with seeded fits (A is needed for Table "lookupcontact")
    double onsetPosition = 0.5;          // the reduction starts at the first step beginning at s >= this
    unsigned threads = 0;
};

// One stroke of the experiment.
struct ContactRun {
    int stringIndex = 2;                  // into kOpenStrings
    std::string controller;               // "lookup", or an architecture id
    bool shipped = false;                 // the single fit of Table "contactdist" (Resources/controllers)
    bool frozen = false;                  // string-state inputs frozen at their nominal values
    std::uint64_t seed = 0;               // of a seeded fit; 0 for the lookup
    double friction = 1.0;                // friction retained after the onset
    ContactEpisodeScore score;
};

// Runs every stroke: the lookup on each string at kExtendedFrictions; `shippedA` full and frozen at
// kContactFrictions; and every seeded fit (trained here on data[k] for kOpenStrings[k]) full at
// kContactFrictions (kExtendedFrictions on G), and frozen too on A. lookupMaps[k] are the
// lookup's maps. progress(done, total) after every job (a fit with its strokes, or one stroke).
std::vector<ContactRun> runContactExperiment(const std::array<TrainingData, 4>& data,
                                             const std::array<PlayabilityMap, 4>& lookupMaps,
                                             const TrainedNetwork& shippedA, const ContactSettings& settings,
                                             const std::function<void(int, int)>& progress = {});

// All the rows: contactdist.*, lookupcontact.*, lookuparm.*, gcells.*, contactboard.*, tabulation.*.
ResultTable contactRows(const std::vector<ContactRun>& runs, const ContactSettings& settings, const std::string& shippedWhat);

} // namespace arco
