// The rows of the contact-disturbance experiment (ContactDisturbanceExperiment.h): paper beside
// measured for Tables "contactdist", "lookupcontact", "lookuparm" and "gcells", and one row per
// reading the paper takes from them, saying whether it holds here.

#include <algorithm>
#include <cmath>
#include <array>
#include <map>
#include <tuple>

#include "experiments/ContactDisturbanceExperiment.h"
#include "util/Format.h"

namespace arco {

namespace {

constexpr double kBar = 4.0;  // the paper's interpretability bar: closer than this is a tie

// Table "contactdist": [friction 1.00 .70 .55 .40][full, frozen][after onset, whole stroke].
constexpr double kPaperContactDist[4][2][2] = {
    {{100.0, 94.8}, {90.9, 70.7}}, {{100.0, 94.8}, {97.0, 74.1}}, {{100.0, 94.8}, {60.6, 53.4}}, {{80.6, 83.6}, {87.9, 69.0}}};
// Table "lookupcontact": [friction][mlp gru mingru][after onset, whole stroke].
constexpr double kPaperLookupContact[4][3][2] = {{{-4.6, -6.6}, {-1.1, 0.2}, {-2.0, -1.1}},
                                                 {{-4.1, -6.0}, {0.0, 0.9}, {0.0, 0.1}},
                                                 {{-41.0, -27.4}, {-7.0, -3.2}, {-17.5, -10.1}},
                                                 {{44.9, 22.5}, {20.1, 12.6}, {38.0, 22.5}}};
// Table "lookuparm": [G D A E][kExtendedFrictions].
constexpr double kPaperLookupArm[4][6] = {{100.0, 100.0, 59.6, 96.0, 94.0, 60.7},
                                          {58.8, 96.0, 90.6, 26.7, 77.4, 30.0},
                                          {100.0, 100.0, 98.9, 41.4, 94.0, 58.6},
                                          {100.0, 100.0, 98.4, 22.8, 96.6, 26.1}};
// Table "gcells": the controller column and the margin, in kExtendedFrictions order.
constexpr double kPaperGController[6] = {95.3, 98.5, 71.6, 82.2, 91.6, 67.2};

const char* windowId(bool onset) { return onset ? "onset" : "stroke"; }
double windowScore(const ContactEpisodeScore& s, bool onset) { return onset ? s.onsetHelmholtz : s.strokeHelmholtz; }
ResultValue number(double x) { return std::isfinite(x) ? ResultValue(x) : ResultValue(std::monostate{}); }
std::string percentId(double friction) { return std::to_string(static_cast<int>(std::lround(friction * 100.0))); }
char stringName(int s) { return kOpenStrings[static_cast<std::size_t>(s)].name; }

// '+' the network leads by more than the bar, '-' the lookup does, '=' a tie.
char verdict(double gap) { return !std::isfinite(gap) ? '?' : gap > kBar ? '+' : gap < -kBar ? '-' : '='; }

// The runs, indexed for the questions the rows ask.
class RunIndex {
public:
    explicit RunIndex(const std::vector<ContactRun>& runs)
    {
        for (const ContactRun& r : runs) {
            if (r.controller == "lookup")
                lookup_[{r.stringIndex, r.friction}] = &r;
            else if (r.shipped)
                shipped_[{r.frozen, r.friction}] = &r;
            else
                seeded_[{r.stringIndex, r.controller, r.frozen, r.friction}].push_back(&r);
        }
    }
    const ContactRun* lookup(int s, double f) const { return find(lookup_, std::make_pair(s, f)); }
    const ContactRun* shipped(bool frozen, double f) const { return find(shipped_, std::make_pair(frozen, f)); }
    double lookupScore(int s, double f, bool onset) const
    {
        const ContactRun* r = lookup(s, f);
        return r ? windowScore(r->score, onset) : NAN;
    }
    // Per seed, in seed order (the runs come in seed order).
    std::vector<double> seeded(int s, const std::string& arch, bool frozen, double f, bool onset) const
    {
        std::vector<double> out;
        const auto it = seeded_.find({s, arch, frozen, f});
        if (it != seeded_.end())
            for (const ContactRun* r : it->second)
                out.push_back(windowScore(r->score, onset));
        return out;
    }
    // Network minus lookup, per seed.
    std::vector<double> minusLookup(int s, const std::string& arch, double f, bool onset) const
    {
        std::vector<double> out = seeded(s, arch, false, f, onset);
        const double l = lookupScore(s, f, onset);
        for (double& x : out)
            x -= l;
        return std::isfinite(l) ? out : std::vector<double>{};
    }

private:
    template <class Map, class Key>
    static const ContactRun* find(const Map& m, const Key& k)
    {
        const auto it = m.find(k);
        return it == m.end() ? nullptr : it->second;
    }
    std::map<std::pair<int, double>, const ContactRun*> lookup_;
    std::map<std::pair<bool, double>, const ContactRun*> shipped_;
    std::map<std::tuple<int, std::string, bool, double>, std::vector<const ContactRun*>> seeded_;
};

std::string statsNote(const SeedStatistics& s)
{
    return formatText("mean of %d seeds, sd %.1f, %d positive, p = %.2g (t test against 0)", s.count, s.sd, s.positive, s.p);
}

double meanOrNaN(const std::vector<double>& x) { return x.empty() ? NAN : seedStatistics(x).mean; }

std::string holds(bool yes) { return yes ? "holds here" : "does not hold here"; }

void contactDistRows(const RunIndex& index, const std::string& shippedWhat, ResultTable& rows)
{
    int strokeLeads = 0, onsetLeads = 0, onsetTies = 0, onsetTrails = 0, cells = 0;
    for (std::size_t f = 0; f < kContactFrictions.size(); ++f) {
        const double friction = kContactFrictions[f];
        const ContactRun* full = index.shipped(false, friction);
        const ContactRun* frozen = index.shipped(true, friction);
        if (!full || !frozen)
            continue;
        ++cells;
        for (bool isFrozen : {false, true}) {
            const ContactEpisodeScore& s = (isFrozen ? frozen : full)->score;
            for (bool onset : {true, false}) {
                const double paper = kPaperContactDist[f][isFrozen][onset ? 0 : 1];
                const double measured = windowScore(s, onset);
                std::string note = shippedWhat + (isFrozen ? ", r/eta/Delta f/Delta A frozen at ideal Helmholtz" : "") +
                                   formatText("; band start on A, %d steps, friction x%.2f from step %d (%d steps after, mostly ",
                                              s.summary.steps, friction, s.onsetStep, s.onsetSteps) +
                                   std::string(regimeId(s.onsetRegime)) + ")";
                if (!s.summary.completed)
                    note += "; the stroke did not reach the tip";
                if (std::fabs(measured - paper) > kBar)
                    note += formatText("; misses the paper by %+.1f points", measured - paper);
                rows.push_back({"contactdist." + percentId(friction) + "." + (isFrozen ? "frozen." : "full.") + windowId(onset),
                                formatText("%% of steps in Helmholtz %s, friction reduced to %.0f%% at mid-stroke",
                                           onset ? "after the onset" : "over the whole stroke", friction * 100.0),
                                "%", paper, measured, note});
            }
        }
        const double strokeGap = full->score.strokeHelmholtz - frozen->score.strokeHelmholtz;
        const double onsetGap = full->score.onsetHelmholtz - frozen->score.onsetHelmholtz;
        strokeLeads += strokeGap > kBar;
        onsetLeads += onsetGap > kBar;
        onsetTies += std::fabs(onsetGap) <= kBar;
        onsetTrails += onsetGap < -kBar;
    }
    if (!cells)
        return;
    const std::string of = formatText("of %d friction levels, full minus frozen, 4-point bar; ", cells);
    rows.push_back({"contactdist.summary.stroke_full_leads", "levels where the full controller leads over the whole stroke",
                    "levels", 4.0, static_cast<double>(strokeLeads),
                    of + "the paper's reading (leads at every reduction) " + holds(strokeLeads == cells)});
    rows.push_back({"contactdist.summary.onset_full_leads", "levels where the full controller leads after the onset", "levels",
                    2.0, static_cast<double>(onsetLeads), of + formatText("ties %d, trails %d (paper: 2, 1, 1); ", onsetTies, onsetTrails) +
                                                              "the windows disagreeing " + holds(onsetLeads < strokeLeads)});
    rows.push_back({"contactdist.summary.onset_full_trails", "levels where the full controller trails after the onset",
                    "levels", 1.0, static_cast<double>(onsetTrails), of + "the paper's single trailing level (40%) " + holds(onsetTrails == 1)});
}

// Full minus frozen at twenty seeds on A: per seed the mean over the four friction levels.
void seededGapRows(const RunIndex& index, const ContactSettings& settings, ResultTable& rows)
{
    const int a = 2;
    int negative = 0, cells = 0;
    for (Architecture arch : settings.architectures) {
        const std::string id(architectureId(arch));
        for (bool onset : {true, false}) {
            std::vector<double> gap;
            for (std::size_t f = 0; f < kContactFrictions.size(); ++f) {
                const std::vector<double> full = index.seeded(a, id, false, kContactFrictions[f], onset);
                const std::vector<double> frozen = index.seeded(a, id, true, kContactFrictions[f], onset);
                if (full.size() != frozen.size())
                    continue;
                gap.resize(full.size(), 0.0);
                for (std::size_t k = 0; k < full.size(); ++k)
                    gap[k] += (full[k] - frozen[k]) / static_cast<double>(kContactFrictions.size());
            }
            if (gap.empty())
                continue;
            if (!onset)
                for (double g : gap) {
                    negative += g < 0.0;
                    ++cells;
                }
            const SeedStatistics s = seedStatistics(gap);
            ResultValue paper = std::monostate{};
            std::string paperNote = "the paper gives only p (0.16 after onset, 0.27 whole stroke) for the feedforward network";
            if (arch == Architecture::MinGru) {
                paper = onset ? 18.4 : 14.7;
                paperNote = onset ? "paper: 18.4 +- 24.6, p = 0.0034" : "paper: 14.7 +- 15.0, p = 0.0003";
            } else if (arch == Architecture::Gru) {
                paper = onset ? 3.8 : 18.5;
                paperNote = onset ? "paper: 3.8 +- 35.4, p = 0.64" : "paper: 18.5 +- 17.8, p = 0.0002";
            } else if (arch != Architecture::Mlp) {
                paperNote = "not in the paper";
            }
            rows.push_back({"contactdist.gap20." + id + "." + windowId(onset),
                            std::string("full minus frozen on A, ") + (onset ? "after the onset" : "whole stroke") +
                                ", per seed averaged over the four friction levels",
                            "points", paper, number(s.mean), statsNote(s) + "; " + paperNote});
        }
    }
    if (cells)
        rows.push_back({"contactdist.gap20.stroke_negative", "seeded fits whose whole-stroke gap is negative", "fits", 16.0,
                        static_cast<double>(negative),
                        formatText("of %d fits (paper: of 60); the gap is a mean and not a property of every fit ", cells) +
                            holds(negative > 0)});
}

void lookupContactRows(const RunIndex& index, const ContactSettings& settings, ResultTable& rows)
{
    const int a = 2;
    for (std::size_t f = 0; f < kContactFrictions.size(); ++f)
        for (Architecture arch : settings.architectures) {
            const int ai = arch == Architecture::Mlp ? 0 : arch == Architecture::Gru ? 1 : arch == Architecture::MinGru ? 2 : -1;
            for (bool onset : {true, false}) {
                const std::vector<double> gap = index.minusLookup(a, std::string(architectureId(arch)), kContactFrictions[f], onset);
                if (gap.empty())
                    continue;
                const SeedStatistics s = seedStatistics(gap);
                const double paper = ai >= 0 ? kPaperLookupContact[f][ai][onset ? 0 : 1] : NAN;
                std::string note = statsNote(s) + formatText("; lookup %.1f", index.lookupScore(a, kContactFrictions[f], onset));
                note += verdict(s.mean) == '=' ? "; a tie (inside the bar)" : verdict(s.mean) == '+' ? "; the network leads" : "; the lookup leads";
                if (ai >= 0 && verdict(s.mean) != verdict(paper))
                    note += std::string("; the paper reads ") + (verdict(paper) == '=' ? "a tie" : verdict(paper) == '+' ? "a network lead" : "a lookup lead");
                rows.push_back({"lookupcontact." + twoDecimals(kContactFrictions[f]) + "." + std::string(architectureId(arch)) + "." + windowId(onset),
                                std::string("network minus lookup on A, ") + (onset ? "after the onset" : "whole stroke"), "points",
                                number(paper), number(s.mean), note});
            }
        }
    // The shape down the friction column: '-' lookup leads, '=' tie, '+' network leads, per level.
    for (Architecture arch : settings.architectures) {
        const int ai = arch == Architecture::Mlp ? 0 : arch == Architecture::Gru ? 1 : arch == Architecture::MinGru ? 2 : -1;
        for (bool onset : {true, false}) {
            std::string measured, paper;
            for (std::size_t f = 0; f < kContactFrictions.size(); ++f) {
                measured += verdict(meanOrNaN(index.minusLookup(a, std::string(architectureId(arch)), kContactFrictions[f], onset)));
                if (ai >= 0)
                    paper += verdict(kPaperLookupContact[f][ai][onset ? 0 : 1]);
            }
            if (measured.find('?') != std::string::npos)
                continue;
            rows.push_back({"lookupcontact.pattern." + std::string(architectureId(arch)) + "." + windowId(onset),
                            "network against lookup at friction 1.00/0.70/0.55/0.40 (+ network leads, - lookup leads, = tie)", "",
                            ai >= 0 ? ResultValue(paper) : ResultValue(std::monostate{}), measured,
                            ai >= 0 ? "the paper's shape " + holds(measured == paper) : "not in the paper"});
        }
    }
}

void lookupArmRows(const RunIndex& index, ResultTable& rows)
{
    std::string collapse, localMin, monotone;
    bool any = false;
    for (int s = 0; s < 4; ++s) {
        double score[6];
        bool complete = true;
        for (std::size_t f = 0; f < kExtendedFrictions.size(); ++f) {
            const ContactRun* r = index.lookup(s, kExtendedFrictions[f]);
            score[f] = r ? r->score.onsetHelmholtz : NAN;
            complete = complete && r;
            if (!r)
                continue;
            const double paper = kPaperLookupArm[s][f];
            std::string note = formatText("map lookup, band start, %d steps, %d after the onset, mostly ", r->score.summary.steps,
                                          r->score.onsetSteps) + std::string(regimeId(r->score.onsetRegime));
            if (!r->score.summary.completed)
                note += "; the stroke did not reach the tip";
            if (std::fabs(score[f] - paper) > kBar)
                note += formatText("; misses the paper by %+.1f points", score[f] - paper);
            rows.push_back({std::string("lookuparm.") + stringName(s) + "." + twoDecimals(kExtendedFrictions[f]),
                            "the lookup's % of steps in Helmholtz after the onset", "%", paper, score[f], note});
        }
        if (!complete)
            continue;
        any = true;
        if (score[3] < 60.0)
            collapse += stringName(s);
        if (score[3] < score[2] && score[3] < score[4])
            localMin += stringName(s);
        bool nonIncreasing = true;
        for (int f = 1; f < 6; ++f)
            nonIncreasing = nonIncreasing && score[f] <= score[f - 1];
        if (nonIncreasing)
            monotone += stringName(s);
    }
    if (!any)
        return;
    rows.push_back({"lookuparm.summary.collapse_0.40", "strings on which the lookup collapses (below 60%) at friction 0.40", "",
                    std::string("DAE"), collapse.empty() ? std::string("none") : collapse,
                    "the paper's reading (D, A and E but not G) " + holds(collapse == "DAE")});
    rows.push_back({"lookuparm.summary.local_min_0.40", "strings on which 0.40 is a local minimum of the lookup's score", "",
                    std::string("DAE"), localMin.empty() ? std::string("none") : localMin, holds(localMin == "DAE")});
    rows.push_back({"lookuparm.summary.monotone", "strings on which the lookup's score falls monotonically with friction", "",
                    std::string("none"), monotone.empty() ? std::string("none") : monotone,
                    "the paper: not monotone on any string; " + holds(monotone.empty())});
}

void gCellRows(const RunIndex& index, ResultTable& rows)
{
    const int g = 0;
    struct Cell {
        std::size_t f;
        double tabulation, controller;
        SeedStatistics margin;
    };
    std::vector<Cell> cells;
    for (std::size_t f = 0; f < kExtendedFrictions.size(); ++f) {
        const std::vector<double> margin = index.minusLookup(g, "gru", kExtendedFrictions[f], true);
        if (margin.empty())
            continue;
        cells.push_back({f, index.lookupScore(g, kExtendedFrictions[f], true),
                         meanOrNaN(index.seeded(g, "gru", false, kExtendedFrictions[f], true)), seedStatistics(margin)});
    }
    // As the table orders them: by the tabulation's score.
    std::stable_sort(cells.begin(), cells.end(), [](const Cell& x, const Cell& y) { return x.tabulation < y.tabulation; });
    std::string overtakes, fails;
    for (const Cell& c : cells) {
        const std::string key = "gcells." + twoDecimals(kExtendedFrictions[c.f]) + ".";
        const double pt = kPaperLookupArm[g][c.f], pc = kPaperGController[c.f];
        rows.push_back({key + "tabulation", "G: the lookup's % Helmholtz after the onset", "%", pt, c.tabulation,
                        "the same stroke as lookuparm.G." + twoDecimals(kExtendedFrictions[c.f])});
        rows.push_back({key + "controller", "G: the GRU's % Helmholtz after the onset, mean over seeds", "%", pc, c.controller,
                        formatText("mean of %d seeded GRU fits", c.margin.count)});
        rows.push_back({key + "margin", "G: controller minus tabulation after the onset", "points", pc - pt, c.margin.mean,
                        statsNote(c.margin)});
        if (c.margin.mean > kBar)
            overtakes += (overtakes.empty() ? "" : ",") + twoDecimals(kExtendedFrictions[c.f]);
        if (c.tabulation < 90.0)
            fails += (fails.empty() ? "" : ",") + twoDecimals(kExtendedFrictions[c.f]);
    }
    if (cells.size() != kExtendedFrictions.size())
        return;
    rows.push_back({"gcells.summary.overtakes", "G: friction levels where the GRU leads the lookup by more than the bar", "",
                    std::string("0.55,0.10"), overtakes.empty() ? std::string("none") : overtakes,
                    "levels where the tabulation scores below 90: " + (fails.empty() ? std::string("none") : fails) +
                        " (paper: 0.55,0.10); the reading (it overtakes exactly where the tabulation fails) " +
                        holds(overtakes == fails)});
}

// The same comparison on every string (the paper's "board family"), at the two reductions it reads.
void boardRows(const RunIndex& index, const ContactSettings& settings, ResultTable& rows)
{
    std::string leads;
    int gLosses = 0, gCells = 0;
    double leadMin = INFINITY, leadMax = -INFINITY, lossMin = INFINITY, lossMax = -INFINITY;
    bool complete = settings.strings.size() == 4;
    for (int s = 0; s < 4; ++s) {
        bool allLead = true, anyCell = false;
        for (Architecture arch : settings.architectures) {
            const std::string id(architectureId(arch));
            for (double friction : {0.55, 0.40})
                for (bool onset : {true, false}) {
                    const std::vector<double> gap = index.minusLookup(s, id, friction, onset);
                    if (gap.empty())
                        continue;
                    anyCell = true;
                    const SeedStatistics st = seedStatistics(gap);
                    ResultValue paper = std::monostate{};
                    if (arch == Architecture::Gru && onset && friction == 0.55 && (s == 0 || s == 2))
                        paper = s == 0 ? 12.0 : -7.7;
                    rows.push_back({"contactboard." + std::string(1, stringName(s)) + "." + id + "." + twoDecimals(friction) + "." + windowId(onset),
                                    "network minus lookup, " + std::string(onset ? "after the onset" : "whole stroke"), "points", paper,
                                    number(st.mean), statsNote(st)});
                    if (friction != 0.40)
                        continue;
                    if (s == 0) {
                        ++gCells;
                        gLosses += st.mean < -kBar;
                        lossMin = std::min(lossMin, -st.mean);
                        lossMax = std::max(lossMax, -st.mean);
                    } else if (onset) {
                        allLead = allLead && st.mean > kBar;
                        leadMin = std::min(leadMin, st.mean);
                        leadMax = std::max(leadMax, st.mean);
                    }
                }
        }
        if (s != 0 && anyCell && allLead)
            leads += stringName(s);
        complete = complete && anyCell;
    }
    if (!complete)
        return;
    rows.push_back({"contactboard.summary.leads_0.40", "strings (of D, A, E) where the network leads the lookup after the onset at 0.40 on every architecture",
                    "", std::string("DAE"), leads.empty() ? std::string("none") : leads, holds(leads == "DAE")});
    rows.push_back({"contactboard.summary.lead_min_0.40", "smallest such lead on D, A, E after the onset", "points", 14.9, number(leadMin), ""});
    rows.push_back({"contactboard.summary.lead_max_0.40", "largest such lead on D, A, E after the onset", "points", 59.6, number(leadMax), ""});
    rows.push_back({"contactboard.summary.G_losses_0.40", "cells on G (architecture x window) where the lookup leads at 0.40", "cells",
                    6.0, static_cast<double>(gLosses),
                    formatText("of %d; G losing on every architecture and window ", gCells) + holds(gLosses == gCells) +
                        formatText("; losses from %.1f to %.1f points (paper: 8.6 to 14.1)", lossMin, lossMax)});
}

// Ordinary least squares of y on x: slope, its standard error, intercept.
struct LineFit {
    double slope = NAN, slopeError = NAN, intercept = NAN;
    int count = 0;
};

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y)
{
    LineFit f;
    f.count = static_cast<int>(x.size());
    if (f.count < 3)
        return f;
    double mx = 0.0, my = 0.0;
    for (int k = 0; k < f.count; ++k) {
        mx += x[static_cast<std::size_t>(k)] / f.count;
        my += y[static_cast<std::size_t>(k)] / f.count;
    }
    double sxx = 0.0, sxy = 0.0;
    for (int k = 0; k < f.count; ++k) {
        sxx += (x[static_cast<std::size_t>(k)] - mx) * (x[static_cast<std::size_t>(k)] - mx);
        sxy += (x[static_cast<std::size_t>(k)] - mx) * (y[static_cast<std::size_t>(k)] - my);
    }
    if (!(sxx > 0.0))
        return f;
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    double residual = 0.0;
    for (int k = 0; k < f.count; ++k) {
        const double e = y[static_cast<std::size_t>(k)] - f.intercept - f.slope * x[static_cast<std::size_t>(k)];
        residual += e * e;
    }
    f.slopeError = std::sqrt(residual / (f.count - 2) / sxx);
    return f;
}

// The regression of the controller's score on the tabulation's (cells: string x the four friction
// levels x architecture, after the onset, the controller's score a mean over seeds).
void tabulationRows(const RunIndex& index, const ContactSettings& settings, ResultTable& rows)
{
    std::vector<double> x, y, xFree, yFree;
    std::array<std::vector<double>, 4> xs, ys;
    double lowX = 0, lowY = 0, highX = 0, highY = 0;
    int low = 0, high = 0;
    for (int s = 0; s < 4; ++s)
        for (double friction : kContactFrictions)
            for (Architecture arch : settings.architectures) {
                const double ctrl = meanOrNaN(index.seeded(s, std::string(architectureId(arch)), false, friction, true));
                const double tab = index.lookupScore(s, friction, true);
                if (!std::isfinite(ctrl) || !std::isfinite(tab))
                    continue;
                x.push_back(tab);
                y.push_back(ctrl);
                xs[static_cast<std::size_t>(s)].push_back(tab);
                ys[static_cast<std::size_t>(s)].push_back(ctrl);
                if (tab < 100.0) {
                    xFree.push_back(tab);
                    yFree.push_back(ctrl);
                }
                if (tab < 60.0) {
                    ++low;
                    lowX += tab;
                    lowY += ctrl;
                } else if (tab >= 90.0) {
                    ++high;
                    highX += tab;
                    highY += ctrl;
                }
            }
    const LineFit all = fitLine(x, y), free = fitLine(xFree, yFree);
    if (!std::isfinite(all.slope))
        return;
    const std::string cells = formatText("%d cells (string x friction 1.00-0.40 x architecture, after the onset)", all.count);
    rows.push_back({"tabulation.slope", "slope of the controller's score on the tabulation's", "", 0.319, all.slope,
                    cells + formatText(", standard error %.3f (paper 0.065); %.1f standard errors below one; slope below one ",
                                       all.slopeError, (1.0 - all.slope) / all.slopeError) + holds(all.slope + 2.0 * all.slopeError < 1.0)});
    rows.push_back({"tabulation.crossing", "tabulation score where the fitted line crosses y = x", "%", 88.0,
                    number(all.intercept / (1.0 - all.slope)), "the overtaking threshold, estimated"});
    rows.push_back({"tabulation.slope_unsaturated", "the slope without the cells where the tabulation scores 100", "", 0.224,
                    number(free.slope), formatText("%d cells left of %d (paper: 18 excluded), standard error %.3f (paper 0.093)",
                                                   free.count, all.count, free.slopeError)});
    rows.push_back({"tabulation.low.tabulation", "mean tabulation score over cells where it scores below 60", "%", 41.9,
                    number(low ? lowX / low : NAN), formatText("%d cells (paper 15)", low)});
    rows.push_back({"tabulation.low.controller", "mean controller score over those cells", "%", 74.4,
                    number(low ? lowY / low : NAN), formatText("%d cells", low)});
    rows.push_back({"tabulation.high.tabulation", "mean tabulation score over cells where it scores 90 or more", "%", 98.2,
                    number(high ? highX / high : NAN), formatText("%d cells (paper 33)", high)});
    rows.push_back({"tabulation.high.controller", "mean controller score over those cells", "%", 90.9,
                    number(high ? highY / high : NAN), formatText("%d cells", high)});
    for (int s = 0; s < 4; ++s) {
        const LineFit f = fitLine(xs[static_cast<std::size_t>(s)], ys[static_cast<std::size_t>(s)]);
        if (!std::isfinite(f.slope))
            continue;
        rows.push_back({std::string("tabulation.slope.") + stringName(s), "the slope on one string", "",
                        s == 0 ? ResultValue(0.627) : s == 1 ? ResultValue(0.180) : ResultValue(std::monostate{}), f.slope,
                        formatText("%d cells, standard error %.3f; below one ", f.count, f.slopeError) +
                            holds(f.slope + 2.0 * f.slopeError < 1.0)});
    }
}

} // namespace

ResultTable contactRows(const std::vector<ContactRun>& runs, const ContactSettings& settings, const std::string& shippedWhat)
{
    const RunIndex index(runs);
    ResultTable rows;
    contactDistRows(index, shippedWhat, rows);
    seededGapRows(index, settings, rows);
    lookupContactRows(index, settings, rows);
    lookupArmRows(index, rows);
    gCellRows(index, rows);
    boardRows(index, settings, rows);
    tabulationRows(index, settings, rows);
    return rows;
}

} // namespace arco
