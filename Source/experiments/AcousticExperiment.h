#pragma once
// The paper's "Acoustic Assessment" as reproduction rows: Table "regimes" (one fixed-command stroke
// from the interior of each regime of the A map, and a point below the map where the bow never
// grips), Table "cpp" (six conditions on A driven by one network), and the Spearman correlation of
// cepstral peak prominence and of harmonicity with the mechanical Helmholtz percentage over the 72
// renderings: 4 strings x (4 networks x 4 network conditions + lookup + no control).

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "control/PlayabilityMap.h"
#include "diagnostics/AcousticFrames.h"
#include "experiments/AcousticControllers.h"
#include "experiments/AcousticRenderings.h"
#include "experiments/ResultRow.h"

namespace arco {

// One stroke of Table "regimes": where on the A map it was taken.
struct RegimeStroke {
    std::string id;                 // helmholtz, multiple, raucous, subharmonic, sticking, nogrip
    Regime mapRegime = Regime::Helmholtz;  // the map's label of the cell (nogrip: none, Slipping)
    int forceIndex = -1, speedIndex = -1;  // the cell; -1 for nogrip (below the map)
    double contactForce = 0.0;      // N
    double bowSpeed = 0.0;          // m/s
    int interior = 0;               // cells to the nearest cell of another regime (Chebyshev)
    bool atPaperForce = true;       // the cell lies in the map column of the paper's F_N
};

// For each regime of the table: the cell of that regime in the map column nearest the paper's F_N
// that lies deepest inside its region (largest Chebyshev distance to a cell of another regime;
// on a tie, most cells of its regime in the 5 x 5 block around it; then the lowest speed). A column without the regime falls back to the deepest cell of the whole
// map. The never-gripping point is the paper's 0.01 N at the reference bow speed, 0.30 m/s.
std::vector<RegimeStroke> chooseRegimeStrokes(const PlayabilityMap& mapA);

struct NetworkSet {
    std::string id;           // mlp, gru, mingru, ssm
    ControllerRecipe recipe;
};

struct AcousticSetup {
    std::array<PlayabilityMap, 4> maps;                // the lookup's seconds maps, kOpenStrings order
    std::array<std::vector<NetworkSet>, 4> networks;   // the controllers per string
    std::string tableNetwork = "mlp";                  // which network's conditions Table "cpp" shows
    unsigned threads = 0;
    FrameImages images;                                 // for the figure: kept for Table "cpp" only
};

// One scored recording.
struct AcousticRendering {
    char string = 'A';
    std::string controller;     // network id, "lookup" or "hold"; regime strokes: "fixed"
    std::string condition;      // acousticConditionId, or "regime.<id>"
    double seconds = 0.0;
    double disturbanceSeconds = -1.0;  // the contact disturbance's onset; < 0 without one
    EpisodeSummary episode;     // regime strokes: steps 0, helmholtzPercent NaN
    StickSlipMetrics metrics;   // regime strokes: the whole recording; episodes: unset
    AcousticSummary acoustic;
    AcousticSummary steady;     // frames starting 0.5 s or more after the onset
    // Regime strokes only: the mean CPP with the log spectrum floored at -80 and -160 dB instead of
    // -100 dB (CppSettings::magnitudeFloor), the protocol detail the values depend on most.
    double cppFloor80 = 0.0, cppFloor160 = 0.0;
};

struct AcousticOutcome {
    ResultTable rows;
    std::vector<RegimeStroke> regimeStrokes;
    std::vector<AcousticRendering> regimes;      // Table "regimes" order
    std::vector<AcousticRendering> renderings;   // the 72
    std::vector<AcousticAnalysis> tablePanels;   // Table "cpp" order (kAcousticConditions), with images
};

// progress(done, total) after every rendering (78 of them).
AcousticOutcome runAcousticAssessment(const AcousticSetup& setup,
                                      const std::function<void(int, int)>& progress = {});

} // namespace arco
