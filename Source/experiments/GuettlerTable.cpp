#include "experiments/GuettlerTable.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "util/Format.h"

namespace arco {

namespace {

// The paper's clean fractions at beta = 1/10 ("2.1% on G, 4.0% on D, 4.4% on A and 2.4% on E") as
// counts of the 825 cells: the only integers that round to those percentages (17, 33, 36, 20; on
// A the paper also states 36 directly).
std::optional<double> paperCleanAtBeta10(char string, double& percent)
{
    switch (string) {
    case 'G': percent = 2.1; return 17.0;
    case 'D': percent = 4.0; return 33.0;
    case 'A': percent = 4.4; return 36.0;
    case 'E': percent = 2.4; return 20.0;
    default: return std::nullopt;
    }
}

ResultValue value(double v) { return std::isnan(v) ? ResultValue{} : ResultValue{v}; }

std::string protocolNote(const GuettlerDiagram& d)
{
    const GuettlerSettings& s = d.settings;
    return formatText("%dx%d grid, a %g-%g m/s^2, F_N %g-%g N, %g periods, N_x %d, slip threshold %g v_b, "
                      "%d regular periods with stick > %g",
                      s.grid.accelerations, s.grid.forces, s.grid.accelerationMin, s.grid.accelerationMax,
                      s.grid.forceMin, s.grid.forceMax, s.periods, s.gridPoints, s.criteria.stickThresholdRatio,
                      s.criteria.regularPeriods, s.criteria.minimumStick) +
           (std::isfinite(s.maxSpeed) ? formatText(", v_b capped at %g m/s", s.maxSpeed) : std::string(", v_b = a t uncapped"));
}

// The same dimensionless attack on another string (docs/scaling.md, instrument/AttackMapping.h):
// force scales with Z and time with 1/f0, so a / F_N scales with f0 / Z.
double ratioScaleFromA(const OpenString& s)
{
    const OpenString& a = kOpenStrings[2];
    return (s.f0 / s.impedance) / (a.f0 / a.impedance);
}

std::string scalingNote(const GuettlerDiagram& d, double measuredOnA)
{
    if (d.string.name == 'A')
        return "";
    const double scale = ratioScaleFromA(d.string);
    std::string note = formatText("; A's paper 17.0 scaled by f0/Z predicts %.3g", 17.0 * scale);
    if (std::isfinite(measuredOnA))
        note += formatText(", A's measured %.4g scaled predicts %.3g", measuredOnA, measuredOnA * scale);
    return note;
}

void addBeta10Rows(const GuettlerDiagram& d, double cleanRatioOnA, ResultTable& rows)
{
    const GuettlerSummary m = summarizeGuettler(d);
    const bool onA = d.string.name == 'A';
    const std::string key = std::string("guettler.") + d.string.name + ".beta10.";
    const std::string where = protocolNote(d);
    rows.push_back({key + "established", "attacks that reach regular triggering at the nominal period, beta 1/10", "",
                    onA ? ResultValue{224.0} : ResultValue{}, static_cast<double>(m.established),
                    formatText("of %d cells; worst establishing attack %d slips before; regular triggering must start by "
                               "period %g to fit its %d regular intervals in the window; ",
                               m.cells, m.worstSlips, d.settings.periods - d.settings.criteria.regularPeriods,
                               d.settings.criteria.regularPeriods) +
                        where});
    double percent = 0.0;
    const std::optional<double> paperClean = paperCleanAtBeta10(d.string.name, percent);
    rows.push_back({key + "clean", "clean attacks (no slip before regular triggering), beta 1/10", "",
                    paperClean ? ResultValue{*paperClean} : ResultValue{}, static_cast<double>(m.clean),
                    formatText("%.1f%% of %d (paper %.1f%%); %d more after one slip (paper on A: 102)",
                               100.0 * m.clean / m.cells, m.cells, percent, m.oneSlip)});
    rows.push_back({key + "ratio", "median a / F_N over establishing attacks, beta 1/10", "m/s^2/N",
                    onA ? ResultValue{12.7} : ResultValue{}, value(m.medianRatio),
                    "median of an even count: mean of the middle two; over the grid's cells, which clip the band; "
                    "depends on the regular-period count and the window (docs/guettler.md)"});
    rows.push_back({key + "ratio_clean", "median a / F_N over clean attacks, beta 1/10", "m/s^2/N",
                    onA ? ResultValue{17.0} : ResultValue{}, value(m.medianRatioClean),
                    (m.clean == 0 ? std::string("no clean attack measured") : formatText("over %d clean attacks", m.clean)) +
                        scalingNote(d, cleanRatioOnA)});
}

void addBeta20Rows(const GuettlerDiagram& d, ResultTable& rows)
{
    const GuettlerSummary m = summarizeGuettler(d);
    const std::string key = std::string("guettler.") + d.string.name + ".beta20.";
    rows.push_back({key + "clean", "clean attacks (no slip before regular triggering), beta 1/20", "", 0.0,
                    static_cast<double>(m.clean),
                    formatText("%d of %d establish, fewest slips before regular triggering %d (paper: two), median "
                               "a/F_N %.3g (m/s^2)/N; ",
                               m.established, m.cells, m.fewestSlips, m.medianRatio) +
                        protocolNote(d)});
}

} // namespace

const char* guettlerBetaTag(double beta)
{
    if (beta == 0.1)
        return "beta10";
    if (beta == 0.05)
        return "beta20";
    return "";
}

ResultTable guettlerRows(const std::vector<GuettlerDiagram>& diagrams)
{
    // The A string's clean ratio, when A was swept, for the other strings' scaling notes.
    double cleanRatioOnA = std::numeric_limits<double>::quiet_NaN();
    for (const GuettlerDiagram& d : diagrams)
        if (d.beta == 0.1 && d.string.name == 'A')
            cleanRatioOnA = summarizeGuettler(d).medianRatioClean;
    ResultTable rows;
    for (const double beta : kGuettlerBetas) {
        for (const GuettlerDiagram& d : diagrams) {
            if (d.beta != beta)
                continue;
            if (beta == 0.1)
                addBeta10Rows(d, cleanRatioOnA, rows);
            else
                addBeta20Rows(d, rows);
        }
    }
    return rows;
}

} // namespace arco
