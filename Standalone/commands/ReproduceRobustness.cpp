// arco reproduce alpha | contact: the robustness tables of the paper (section "Robustness and
// Scope"): Table "alpha", and Tables "contactdist", "lookupcontact", "lookuparm" and "gcells".
// Protocol choices: docs/robustness.md.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "commands/CommonOptions.h"
#include "commands/ControllerFactory.h"
#include "commands/OptionParsing.h"
#include "commands/ReproduceShared.h"
#include "experiments/AlphaSensitivity.h"
#include "experiments/ContactDisturbanceExperiment.h"
#include "experiments/LearningExperiments.h"
#include "io/CsvWriter.h"
#include "io/OutputSet.h"
#include "learning/DatasetCache.h"
#include "learning/ModelFile.h"
#include "report/Progress.h"
#include "util/Excerpt.h"
#include "util/Format.h"
#include "util/ResourceLocator.h"

namespace arco::cli {

namespace {

struct RobustnessOptions {
    bool json = false;
    unsigned threads = 0;
    bool quiet = false;
    std::string out;        // directory for the per-episode CSV files; none when empty
    std::string cache;
    int candidates = 5;     // alpha: seeds per trained architecture, best board score kept
    int seeds = 20;         // contact: seeded fits per string and architecture
    std::string archs = "mlp,gru,mingru";
    std::string strings = "GDAE";
    double onset = 0.5;
};

// The four strings' training data, one progress line over all of them (cached after the first run).
std::array<TrainingData, 4> trainingData(const RobustnessOptions& o)
{
    const std::filesystem::path cache = o.cache.empty() ? cacheDirectory() : std::filesystem::path(o.cache);
    const DatasetSettings settings;
    Progress progress("datasets G, D, A, E", 4 * static_cast<std::size_t>(settings.trajectories), !o.quiet);
    std::array<TrainingData, 4> data;
    std::string report;
    for (std::size_t k = 0; k < data.size(); ++k) {
        BowedStringSetup setup;
        setup.geometry.string = kOpenStrings[k];
        std::string what;
        data[k] = loadOrGenerate(cache, setup, loadTeacherMap(shippedMapPath(kOpenStrings[k].name, "seconds"), setup),
                                 settings, &what, [&](std::size_t, std::size_t) { progress.advance(); });
        report += std::string(report.empty() ? "" : "\n") + "dataset " + kOpenStrings[k].name + ": " + what;
    }
    progress.finish();
    if (!o.quiet)
        std::fprintf(stderr, "%s\n", report.c_str());
    return data;
}

TrainedNetwork shippedNetwork(char string, const std::string& arch)
{
    const std::filesystem::path path = shippedControllerPath(string, arch);
    LoadedModel loaded = loadModel(path);
    TrainedNetwork n;
    n.architecture = loaded.model->architecture();
    n.stringIndex = static_cast<int>(std::string_view("GDAE").find(string));
    n.seed = loaded.provenance.seed;
    n.parameters = loaded.model->parameters();
    n.scaling = loaded.scaling;
    n.origin = "shipped " + path.filename().string() + " (seed " + std::to_string(n.seed) + ")";
    return n;
}

// The CSV files of a command, named before any work so a bad --out fails at once.
struct EpisodeFiles {
    OutputSet outputs;
    std::vector<std::pair<AtomicFile*, std::string>> files;  // file and its name, for the report

    EpisodeFiles(const std::string& directory, std::initializer_list<const char*> names)
    {
        if (directory.empty())
            return;
        std::error_code error;
        std::filesystem::create_directories(directory, error);
        if (error)
            throw std::runtime_error("cannot create --out directory " + excerpt(directory) + ": " + error.message());
        for (const char* name : names) {
            const std::filesystem::path path = std::filesystem::path(directory) / name;
            files.emplace_back(&outputs.add("--out", path), path.string());
        }
    }
    AtomicFile* file(std::size_t k) { return k < files.size() ? files[k].first : nullptr; }
    void commit()
    {
        if (files.empty())
            return;
        outputs.commitAll();
        for (const auto& f : files)
            std::fprintf(stderr, "wrote    %s\n", f.second.c_str());
    }
};

std::string fixed(double x) { return formatCsvNumber(x); }

std::vector<std::string> summaryFields(const EpisodeSummary& s)
{
    return {std::to_string(s.steps), fixed(s.helmholtzPercent), fixed(s.meanStickFraction), s.completed ? "1" : "0",
            fixed(s.finalPosition), std::to_string(s.nonFiniteDecisions)};
}

std::vector<std::string> joined(std::vector<std::string> head, const std::vector<std::string>& tail)
{
    head.insert(head.end(), tail.begin(), tail.end());
    return head;
}

void addWallRow(ResultTable& rows, const std::string& id, std::chrono::steady_clock::time_point start, const std::string& note)
{
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rows.push_back({id, "wall time of the whole command (datasets, fits, episodes)", "s", std::monostate{}, seconds, note});
}

int runAlpha(const RobustnessOptions& o)
{
    requireRange("--candidates", o.candidates, 1, 100);
    EpisodeFiles files(o.out, {"alpha-episodes.csv", "alpha-selection.csv"});
    const auto start = std::chrono::steady_clock::now();
    std::vector<TrainedNetwork> networks;
    for (char s : std::string("GDAE"))
        for (const char* arch : {"mlp", "gru"})
            networks.push_back(shippedNetwork(s, arch));
    const std::array<TrainingData, 4> data = trainingData(o);
    std::vector<TrainedNetwork> candidates;
    {
        Progress progress("reproduce alpha (minGRU and SSM fits)", 8 * static_cast<std::size_t>(o.candidates), !o.quiet);
        for (TrainedNetwork& n : selectByBoardScore(data, {Architecture::MinGru, Architecture::Ssm}, o.candidates, o.threads,
                                                    [&] { progress.advance(); }, &candidates))
            networks.push_back(std::move(n));
        progress.finish();
    }
    // Table order: string, then architecture.
    std::stable_sort(networks.begin(), networks.end(), [](const TrainedNetwork& x, const TrainedNetwork& y) {
        const auto rank = [](Architecture a) {
            for (std::size_t k = 0; k < kAlphaArchitectures.size(); ++k)
                if (kAlphaArchitectures[k] == a)
                    return static_cast<int>(k);
            return 99;
        };
        return x.stringIndex != y.stringIndex ? x.stringIndex < y.stringIndex : rank(x.architecture) < rank(y.architecture);
    });
    AlphaSettings settings;
    settings.threads = o.threads;
    Progress progress("reproduce alpha (episodes)", networks.size() * kAlphaTips.size() * settings.starts.size(), !o.quiet);
    const std::vector<AlphaEpisode> episodes = runAlphaSensitivity(networks, settings, [&] { progress.advance(); });
    progress.finish();

    if (AtomicFile* f = files.file(0)) {
        CsvWriter csv(*f, {"string", "architecture", "seed", "origin", "alpha_tip", "start", "steps", "helmholtz_percent",
                           "mean_stick_fraction", "completed", "final_s", "non_finite_decisions"});
        for (const AlphaEpisode& e : episodes) {
            const TrainedNetwork& n = networks[static_cast<std::size_t>(e.network)];
            csv.textRow(joined({std::string(1, kOpenStrings[static_cast<std::size_t>(n.stringIndex)].name),
                                std::string(architectureId(n.architecture)), std::to_string(n.seed), n.origin,
                                twoDecimals(e.alphaTip), std::string(episodeStartId(e.start))},
                               summaryFields(e.summary)));
        }
        csv.close();
    }
    if (AtomicFile* f = files.file(1)) {
        CsvWriter csv(*f, {"string", "architecture", "seed", "board_score", "start", "steps", "helmholtz_percent",
                           "mean_stick_fraction", "completed", "final_s", "non_finite_decisions"});
        for (const TrainedNetwork& n : candidates)
            for (std::size_t k = 0; k < kEpisodeStarts.size(); ++k)
                csv.textRow(joined({std::string(1, kOpenStrings[static_cast<std::size_t>(n.stringIndex)].name),
                                    std::string(architectureId(n.architecture)), std::to_string(n.seed), fixed(n.selectionScore),
                                    std::string(episodeStartId(kEpisodeStarts[k]))},
                                   summaryFields(n.selectionEpisodes[k])));
        csv.close();
    }
    ResultTable rows = alphaRows(networks, episodes, settings);
    addWallRow(rows, "alpha.wall_seconds", start,
               formatText("%zu episodes, %zu selection fits", episodes.size(), candidates.size()));
    files.commit();
    printTable(rows, o.json);
    return 0;
}

// "mlp,gru": the architectures named, in order. Throws naming a word that is not one.
std::vector<Architecture> architectureList(const std::string& list)
{
    std::vector<Architecture> out;
    std::stringstream words(list);
    for (std::string id; std::getline(words, id, ',');) {
        Architecture a;
        if (!architectureFromId(id, a))
            throw std::invalid_argument("--archs: unknown architecture " + excerpt(id));
        out.push_back(a);
    }
    if (out.empty())
        throw std::invalid_argument("--archs names no architecture");
    return out;
}

int runContact(const RobustnessOptions& o)
{
    requireRange("--seeds", o.seeds, 1, 1000);
    requireRange("--onset", o.onset, 0.05, 0.95);
    ContactSettings settings;
    settings.seeds = o.seeds;
    settings.threads = o.threads;
    settings.onsetPosition = o.onset;
    settings.architectures = architectureList(o.archs);
    settings.strings.clear();
    for (char c : o.strings) {
        const char s = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        if (std::string_view("GDAE").find(s) == std::string_view::npos || settings.strings.find(s) != std::string::npos)
            throw std::invalid_argument("--strings " + excerpt(o.strings) + ": expected distinct letters of G, D, A, E");
        settings.strings += s;
    }
    EpisodeFiles files(o.out, {"contact-episodes.csv"});
    const auto start = std::chrono::steady_clock::now();
    const TrainedNetwork shipped = shippedNetwork('A', "mlp");
    std::array<PlayabilityMap, 4> maps;
    for (std::size_t k = 0; k < maps.size(); ++k) {
        BowedStringSetup setup;
        setup.geometry.string = kOpenStrings[k];
        maps[k] = loadTeacherMap(shippedMapPath(kOpenStrings[k].name, "seconds"), setup);
    }
    const std::array<TrainingData, 4> data = trainingData(o);
    // One unit per seeded fit (with its strokes), then one per single stroke of the lookup and the shipped fit.
    const std::size_t jobs = settings.strings.size() * settings.architectures.size() * static_cast<std::size_t>(o.seeds) +
                             4 * kExtendedFrictions.size() + 2 * kContactFrictions.size();
    Progress progress("reproduce contact (fits with their strokes, then single strokes)", jobs, !o.quiet);
    const std::vector<ContactRun> runs = runContactExperiment(data, maps, shipped, settings, [&](int, int) { progress.advance(); });
    progress.finish();

    if (AtomicFile* f = files.file(0)) {
        CsvWriter csv(*f, {"string", "controller", "shipped", "frozen", "seed", "friction", "onset_step", "onset_steps",
                           "onset_helmholtz_percent", "onset_regime", "steps", "helmholtz_percent", "mean_stick_fraction", "completed",
                           "final_s", "non_finite_decisions"});
        for (const ContactRun& r : runs)
            csv.textRow(joined({std::string(1, kOpenStrings[static_cast<std::size_t>(r.stringIndex)].name), r.controller,
                                r.shipped ? "1" : "0", r.frozen ? "1" : "0", std::to_string(r.seed), twoDecimals(r.friction),
                                std::to_string(r.score.onsetStep), std::to_string(r.score.onsetSteps),
                                fixed(r.score.onsetHelmholtz), std::string(regimeId(r.score.onsetRegime))},
                               summaryFields(r.score.summary)));
        csv.close();
    }
    ResultTable rows = contactRows(runs, settings, shipped.origin);
    addWallRow(rows, "contact.wall_seconds", start,
               formatText("%zu strokes; %d seeded fits per string and architecture", runs.size(), o.seeds) +
                   (o.seeds < 20 ? " (the paper uses 20)" : ""));
    files.commit();
    printTable(rows, o.json);
    return 0;
}

void addRobustnessOptions(CLI::App* sub, RobustnessOptions& o)
{
    sub->add_flag("--json", o.json, "Print rows as a JSON array of {id, quantity, unit, paper, measured, note}");
    addThreadsOption(sub, o.threads);
    sub->add_flag("--quiet", o.quiet, "No progress on stderr");
    sub->add_option("--out", o.out, "Directory for a CSV of every episode (created if missing)");
    sub->add_option("--cache", o.cache, "Dataset cache directory (default $ARCO_CACHE or ~/.cache/arco)");
}

} // namespace

void registerReproduceRobustness(CLI::App& reproduce, int& exitCode)
{
    auto a = std::make_shared<RobustnessOptions>();
    CLI::App* alpha = reproduce.add_subcommand(
        "alpha", "Table 'alpha': controllers trained at alpha_tip 0.5 run at 1.00..0.25, four strings x MLP, GRU, minGRU, SSM");
    addRobustnessOptions(alpha, *a);
    alpha->add_option("--candidates", a->candidates, "minGRU/SSM seeds per string, best board score kept (as the shipped controllers)")
        ->capture_default_str();
    alpha->callback([a, &exitCode] { exitCode = runAlpha(*a); });

    auto c = std::make_shared<RobustnessOptions>();
    CLI::App* contact = reproduce.add_subcommand(
        "contact", "Tables 'contactdist', 'lookupcontact', 'lookuparm', 'gcells': a mid-stroke reduction of the friction");
    addRobustnessOptions(contact, *c);
    contact->add_option("--seeds", c->seeds, "Seeded fits per string and architecture (the paper: 20)")->capture_default_str();
    contact->add_option("--archs", c->archs, "Comma-separated architectures of the seeded fits")->capture_default_str();
    contact->add_option("--strings", c->strings, "Strings with seeded fits (A is needed for 'lookupcontact', G for 'gcells')")
        ->capture_default_str();
    contact->add_option("--onset", c->onset, "Stroke position s at which the friction drops")->capture_default_str();
    contact->callback([c, &exitCode] { exitCode = runContact(*c); });
}

} // namespace arco::cli
