#pragma once
// The paper's per-note transfer figure (Fig. "fingerbynote", lower panel) for one controller:
// percent of control steps in Helmholtz motion at each of the forty positions G3..G6, with the
// amplitude target as trained and referred to the training pitch, the gap between them shaded.
// Open strings are labelled darker on the axis; a hollow marker means at least one start was
// excluded because its stroke never reached the tip.

#include <string>
#include <vector>

#include "plot/Axes.h"
#include "plot/Canvas.h"

namespace arco::cli {

struct FingeringFigurePoint {
    std::string note;   // "C#4"
    char string = 'G';  // the string it is played on
    bool open = false;
    double asTrained = 0.0, referred = 0.0;  // percent; NaN when no start reached the tip
    int asTrainedExcluded = 0, referredExcluded = 0;
};

struct FingeringFigureInput {
    std::string title, subtitle;
    std::vector<FingeringFigurePoint> points;  // in axis order
};

struct FingeringFigureLayout {
    int width = 0, height = 0;
    PlotArea plot;  // x: position index, each spanning [k - 0.5, k + 0.5]; y: percent
};

FingeringFigureLayout fingeringFigureLayout(const FingeringFigureInput& input);
Canvas renderFingeringFigure(const FingeringFigureInput& input);

} // namespace arco::cli
