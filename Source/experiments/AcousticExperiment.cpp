#include "experiments/AcousticExperiment.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/MapLookupController.h"
#include "experiments/RankCorrelation.h"
#include "simulation/Parallel.h"
#include "util/Format.h"

namespace arco {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kStringA = 2;          // kOpenStrings index
constexpr double kSteadyFrom = 0.5;  // s: the "steady" summary leaves the first half second out
// The never-gripping stroke's bow speed: the paper's reference speed. At 0.25 m/s the same 0.01 N
// grips now and then (stick fraction 0.07), and its CPP triples (docs/acoustics.md).
constexpr double kNoGripSpeed = 0.30;

// Paper Table "regimes".
struct RegimePaper {
    const char* id;
    Regime regime;
    double force, eta, cpp, harmonicity;
};
constexpr RegimePaper kRegimePaper[] = {
    {"helmholtz", Regime::Helmholtz, 0.91, 0.891, 1.49, 0.996},
    {"multiple", Regime::MultipleSlipping, 1.41, 0.882, 0.07, 0.245},
    {"raucous", Regime::Raucous, 3.75, 0.931, 0.09, 0.175},
    {"subharmonic", Regime::Subharmonic, 1.78, 0.970, 0.08, 0.047},
    {"sticking", Regime::Sticking, 2.77, 0.989, 0.06, 0.009},
    {"nogrip", Regime::Slipping, 0.01, 0.000, 0.18, 1.000},
};

// Paper Table "cpp", in kAcousticConditions order.
struct ConditionPaper {
    double cpp, sd, harmonicity, helmholtz;
};
constexpr ConditionPaper kConditionPaper[] = {
    {1.460, 0.337, 0.988, 95.0}, {1.414, 0.378, 0.981, 94.8}, {1.050, 0.484, 0.962, 83.6},
    {0.959, 0.486, 0.946, 80.3}, {0.751, 0.524, 0.940, 70.7}, {0.750, 0.454, 0.936, 69.0},
};

constexpr double kPaperSpearmanCpp = 0.803, kPaperSpearmanCppP = 2e-17, kPaperSpearmanHarmonicity = 0.324;
constexpr double kPaperF0 = 432.4;  // Hz, the A string sounding under bow force (figure "cepstrogram")

ResultValue value(double x) { return std::isfinite(x) ? ResultValue(x) : ResultValue(std::monostate{}); }

// Chebyshev distance from (i, j) to the nearest cell of another regime; the grid's edge is not a
// boundary (the map simply ends there).
int interiorDistance(const PlayabilityMap& map, int i, int j)
{
    const Regime own = map.at(i, j).regime;
    const int limit = std::max(map.grid.forces, map.grid.speeds);
    for (int d = 1; d < limit; ++d)
        for (int a = i - d; a <= i + d; ++a)
            for (int b = j - d; b <= j + d; ++b) {
                if (std::max(std::abs(a - i), std::abs(b - j)) != d)
                    continue;
                if (a < 0 || b < 0 || a >= map.grid.forces || b >= map.grid.speeds)
                    continue;
                if (map.at(a, b).regime != own)
                    return d;
            }
    return limit;
}

// Cells of the same regime in the 5 x 5 block around (i, j): which of equally deep cells sits in
// the thicker part of its region (a Helmholtz band one or two cells wide makes every cell depth 1).
int sameRegimeAround(const PlayabilityMap& map, int i, int j)
{
    int n = 0;
    for (int a = std::max(0, i - 2); a <= std::min(map.grid.forces - 1, i + 2); ++a)
        for (int b = std::max(0, j - 2); b <= std::min(map.grid.speeds - 1, j + 2); ++b)
            n += map.at(a, b).regime == map.at(i, j).regime;
    return n;
}

AcousticSummary steadySummary(const std::vector<AcousticFrame>& frames)
{
    std::vector<AcousticFrame> steady;
    for (const AcousticFrame& f : frames)
        if (f.time - 0.025 >= kSteadyFrom - 1e-12)
            steady.push_back(f);
    return summariseFrames(steady);
}

struct Job {
    enum class Kind { Regime, Episode } kind = Kind::Episode;
    int index = 0;                 // regime stroke, or string
    AcousticCondition condition = AcousticCondition::Lookup;
    int network = -1;              // into setup.networks[string]
    int panel = -1;                // Table "cpp" panel, or -1
};

AcousticRendering renderEpisodeJob(const AcousticSetup& setup, const Job& job, AcousticAnalysis* panel)
{
    const std::size_t k = static_cast<std::size_t>(job.index);
    BowedStringSetup string;
    string.geometry.string = kOpenStrings[k];
    AcousticRendering r;
    r.string = kOpenStrings[k].name;
    r.condition = std::string(acousticConditionId(job.condition));

    std::unique_ptr<BowController> owned;
    std::unique_ptr<NeuralController> network;
    BowController* controller = nullptr;
    if (job.condition == AcousticCondition::Lookup) {
        owned = std::make_unique<MapLookupController>(setup.maps[k]);
        controller = owned.get();
        r.controller = "lookup";
    } else if (job.condition == AcousticCondition::NoControl) {
        owned = std::make_unique<HoldController>();
        controller = owned.get();
        r.controller = "hold";
    } else {
        const NetworkSet& n = setup.networks[k][static_cast<std::size_t>(job.network)];
        network = n.recipe.make();
        r.controller = n.id;
        controller = network.get();
        if (job.condition == AcousticCondition::Frozen || job.condition == AcousticCondition::FrozenContact) {
            owned = std::make_unique<FrozenInputsController>(*network, FrozenInputsController::stringStateInputs(),
                                                             FrozenInputsController::nominalHelmholtz(string.geometry.beta));
            controller = owned.get();
        }
    }
    const ContactDisturbance disturbance = kAcousticContactDisturbance;
    const RenderedStroke stroke =
        renderBandStroke(string, *controller, contactDisturbed(job.condition) ? &disturbance : nullptr);
    r.seconds = static_cast<double>(stroke.bridgeForce.size()) / stroke.sampleRate;
    r.disturbanceSeconds = stroke.disturbanceSeconds;
    r.episode = stroke.episode.summary;
    AcousticAnalysis a = analyseAcoustics(stroke.bridgeForce, stroke.sampleRate, {},
                                          panel ? setup.images : FrameImages{});
    r.acoustic = a.summary;
    r.steady = steadySummary(a.frames);
    if (panel)
        *panel = std::move(a);
    return r;
}

AcousticRendering renderRegimeJob(const RegimeStroke& s)
{
    BowedStringSetup string;  // A
    const Trace trace = renderFixedCommands(string, s.contactForce, s.bowSpeed);
    AcousticRendering r;
    r.string = 'A';
    r.controller = "fixed";
    r.condition = "regime." + s.id;
    r.seconds = static_cast<double>(trace.size()) / trace.sampleRate;
    r.episode.helmholtzPercent = kNaN;
    r.metrics = analyseTrace(trace, string.geometry.string.f0, 1e-3);
    const AcousticAnalysis a = analyseAcoustics(trace.bridgeForce, trace.sampleRate);
    r.acoustic = a.summary;
    r.steady = steadySummary(a.frames);
    CppSettings floor;
    floor.magnitudeFloor = 1e-4;
    r.cppFloor80 = cepstralPeakProminence(trace.bridgeForce, trace.sampleRate, floor).mean;
    floor.magnitudeFloor = 1e-8;
    r.cppFloor160 = cepstralPeakProminence(trace.bridgeForce, trace.sampleRate, floor).mean;
    return r;
}

double medianF0(const std::vector<AcousticFrame>& frames)
{
    std::vector<double> f;
    for (const AcousticFrame& x : frames)
        if (std::isfinite(x.f0))
            f.push_back(x.f0);
    if (f.empty())
        return kNaN;
    std::nth_element(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(f.size() / 2), f.end());
    return f[f.size() / 2];
}

void regimeRows(const AcousticOutcome& o, ResultTable& rows)
{
    double helmholtz = kNaN, lowestRatio = kNaN, highestRatio = kNaN;
    for (std::size_t i = 0; i < o.regimes.size(); ++i) {
        const RegimePaper& p = kRegimePaper[i];
        const RegimeStroke& s = o.regimeStrokes[i];
        const AcousticRendering& r = o.regimes[i];
        const std::string id = std::string("acoustics.regime.") + p.id;
        const std::string where =
            s.forceIndex < 0
                ? formatText("F_N %.3g N, v_b %.4g m/s (below the map)", s.contactForce, s.bowSpeed)
                : formatText("map cell F_N %.3f N, v_b %.4f m/s (%s, %d cell%s deep%s)", s.contactForce, s.bowSpeed,
                             std::string(regimeId(s.mapRegime)).c_str(), s.interior, s.interior == 1 ? "" : "s",
                             s.atPaperForce ? "" : "; not in the paper's force column");
        const std::string span = formatText("%.2f s held, %d frames", r.seconds, r.acoustic.frames);
        rows.push_back({id + ".cpp", std::string("CPP, fixed-command stroke: ") + p.id, "", p.cpp, value(r.acoustic.cppMean),
                        where + "; " + span +
                            formatText("; sd %.3f; frames from 0.5 s: %.3f; absolute CPP depends on the analysis "
                                       "floor and window (docs/acoustics.md, acoustics.protocol.*)",
                                       r.acoustic.cppSd, r.steady.cppMean)});
        rows.push_back({id + ".harmonicity", std::string("harmonicity, fixed-command stroke: ") + p.id, "", p.harmonicity,
                        value(r.acoustic.harmonicity), span + formatText("; frames from 0.5 s: %.3f", r.steady.harmonicity)});
        rows.push_back({id + ".stick_fraction", std::string("stick fraction of the stroke: ") + p.id, "", p.eta,
                        value(r.metrics.stickFraction), "over the whole recording, 1 mm/s tolerance"});
        rows.push_back({id + ".regime", std::string("regime of the whole recording: ") + p.id, "",
                        std::string(regimeId(p.regime)), std::string(regimeId(r.metrics.regime)),
                        r.metrics.regime == p.regime
                            ? "paper: the map region the stroke was taken from; measured: the classifier on all of it"
                            : "does not reproduce: held this long, the stroke left the regime the map gives its cell (the "
                              "map classifies 0.08-0.16 s after the onset; this row the whole recording)"});
        rows.push_back({id + ".contact_force", std::string("contact force of the stroke: ") + p.id, "N", p.force,
                        s.contactForce, formatText("bow speed %.4f m/s (the paper gives none)", s.bowSpeed)});
        if (i == 0)
            helmholtz = r.acoustic.cppMean;
        else {
            const double ratio = helmholtz / r.acoustic.cppMean;
            lowestRatio = std::isnan(lowestRatio) ? ratio : std::min(lowestRatio, ratio);
            highestRatio = std::isnan(highestRatio) ? ratio : std::max(highestRatio, ratio);
        }
    }
    for (std::size_t i : {std::size_t{0}, o.regimes.size() - 1}) {
        const AcousticRendering& r = o.regimes[i];
        const std::string id = std::string("acoustics.protocol.") + kRegimePaper[i].id;
        rows.push_back({id + ".floor_80db", std::string("CPP with the spectrum floored at -80 dB: ") + kRegimePaper[i].id, "",
                        kRegimePaper[i].cpp, value(r.cppFloor80), "the paper gives no floor; the default is -100 dB"});
        rows.push_back({id + ".floor_160db", std::string("CPP with the spectrum floored at -160 dB: ") + kRegimePaper[i].id,
                        "", kRegimePaper[i].cpp, value(r.cppFloor160), "below float rounding (~-140 dB): partly arithmetic"});
        rows.push_back({id + ".steady", std::string("CPP of the frames from 0.5 s on: ") + kRegimePaper[i].id, "",
                        kRegimePaper[i].cpp, value(r.steady.cppMean), "the onset left out"});
    }
    rows.push_back({"acoustics.regime.separation.min", "CPP of Helmholtz over the highest other regime", "", 1.49 / 0.18,
                    value(lowestRatio), "paper: 'a factor of between eight and twenty-four'"});
    rows.push_back({"acoustics.regime.separation.max", "CPP of Helmholtz over the lowest other regime", "", 1.49 / 0.06,
                    value(highestRatio), ""});
}

void tableRows(const AcousticSetup& setup, const AcousticOutcome& o, ResultTable& rows)
{
    std::vector<double> cpp, harmonicity, helmholtz;
    for (std::size_t c = 0; c < kAcousticConditions.size(); ++c) {
        const AcousticCondition condition = kAcousticConditions[c];
        const std::string cid(acousticConditionId(condition));
        const auto it = std::find_if(o.renderings.begin(), o.renderings.end(), [&](const AcousticRendering& r) {
            return r.string == 'A' && r.condition == cid && (!usesNetwork(condition) || r.controller == setup.tableNetwork);
        });
        if (it == o.renderings.end())
            continue;
        const ConditionPaper& p = kConditionPaper[c];
        const std::string id = "acoustics.cpp." + cid;
        const std::string name(acousticConditionName(condition));
        const std::string who = usesNetwork(condition) ? setup.tableNetwork + " network, " : std::string();
        const std::string span = formatText("A, band start, %s%d steps, %.2f s, %d frames%s", who.c_str(), it->episode.steps,
                                            it->seconds, it->acoustic.frames, it->episode.completed ? "" : ", did not reach the tip");
        rows.push_back({id, "CPP, mean over frames: " + name, "", p.cpp, value(it->acoustic.cppMean),
                        span + formatText("; frames from 0.5 s: %.3f", it->steady.cppMean)});
        rows.push_back({id + ".sd", "CPP, sd over frames: " + name, "", p.sd, value(it->acoustic.cppSd), ""});
        rows.push_back({id + ".harmonicity", "harmonicity, mean over frames: " + name, "", p.harmonicity,
                        value(it->acoustic.harmonicity), ""});
        rows.push_back({id + ".helmholtz", "steps in Helmholtz motion: " + name, "%", p.helmholtz,
                        it->episode.helmholtzPercent,
                        contactDisturbed(condition)
                            ? formatText("friction 40 %% from %.2f s (first step at s >= 0.5) to the end", it->disturbanceSeconds)
                            : std::string("one episode of this project's plant and controllers")});
        cpp.push_back(it->acoustic.cppMean);
        harmonicity.push_back(it->acoustic.harmonicity);
        helmholtz.push_back(it->episode.helmholtzPercent);
    }
    const RankCorrelation rc = spearman(cpp, helmholtz), rh = spearman(harmonicity, helmholtz);
    rows.push_back({"acoustics.cpp.spearman.cpp", "Spearman, CPP vs Helmholtz % over the six conditions", "", 1.0,
                    value(rc.rho), formatText("%d points", rc.n)});
    rows.push_back({"acoustics.cpp.spearman.harmonicity", "Spearman, harmonicity vs Helmholtz % over the six conditions",
                    "", 1.0, value(rh.rho), formatText("%d points", rh.n)});
    if (!o.tablePanels.empty())
        rows.push_back({"acoustics.f0", "sounding fundamental, map lookup on A (median over frames)", "Hz", kPaperF0,
                        value(medianF0(o.tablePanels.front().frames)),
                        "the detected fundamental of the harmonicity measure (nominal 440 Hz)"});
}

void spearmanRows(const AcousticOutcome& o, ResultTable& rows)
{
    std::vector<double> cpp, harmonicity, helmholtz;
    for (const AcousticRendering& r : o.renderings) {
        cpp.push_back(r.acoustic.cppMean);
        harmonicity.push_back(r.acoustic.harmonicity);
        helmholtz.push_back(r.episode.helmholtzPercent);
    }
    const RankCorrelation rc = spearman(cpp, helmholtz), rh = spearman(harmonicity, helmholtz);
    const std::string pooled = formatText("%d renderings: 4 strings x (4 networks x 4 conditions + lookup + no control)", rc.n);
    rows.push_back({"acoustics.spearman.cpp", "Spearman, CPP vs Helmholtz % over all renderings", "", kPaperSpearmanCpp,
                    value(rc.rho), pooled});
    rows.push_back({"acoustics.spearman.cpp.p", "two-sided p of that correlation", "", kPaperSpearmanCppP, value(rc.p),
                    "Student's t with n - 2 degrees of freedom"});
    rows.push_back({"acoustics.spearman.harmonicity", "Spearman, harmonicity vs Helmholtz % over all renderings", "",
                    kPaperSpearmanHarmonicity, value(rh.rho),
                    formatText("%d renderings; the paper defines harmonicity in one sentence, the definition here is "
                               "docs/acoustics.md's", rh.n)});
    rows.push_back({"acoustics.spearman.harmonicity.p", "two-sided p of that correlation", "", std::monostate{},
                    value(rh.p), ""});
}

} // namespace

std::vector<RegimeStroke> chooseRegimeStrokes(const PlayabilityMap& map)
{
    std::vector<RegimeStroke> strokes;
    for (const RegimePaper& p : kRegimePaper) {
        RegimeStroke s;
        s.id = p.id;
        if (std::string_view(p.id) == "nogrip")
            continue;  // placed after the Helmholtz stroke is known
        int column = 0;
        for (int i = 1; i < map.grid.forces; ++i)
            if (std::fabs(map.grid.force(i) - p.force) < std::fabs(map.grid.force(column) - p.force))
                column = i;
        const auto deepest = [&](int firstForce, int lastForce) {
            int bi = -1, bj = -1, depth = -1, company = -1;
            for (int i = firstForce; i <= lastForce; ++i)
                for (int j = 0; j < map.grid.speeds; ++j)
                    if (map.at(i, j).regime == p.regime) {
                        const int d = interiorDistance(map, i, j), n = sameRegimeAround(map, i, j);
                        if (d > depth || (d == depth && n > company)) {
                            bi = i;
                            bj = j;
                            depth = d;
                            company = n;
                        }
                    }
            s.forceIndex = bi;
            s.speedIndex = bj;
            s.interior = depth;
        };
        deepest(column, column);
        if (s.forceIndex < 0) {
            s.atPaperForce = false;
            deepest(0, map.grid.forces - 1);
        }
        if (s.forceIndex < 0)
            throw std::invalid_argument(std::string("the map has no ") + std::string(regimeId(p.regime)) + " cell");
        s.mapRegime = p.regime;
        s.contactForce = map.grid.force(s.forceIndex);
        s.bowSpeed = map.grid.speed(s.speedIndex);
        strokes.push_back(s);
    }
    RegimeStroke nogrip;
    nogrip.id = "nogrip";
    nogrip.mapRegime = Regime::Slipping;
    nogrip.contactForce = kRegimePaper[5].force;
    nogrip.bowSpeed = kNoGripSpeed;
    strokes.push_back(nogrip);
    return strokes;
}

AcousticOutcome runAcousticAssessment(const AcousticSetup& setup, const std::function<void(int, int)>& progress)
{
    AcousticOutcome o;
    o.regimeStrokes = chooseRegimeStrokes(setup.maps[kStringA]);

    std::vector<Job> jobs;
    for (std::size_t i = 0; i < o.regimeStrokes.size(); ++i)
        jobs.push_back({Job::Kind::Regime, static_cast<int>(i)});
    int panels = 0;
    for (int k = 0; k < 4; ++k)
        for (AcousticCondition c : kAcousticConditions) {
            const std::vector<NetworkSet>& nets = setup.networks[static_cast<std::size_t>(k)];
            const int count = usesNetwork(c) ? static_cast<int>(nets.size()) : 1;
            for (int n = 0; n < count; ++n) {
                Job j{Job::Kind::Episode, k, c, usesNetwork(c) ? n : -1};
                if (k == kStringA && (!usesNetwork(c) || nets[static_cast<std::size_t>(n)].id == setup.tableNetwork))
                    j.panel = panels++;
                jobs.push_back(j);
            }
        }
    std::vector<AcousticRendering> results(jobs.size());
    std::vector<AcousticAnalysis> panelAnalyses(static_cast<std::size_t>(panels));
    std::vector<int> panelCondition(static_cast<std::size_t>(panels));
    std::atomic<int> done{0};
    const int total = static_cast<int>(jobs.size());
    parallelFor(
        jobs.size(),
        [&](std::size_t i) {
            const Job& j = jobs[i];
            if (j.kind == Job::Kind::Regime) {
                results[i] = renderRegimeJob(o.regimeStrokes[static_cast<std::size_t>(j.index)]);
                return;
            }
            AcousticAnalysis* panel = j.panel >= 0 ? &panelAnalyses[static_cast<std::size_t>(j.panel)] : nullptr;
            results[i] = renderEpisodeJob(setup, j, panel);
        },
        setup.threads, [&] {
            const int d = ++done;
            if (progress)
                progress(d, total);
        });

    for (std::size_t i = 0; i < jobs.size(); ++i) {
        if (jobs[i].kind == Job::Kind::Regime)
            o.regimes.push_back(std::move(results[i]));
        else
            o.renderings.push_back(std::move(results[i]));
        if (jobs[i].panel >= 0)
            panelCondition[static_cast<std::size_t>(jobs[i].panel)] = static_cast<int>(jobs[i].condition);
    }
    // The figure's panels in Table "cpp" order.
    for (AcousticCondition c : kAcousticConditions)
        for (std::size_t p = 0; p < panelAnalyses.size(); ++p)
            if (panelCondition[p] == static_cast<int>(c))
                o.tablePanels.push_back(std::move(panelAnalyses[p]));

    regimeRows(o, o.rows);
    tableRows(setup, o, o.rows);
    spearmanRows(o, o.rows);
    return o;
}

} // namespace arco
