// The plugin host tests: JUCE's message manager on the main thread, as in a DAW. With --bench, the
// processBlock benchmark instead of the tests.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstring>

#include <juce_events/juce_events.h>

int runBench(int argc, char** argv);

int main(int argc, char** argv)
{
    const juce::ScopedJuceInitialiser_GUI gui;
    if (argc > 1 && std::strcmp(argv[1], "--bench") == 0)
        return runBench(argc, argv);
    return Catch::Session().run(argc, argv);
}
