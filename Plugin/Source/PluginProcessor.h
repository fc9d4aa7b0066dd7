#pragma once
// The Arco plugin's processor: a thin wrapper around arco::Instrument. It turns the host's MIDI into
// instrument events at their exact sample, forwards parameter changes (the instrument ramps them),
// copies the mono instrument to every output channel, and keeps the saved state and the factory
// presets (the plugin's programs).
//
// Threads. The audio thread reads parameters through cached atomics, never by name, and never
// allocates, locks or logs. The editor reads the instrument's meters (a triple buffer) on the message
// thread only, through readMeters(): the message thread is the buffer's single reader.

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include <juce_audio_processors/juce_audio_processors.h>

#include "control/PlayabilityMap.h"
#include "instrument/Instrument.h"
#include "instrument/Preset.h"

namespace arco::plugin {

class ArcoAudioProcessor final : public juce::AudioProcessor {
public:
    ArcoAudioProcessor();
    ~ArcoAudioProcessor() override;

    void prepareToPlay(double sampleRate, int maximumExpectedSamplesPerBlock) override;
    void releaseResources() override;
    // The host's "stop every voice" (e.g. when its transport stops): applied at the start of the next
    // block, on the audio thread, so it never races processBlock.
    void reset() override { resetRequested_.store(true, std::memory_order_release); }
    bool isBusesLayoutSupported(const BusesLayout& layouts) const override;

    void processBlock(juce::AudioBuffer<float>&, juce::MidiBuffer&) override;
    void processBlockBypassed(juce::AudioBuffer<float>&, juce::MidiBuffer&) override;
    using AudioProcessor::processBlock;
    using AudioProcessor::processBlockBypassed;

    juce::AudioProcessorEditor* createEditor() override;
    bool hasEditor() const override { return true; }

    const juce::String getName() const override { return "Arco"; }
    bool acceptsMidi() const override { return true; }
    bool producesMidi() const override { return false; }
    bool isMidiEffect() const override { return false; }
    double getTailLengthSeconds() const override;
    juce::AudioProcessorParameter* getBypassParameter() const override;

    int getNumPrograms() override;
    int getCurrentProgram() override;
    void setCurrentProgram(int index) override;
    const juce::String getProgramName(int index) override;
    void changeProgramName(int, const juce::String&) override {}

    void getStateInformation(juce::MemoryBlock& destination) override;
    void setStateInformation(const void* data, int sizeInBytes) override;

    // For the editor, the tests and the tools.
    juce::AudioProcessorValueTreeState& parameters() { return parameters_; }
    // Message thread only (the triple buffer's single reader). Returns true when the value is new.
    bool readMeters(InstrumentMeters& out);
    // The seconds maps of G D A E, for the editor (empty where a map could not be read).
    const std::array<std::optional<PlayabilityMap>, kStringCount>& maps() const { return maps_; }
    // Why the last setStateInformation was rejected (empty when it was accepted), and why the
    // instrument could not be made or prepared (empty when it is running).
    const juce::String& lastStateError() const { return lastStateError_; }
    const juce::String& instrumentError() const { return instrumentError_; }
    bool instrumentReady() const { return instrument_ != nullptr && prepared_; }
    const std::vector<Preset>& factoryPresets() const { return presets_; }

private:
    void render(juce::AudioBuffer<float>& buffer, juce::MidiBuffer& midi, bool bypassed);
    void renderInstrument(float* out, int numSamples, const juce::MidiBuffer& midi, int midiOffset);
    void forwardParameters();
    void logError(const juce::String& message);

    std::unique_ptr<Instrument> instrument_;
    juce::AudioProcessorValueTreeState parameters_;
    std::array<std::atomic<float>*, kParameterCount> raw_{};
    std::array<float, kParameterCount> sent_{};
    std::atomic<float>* bypass_ = nullptr;
    bool prepared_ = false;
    std::atomic<bool> resetRequested_{false};
    bool silentAfterBypass_ = false;

    static constexpr int kEventCapacity = 1024;
    std::vector<InstrumentEvent> events_;
    std::vector<float> scratch_;

    std::vector<Preset> presets_;
    std::vector<juce::String> presetNames_;
    int currentProgram_ = 0;
    std::array<std::optional<PlayabilityMap>, kStringCount> maps_;

    juce::String lastStateError_;
    juce::String instrumentError_;

    JUCE_DECLARE_NON_COPYABLE_WITH_LEAK_DETECTOR(ArcoAudioProcessor)
};

} // namespace arco::plugin
