// The plugin's processBlock real-time factor, as a DAW sees it: the built VST3 loaded through JUCE's
// hosting, four strings sounding (G3 D4 A4 E5 held) at 48 kHz in 64-sample blocks, editor closed,
// thread CPU time. Beside it the instrument's own figure, `arco bench`'s instrument.realtime_factor
// (instrument/InstrumentBench.cpp, the same scenario), measured in the same run. Each is
// measured twice, alternately, and the better run is reported (the machine is shared).
//
//   arco_plugin_host_tests --bench [seconds] [--json]

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "HostSupport.h"
#include "instrument/InstrumentBench.h"

namespace {

double threadCpuNow()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct PluginBench {
    double realtimeFactor = 0.0, p999 = 0.0, max = 0.0;
};

PluginBench benchPlugin(double seconds)
{
    constexpr double kRate = 48000.0;
    constexpr int kBlock = 64;
    juce::VST3PluginFormat format;
    auto plugin = arco::plugintest::loadPlugin(format, arco::plugintest::vst3Bundle(), kRate, kBlock);
    juce::AudioBuffer<float> buffer(plugin->getTotalNumOutputChannels(), kBlock);
    juce::MidiBuffer chord, none;
    for (int note : {55, 62, 69, 76})
        chord.addEvent(juce::MidiMessage::noteOn(1, note, static_cast<juce::uint8>(89)), 0);  // 0.7 of 127
    const auto blocks = static_cast<long>(seconds * kRate / kBlock);
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(blocks));
    const double start = threadCpuNow();
    for (long b = 0; b < blocks; ++b) {
        const auto t0 = std::chrono::steady_clock::now();
        plugin->processBlock(buffer, b == 0 ? chord : none);
        times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    PluginBench result;
    result.realtimeFactor = static_cast<double>(blocks * kBlock) / kRate / (threadCpuNow() - start);
    std::sort(times.begin(), times.end());
    result.p999 = times[static_cast<std::size_t>(0.999 * static_cast<double>(times.size() - 1))];
    result.max = times.back();
    plugin->releaseResources();
    return result;
}

} // namespace

int runBench(int argc, char** argv)
{
    double seconds = 10.0;
    bool json = false;
    for (int i = 2; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0)
            json = true;
        else
            seconds = std::atof(argv[i]);
    }
    if (!(seconds > 0.0)) {
        std::fprintf(stderr, "usage: arco_plugin_host_tests --bench [seconds > 0] [--json]\n");
        return 2;
    }
    PluginBench plugin;
    arco::InstrumentBench instrument;
    for (int round = 0; round < 2; ++round) {
        const arco::InstrumentBench i = arco::benchInstrument(seconds);
        if (i.realtimeFactor > instrument.realtimeFactor)
            instrument = i;
        const PluginBench p = benchPlugin(seconds);
        if (p.realtimeFactor > plugin.realtimeFactor)
            plugin = p;
    }
    const double ratio = plugin.realtimeFactor / instrument.realtimeFactor;
    if (json) {
        std::printf("{\"plugin.realtime_factor\": %.4g, \"instrument.realtime_factor\": %.4g, \"plugin_over_instrument\": %.4f, "
                    "\"plugin.block_p999_us\": %.4g, \"plugin.block_max_us\": %.4g, \"block_budget_us\": %.4g, \"seconds\": %g}\n",
                    plugin.realtimeFactor, instrument.realtimeFactor, ratio, plugin.p999, plugin.max, 1e6 * 64 / 48000.0, seconds);
    } else {
        std::printf("four strings at 48 kHz, 64-sample blocks, %g s of audio, best of 2 runs each\n", seconds);
        std::printf("  plugin.realtime_factor       %8.3f   (the built VST3 through JUCE's hosting; block p99.9 %.0f us, max %.0f us, budget %.0f us)\n",
                    plugin.realtimeFactor, plugin.p999, plugin.max, 1e6 * 64 / 48000.0);
        std::printf("  instrument.realtime_factor   %8.3f   (arco::Instrument::process, as arco bench)\n", instrument.realtimeFactor);
        std::printf("  plugin / instrument          %8.3f   (target >= 0.90)\n", ratio);
    }
    return 0;
}
