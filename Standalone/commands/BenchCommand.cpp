// arco bench: simulated samples per CPU-second on one core, per string, with the implicit solve
// exact and diagnostics on. Speed is measured here, never in tests.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "commands/Commands.h"
#include "commands/OptionParsing.h"
#include "diagnostics/StickSlipAnalysis.h"
#include "physics/BowedString.h"

namespace arco::cli {

namespace {

struct BenchOptions {
    bool json = false;
    double samples = 4e6;
    int repeats = 3;
};

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct StringBench {
    char name;
    double sampleRate;
    double samplesPerCpuSecond;
    double realTimeFactor;
    double iterationsPerSolve;
    double stickFraction;
};

// The same dimensionless operating point on every string (F_N / Z as 1.5 N on A, 0.30 m/s), so the
// strings do identical work and any difference is noise. Diagnostics run as the control loop runs
// them: a streaming analysis of each block of v_rel.
StringBench benchString(const OpenString& s, std::size_t samples, int repeats)
{
    BowedStringSetup setup;
    setup.geometry.string = s;
    const double force = 1.5 * s.impedance / openString("A").impedance;
    constexpr std::size_t kBlock = 1024;
    std::vector<double> v(kBlock), u(kBlock);
    StringBench best{s.name, 0, 0, 0, 0, 0};
    for (int r = 0; r < repeats; ++r) {
        BowedString string(setup);
        double eta = 0.0;
        int blocks = 0;
        const double start = threadCpuSeconds();
        for (std::size_t done = 0; done < samples; done += kBlock) {
            for (std::size_t i = 0; i < kBlock; ++i) {
                const StringSample out = string.step(force, 0.30);
                v[i] = out.relativeVelocity;
                u[i] = out.bowDisplacement;
            }
            StickSlipInput in{v, u, string.sampleRate(), string.scheme().f0, 1e-3};
            eta += analyseStickSlip(in).stickFraction;
            ++blocks;
        }
        const double cpu = threadCpuSeconds() - start;
        const double rate = static_cast<double>(blocks * kBlock) / cpu;
        if (rate > best.samplesPerCpuSecond) {
            const ContactCounters& c = string.counters();
            best.sampleRate = string.sampleRate();
            best.samplesPerCpuSecond = rate;
            best.realTimeFactor = rate / string.sampleRate();
            best.iterationsPerSolve = static_cast<double>(c.iterations) / static_cast<double>(c.solves);
            best.stickFraction = eta / blocks;
        }
    }
    return best;
}

int runBench(const BenchOptions& o)
{
    requireRange("--samples", o.samples, 1e4, 1e9);
    requireRange("--repeats", o.repeats, 1, 100);
    const auto samples = static_cast<std::size_t>(o.samples);
    std::vector<StringBench> results;
    for (const OpenString& s : kOpenStrings) {
        if (!o.json)
            std::fprintf(stderr, "bench: %c string...\n", s.name);
        results.push_back(benchString(s, samples, o.repeats));
    }
    constexpr double kStkBowed = 2.9e7;  // STK 4.6.2 waveguide Bowed on these machines (issue anchor)
    if (o.json) {
        nlohmann::json j;
        j["samples_per_run"] = samples;
        j["repeats"] = o.repeats;
        j["anchor_stk_bowed_samples_per_s"] = kStkBowed;
        for (const auto& r : results)
            j["strings"].push_back({{"string", std::string(1, r.name)},
                                    {"sample_rate_hz", r.sampleRate},
                                    {"samples_per_cpu_second", r.samplesPerCpuSecond},
                                    {"real_time_factor", r.realTimeFactor},
                                    {"iterations_per_solve", r.iterationsPerSolve},
                                    {"stick_fraction", r.stickFraction}});
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
    }
    std::printf("single core, implicit solve exact, streaming diagnostics on; best of %d runs of %zu samples\n",
                o.repeats, samples);
    std::printf("%-6s %10s %16s %12s %12s %8s\n", "string", "fs (Hz)", "samples/cpu-s", "x real time", "iter/solve", "eta");
    for (const auto& r : results)
        std::printf("%-6c %10.1f %16.4g %12.1f %12.3f %8.4f\n", r.name, r.sampleRate, r.samplesPerCpuSecond,
                    r.realTimeFactor, r.iterationsPerSolve, r.stickFraction);
    std::printf("anchor: STK 4.6.2 waveguide Bowed ~%.2g samples/s; target on A: >= %.2g (600x real time at 48 kHz)\n",
                kStkBowed, kStkBowed);
    return 0;
}

} // namespace

void registerBench(CLI::App& app, int& exitCode)
{
    auto o = std::make_shared<BenchOptions>();
    CLI::App* sub = app.add_subcommand("bench", "Benchmark: simulated samples per CPU-second per string");
    sub->add_flag("--json", o->json, "Print results as JSON");
    sub->add_option("--samples", o->samples, "Samples per run")->capture_default_str();
    sub->add_option("--repeats", o->repeats, "Runs per string (the best is reported)")->capture_default_str();
    sub->callback([o, &exitCode] { exitCode = runBench(*o); });
}

} // namespace arco::cli
