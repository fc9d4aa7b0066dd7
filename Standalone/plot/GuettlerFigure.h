#pragma once
// The Guettler-diagram figure: one panel per string, contact force across and acceleration up,
// each cell coloured by the number of slips before regular triggering, with the median a / F_N of
// the establishing cells dashed. The palette's luminance falls monotonically from the clean attack
// to the attack that never establishes, so the figure keeps its order in grey scale.

#include <string>
#include <vector>

#include "experiments/GuettlerDiagram.h"
#include "plot/Axes.h"
#include "plot/Canvas.h"

namespace arco::cli {

// The outcome classes, best first: 0 (clean), 1, 2, 3, 4-5, 6-9, 10 or more slips before, never.
inline constexpr int kGuettlerClasses = 8;
int guettlerClass(const AttackTransient& cell);
Rgb guettlerClassColour(int outcomeClass);  // clamped to [0, kGuettlerClasses)
std::string guettlerClassName(int outcomeClass, double periods);
// Relative luminance (sRGB, Rec. 709 weights on linear light), in [0, 1].
double relativeLuminance(Rgb colour);

struct GuettlerFigureLayout {
    int width = 0, height = 0;
    std::vector<PlotArea> panels;  // one per diagram, in order: x contact force (N), y acceleration (m/s^2)
    PixelRect legend;
};

// Throws std::invalid_argument for no diagrams, or a diagram whose cells do not fill its grid.
// The figure is at least as wide as its title.
GuettlerFigureLayout guettlerFigureLayout(const std::vector<GuettlerDiagram>& diagrams, const std::string& title);
Canvas renderGuettlerFigure(const std::vector<GuettlerDiagram>& diagrams, const std::string& title);

} // namespace arco::cli
