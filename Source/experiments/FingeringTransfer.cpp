#include "experiments/FingeringTransfer.h"

#include <atomic>
#include <cmath>
#include <limits>

#include "experiments/LearningExperiments.h"
#include "physics/StringScheme.h"
#include "simulation/Parallel.h"
#include "util/Format.h"

namespace arco {

const char* transferArmId(TransferArm arm) { return arm == TransferArm::ZeroShot ? "zeroshot" : "referred"; }

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The amplitude target the controller was trained against: the control loop's own default at the
// open string (ControlLoop.cpp), v_ref (1 - beta) / f0_open.
double openStringTarget(const OpenString& string, const ControlSettings& control)
{
    StringGeometry open;
    open.string = string;
    return control.amplitudeReferenceSpeed * (1.0 - open.beta) / makeStringScheme(open).f0;
}

double mean(double sum, int count) { return count > 0 ? sum / count : kNaN; }

struct Accumulator {
    double sum = 0.0;
    int count = 0;
    void add(double x)
    {
        if (std::isfinite(x)) {
            sum += x;
            ++count;
        }
    }
    double value() const { return mean(sum, count); }
};

ResultValue paperOrNone(bool given, double value) { return given ? ResultValue(value) : ResultValue(std::monostate{}); }

} // namespace

ControlSettings transferControlSettings(const FingeredPosition& position, TransferArm arm)
{
    ControlSettings control;
    if (arm == TransferArm::ZeroShot)
        control.targetAmplitude = openStringTarget(position.string(), control);
    return control;
}

TransferResult runFingeringTransfer(const StringControllerFactory& makeController, const std::string& controllerName,
                                    unsigned threads, const std::function<void(int, int)>& progress)
{
    TransferResult result;
    result.positions = fingeredPositions();
    result.controller = controllerName;
    for (std::size_t p = 0; p < result.positions.size(); ++p)
        for (TransferArm arm : kTransferArms)
            for (EpisodeStart start : kEpisodeStarts)
                result.episodes.push_back({p, start, arm, 0.0, {}});
    std::atomic<int> done{0};
    const int total = static_cast<int>(result.episodes.size());
    parallelFor(
        result.episodes.size(),
        [&](std::size_t k) {
            // Highest positions first: their episodes run at the highest sample rates and take longest,
            // so starting them first keeps one long episode from finishing alone at the end.
            TransferEpisode& e = result.episodes[result.episodes.size() - 1 - k];
            const FingeredPosition& p = result.positions[e.position];
            BowedStringSetup setup;
            setup.geometry.string = p.string();
            setup.geometry.semitones = p.semitones;
            EpisodeOptions options;
            options.control = transferControlSettings(p, e.arm);
            const std::unique_ptr<BowController> controller = makeController(p.stringIndex);
            ControlLoop probe(setup, options.control);
            e.targetAmplitude = probe.targetAmplitude();
            e.summary = runEpisode(setup, *controller, e.start, options).summary;
        },
        threads, [&] {
            const int d = ++done;
            if (progress)
                progress(d, total);
        });
    return result;
}

std::vector<PositionScore> positionScores(const TransferResult& result, TransferArm arm)
{
    std::vector<Accumulator> acc(result.positions.size());
    std::vector<PositionScore> scores(result.positions.size());
    for (const TransferEpisode& e : result.episodes) {
        if (e.arm != arm)
            continue;
        if (e.summary.completed)
            acc[e.position].add(e.summary.helmholtzPercent);
        else
            ++scores[e.position].excluded;
    }
    for (std::size_t p = 0; p < scores.size(); ++p)
        scores[p].helmholtz = acc[p].value();
    return scores;
}

ResultTable fingeringTransferRows(const TransferResult& r)
{
    ResultTable rows;
    const std::string one = "one fit (" + r.controller + ") at one episode per start, so no standard error; the paper's "
                            "figures are over twenty seeds";
    // Paper Table "fingering", GRU column (zero-shot arm); the pooled figures of the section's text.
    static constexpr double kPaperStringLoss[4] = {4.57, 1.65, 0.08, 4.86};
    double pooledLoss[2] = {kNaN, kNaN};
    for (TransferArm arm : kTransferArms) {
        const std::vector<PositionScore> scores = positionScores(r, arm);
        const bool zeroShot = arm == TransferArm::ZeroShot;
        const std::string armId = transferArmId(arm);
        const std::string armText = zeroShot ? "amplitude target as trained (open string's)" : "amplitude target referred to the training pitch";
        // Per string: the open pitch minus the mean over its fingered notes.
        Accumulator openByPosition, fingeredByPosition, openByEpisode, fingeredByEpisode;
        for (int s = 0; s < 4; ++s) {
            double open = kNaN;
            Accumulator fingered;
            int excluded = 0, notes = 0;
            for (std::size_t p = 0; p < r.positions.size(); ++p) {
                if (r.positions[p].stringIndex != s)
                    continue;
                excluded += scores[p].excluded;
                if (r.positions[p].open()) {
                    open = scores[p].helmholtz;
                    openByPosition.add(open);
                } else {
                    ++notes;
                    fingered.add(scores[p].helmholtz);
                    fingeredByPosition.add(scores[p].helmholtz);
                }
            }
            const char name = kOpenStrings[static_cast<std::size_t>(s)].name;
            rows.push_back({std::string("fingering.transfer.") + name + ".loss." + armId,
                            std::string("transfer loss on ") + name + ", open pitch minus mean over its fingered notes, " + armText,
                            "points", paperOrNone(zeroShot, kPaperStringLoss[s]), open - fingered.value(),
                            formatText("open %.1f%%, fingered mean %.1f%% over %d of %d notes; %d start(s) excluded on the string "
                                       "(never reached the tip); ",
                                       open, fingered.value(), fingered.count, notes, excluded) +
                                one + (zeroShot ? "; paper Table 'fingering', GRU column" : "")});
        }
        for (const TransferEpisode& e : r.episodes)
            if (e.arm == arm && e.summary.completed)
                (r.positions[e.position].open() ? openByEpisode : fingeredByEpisode).add(e.summary.helmholtzPercent);
        pooledLoss[static_cast<int>(arm)] = openByEpisode.value() - fingeredByEpisode.value();
        rows.push_back({"fingering.transfer.loss." + armId,
                        "transfer loss over all strings, open episodes minus fingered episodes (episodes pooled), " + armText,
                        "points", zeroShot ? 4.21 : 0.65, pooledLoss[static_cast<int>(arm)],
                        formatText("%d open and %d fingered episodes reached the tip; ", openByEpisode.count, fingeredByEpisode.count) +
                            one});
        rows.push_back({"fingering.transfer.loss." + armId + ".by_position",
                        "transfer loss over all strings, open positions minus fingered positions (positions pooled), " + armText,
                        "points", zeroShot ? 4.47 : 0.55, openByPosition.value() - fingeredByPosition.value(),
                        formatText("open mean %.1f%%, fingered mean %.1f%%; ", openByPosition.value(), fingeredByPosition.value()) +
                            one});
        int incomplete = 0, episodes = 0;
        for (const TransferEpisode& e : r.episodes)
            if (e.arm == arm) {
                ++episodes;
                incomplete += !e.summary.completed;
            }
        rows.push_back({"fingering.transfer.incomplete." + armId, "episodes that never reached the tip, " + armText, "%",
                        paperOrNone(zeroShot, 100.0 * 1402.0 / 12800.0), 100.0 * incomplete / std::max(1, episodes),
                        formatText("%d of %d episodes; the paper's figure is 1402 of 12800 over all four architectures", incomplete,
                                   episodes)});
        // The matched-pitch pairs: the note stopped on the string below minus the same note open.
        for (std::size_t p = 0; p < r.positions.size(); ++p) {
            if (!r.positions[p].open() || r.positions[p].stringIndex == 0)
                continue;
            for (std::size_t q = 0; q < r.positions.size(); ++q)
                if (r.positions[q].stringIndex == r.positions[p].stringIndex - 1 && r.positions[q].note == r.positions[p].note)
                    rows.push_back({"fingering.transfer.pair." + r.positions[p].note + "." + armId,
                                    r.positions[p].note + " stopped on " + std::string(1, r.positions[q].string().name) +
                                        " minus open on " + std::string(1, r.positions[p].string().name) + ", " + armText,
                                    "points", std::monostate{}, scores[q].helmholtz - scores[p].helmholtz,
                                    formatText("stopped %.1f%%, open %.1f%%; ", scores[q].helmholtz, scores[p].helmholtz) +
                                        (zeroShot ? std::string("the paper reads the pairs on the amplitude arm only")
                                                  : std::string("the paper: 11 of 12 architecture cells positive; D4 between 6.64 "
                                                                "and 9.85 points across the four architectures"))});
        }
    }
    // What the correction recovers: the drop in the pooled loss (the paper's 3.56 is 4.21 - 0.65), and
    // the same paired by fingered position.
    const std::vector<PositionScore> z = positionScores(r, TransferArm::ZeroShot), f = positionScores(r, TransferArm::Referred);
    Accumulator gain;
    int improved = 0;
    for (std::size_t p = 0; p < z.size(); ++p) {
        if (r.positions[p].open())
            continue;
        const double d = f[p].helmholtz - z[p].helmholtz;
        gain.add(d);
        improved += std::isfinite(d) && d > 0.0;
    }
    rows.push_back({"fingering.transfer.recovery",
                    "referring the amplitude target to the training pitch: zero-shot pooled loss minus referred pooled loss",
                    "points", 3.56, pooledLoss[0] - pooledLoss[1],
                    formatText("paired by fingered position the mean gain is %.2f points, positive at %d of %d; ", gain.value(),
                               improved, gain.count) +
                        one});
    return rows;
}

} // namespace arco
