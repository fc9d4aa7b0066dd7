// arco_editor_snapshot: renders the plugin's editor, headless, to a PNG (docs/figures/editor.png).
// It plays a phrase through the same processor a host loads (a double stop D4 + A4 with vibrato,
// then E5 alone), handing the editor the meters as its timer would, and snapshots it.
//
//   arco_editor_snapshot [out.png] [width height]

#include <cstdio>
#include <cstdlib>

#include <juce_audio_processors/juce_audio_processors.h>
#include <juce_gui_basics/juce_gui_basics.h>

#include "PluginEditor.h"
#include "PluginProcessor.h"

int main(int argc, char** argv)
{
    const juce::ScopedJuceInitialiser_GUI gui;
    const juce::File out = juce::File::getCurrentWorkingDirectory().getChildFile(argc > 1 ? argv[1] : "arco-editor.png");
    const int width = argc > 3 ? std::atoi(argv[2]) : arco::plugin::ArcoEditor::kDefaultWidth;
    const int height = argc > 3 ? std::atoi(argv[3]) : arco::plugin::ArcoEditor::kDefaultHeight;

    arco::plugin::ArcoAudioProcessor processor;
    constexpr double kRate = 48000.0;
    constexpr int kBlock = 256;
    processor.setRateAndBufferSizeDetails(kRate, kBlock);  // as a host's wrapper does
    processor.prepareToPlay(kRate, kBlock);
    processor.parameters().getParameter("vibrato_depth")->setValueNotifyingHost(
        processor.parameters().getParameter("vibrato_depth")->convertTo0to1(20.0f));

    std::unique_ptr<juce::AudioProcessorEditor> editor(processor.createEditorIfNeeded());
    auto* arcoEditor = dynamic_cast<arco::plugin::ArcoEditor*>(editor.get());
    editor->setSize(width, height);

    juce::AudioBuffer<float> buffer(2, kBlock);
    juce::MidiBuffer midi;
    const auto blocks = static_cast<int>(1.6 * kRate / kBlock);
    for (int b = 0; b < blocks; ++b) {
        midi.clear();
        if (b == 0) {
            midi.addEvent(juce::MidiMessage::noteOn(1, 62, 0.8f), 0);
            midi.addEvent(juce::MidiMessage::noteOn(1, 69, 0.8f), 0);
        }
        processor.processBlock(buffer, midi);
        if (b % 6 == 0)  // ~30 Hz, as the editor's timer
            arcoEditor->refreshMeters();
    }
    arcoEditor->refreshMeters();

    const juce::Image image = editor->createComponentSnapshot(editor->getLocalBounds(), true, 1.0f);
    out.deleteFile();
    juce::FileOutputStream stream(out);
    juce::PNGImageFormat png;
    if (!stream.openedOk() || !png.writeImageToStream(image, stream)) {
        std::fprintf(stderr, "arco_editor_snapshot: cannot write %s\n", out.getFullPathName().toRawUTF8());
        return 1;
    }
    std::printf("%s (%d x %d)\n", out.getFullPathName().toRawUTF8(), image.getWidth(), image.getHeight());
    editor.reset();
    return 0;
}
