#include "PluginEditor.h"

#include "ParameterLayout.h"

namespace arco::plugin {

// A parameter's label and its slider or choice box, attached to the parameter.
struct ArcoEditor::Control final : juce::Component {
    Control(juce::AudioProcessorValueTreeState& state, const ParameterInfo& row) : info(row)
    {
        const juce::String key = parameterKey(row.id);
        const juce::String name = juce::String::fromUTF8(row.name.data(), static_cast<int>(row.name.size()));
        const juce::String unit = juce::String::fromUTF8(row.unit.data(), static_cast<int>(row.unit.size()));
        label.setText(name, juce::dontSendNotification);
        label.setColour(juce::Label::textColourId, colours::dim);
        label.setJustificationType(juce::Justification::bottomLeft);
        label.setInterceptsMouseClicks(false, false);
        addAndMakeVisible(label);
        const juce::String description = name + (unit.isNotEmpty() ? " (" + unit + ")" : juce::String()) + ", parameter '" + key + "'";
        if (row.discrete()) {
            box = std::make_unique<juce::ComboBox>(name);
            for (std::size_t k = 0; k < row.choices.size(); ++k)
                box->addItem(juce::String::fromUTF8(row.choices[k].data(), static_cast<int>(row.choices[k].size())),
                             static_cast<int>(k) + 1);
            box->setTitle(name);
            box->setDescription(description);
            addAndMakeVisible(*box);
            boxAttachment = std::make_unique<juce::AudioProcessorValueTreeState::ComboBoxAttachment>(state, key, *box);
        } else {
            slider = std::make_unique<juce::Slider>(juce::Slider::LinearHorizontal, juce::Slider::TextBoxRight);
            slider->setTitle(name);
            slider->setDescription(description);
            slider->setTooltip(description);
            addAndMakeVisible(*slider);
            sliderAttachment = std::make_unique<juce::AudioProcessorValueTreeState::SliderAttachment>(state, key, *slider);
            const ParameterInfo* p = &info;
            slider->textFromValueFunction = [p](double v) { return formatValue(*p, static_cast<float>(v)); };
            slider->valueFromTextFunction = [](const juce::String& text) { return text.getDoubleValue(); };
            slider->updateText();
        }
    }

    void resized() override
    {
        auto area = getLocalBounds();
        const float s = static_cast<float>(getHeight()) / 44.0f;
        label.setFont(juce::Font(juce::jmax(9.0f, 12.5f * s)));
        label.setBounds(area.removeFromTop(getHeight() * 2 / 5));
        if (slider) {
            slider->setTextBoxStyle(juce::Slider::TextBoxRight, false, juce::jmax(56, getWidth() * 2 / 5), area.getHeight());
            slider->setBounds(area);
        }
        if (box)
            box->setBounds(area.reduced(0, 1));
    }

    const ParameterInfo& info;
    juce::Label label;
    std::unique_ptr<juce::Slider> slider;
    std::unique_ptr<juce::ComboBox> box;
    std::unique_ptr<juce::AudioProcessorValueTreeState::SliderAttachment> sliderAttachment;
    std::unique_ptr<juce::AudioProcessorValueTreeState::ComboBoxAttachment> boxAttachment;
};

ArcoEditor::ArcoEditor(ArcoAudioProcessor& owner)
    : AudioProcessorEditor(owner), processor_(owner), map_(owner.maps())
{
    setLookAndFeel(&lookAndFeel_);
    setTitle("Arco");
    setDescription("Arco, a physically modelled bowed violin: live meters and parameters");
    lookAndFeel_.setColour(juce::ResizableWindow::backgroundColourId, colours::background);
    lookAndFeel_.setColour(juce::Slider::thumbColourId, colours::accent);
    lookAndFeel_.setColour(juce::Slider::trackColourId, colours::accent.withAlpha(0.5f));
    lookAndFeel_.setColour(juce::Slider::backgroundColourId, colours::panel);
    lookAndFeel_.setColour(juce::Slider::textBoxOutlineColourId, colours::frame);
    lookAndFeel_.setColour(juce::ComboBox::backgroundColourId, colours::panel);
    lookAndFeel_.setColour(juce::ComboBox::outlineColourId, colours::frame);

    title_.setText("Arco", juce::dontSendNotification);
    title_.setColour(juce::Label::textColourId, colours::text);
    title_.setTitle("Arco");
    addAndMakeVisible(title_);
    status_.setColour(juce::Label::textColourId, colours::dim);
    status_.setJustificationType(juce::Justification::centredRight);
    status_.setTitle("Status");
    addAndMakeVisible(status_);

    for (int k = 0; k < owner.getNumPrograms(); ++k)
        presets_.addItem(owner.getProgramName(k), k + 1);
    presets_.setSelectedId(owner.getCurrentProgram() + 1, juce::dontSendNotification);
    presets_.setTitle("Preset");
    presets_.setDescription("Factory preset (the plugin's programs)");
    presets_.onChange = [this] {
        if (const int id = presets_.getSelectedId(); id > 0)
            processor_.setCurrentProgram(id - 1);
    };
    addAndMakeVisible(presets_);

    bypass_.setTitle("Bypass");
    bypass_.setDescription("Bypass: silence, every bow lifted");
    bypass_.setColour(juce::ToggleButton::textColourId, colours::text);
    bypassAttachment_ = std::make_unique<juce::AudioProcessorValueTreeState::ButtonAttachment>(owner.parameters(), kBypassId, bypass_);
    addAndMakeVisible(bypass_);

    for (int k = 0; k < kStringCount; ++k) {
        strings_.push_back(std::make_unique<StringPanel>(k));
        addAndMakeVisible(*strings_.back());
    }
    addAndMakeVisible(cpp_);
    addAndMakeVisible(map_);
    for (const ParameterInfo& row : parameterTable()) {
        controls_.push_back(std::make_unique<Control>(owner.parameters(), row));
        addAndMakeVisible(*controls_.back());
    }

    setResizable(true, true);
    setResizeLimits(720, 470, 3300, 2160);
    setSize(kDefaultWidth, kDefaultHeight);
    refreshMeters();
    startTimerHz(30);
}

ArcoEditor::~ArcoEditor()
{
    stopTimer();
    setLookAndFeel(nullptr);
}

void ArcoEditor::paint(juce::Graphics& g) { g.fillAll(colours::background); }

void ArcoEditor::resized()
{
    const float s = juce::jmin(static_cast<float>(getWidth()) / kDefaultWidth, static_cast<float>(getHeight()) / kDefaultHeight);
    const int pad = juce::roundToInt(8.0f * s);
    auto area = getLocalBounds().reduced(pad);

    auto header = area.removeFromTop(juce::roundToInt(40.0f * s));
    title_.setFont(juce::Font(26.0f * s, juce::Font::bold));
    title_.setBounds(header.removeFromLeft(juce::roundToInt(110.0f * s)));
    presets_.setBounds(header.removeFromLeft(juce::roundToInt(240.0f * s)).reduced(0, juce::roundToInt(6.0f * s)));
    header.removeFromLeft(pad);
    bypass_.setBounds(header.removeFromLeft(juce::roundToInt(110.0f * s)));
    status_.setFont(juce::Font(13.0f * s));
    status_.setBounds(header);

    auto controls = area.removeFromBottom(juce::roundToInt(area.getHeight() * 0.34f));
    auto cpp = area.removeFromBottom(juce::roundToInt(40.0f * s));
    cpp_.setBounds(cpp);
    auto meters = area;
    map_.setBounds(meters.removeFromRight(juce::jmin(meters.getHeight() + juce::roundToInt(20 * s), meters.getWidth() / 3)));
    const int w = meters.getWidth() / kStringCount;
    for (auto& panel : strings_)
        panel->setBounds(meters.removeFromLeft(w));

    // Six columns since the tuning's fourteen controls (intonation, A4, a cents offset per pitch class).
    constexpr int kColumns = 6;
    const int rows = (static_cast<int>(controls_.size()) + kColumns - 1) / kColumns;
    controls.removeFromTop(pad);
    const int cw = controls.getWidth() / kColumns, ch = controls.getHeight() / rows;
    for (std::size_t k = 0; k < controls_.size(); ++k) {
        const int column = static_cast<int>(k) % kColumns, row = static_cast<int>(k) / kColumns;
        controls_[k]->setBounds(controls.getX() + column * cw, controls.getY() + row * ch, cw - pad, ch - pad / 2);
    }
}

void ArcoEditor::refreshMeters()
{
    InstrumentMeters meters;
    const bool fresh = processor_.readMeters(meters);
    const double beta = processor_.parameters().getRawParameterValue("beta")->load();
    for (int k = 0; k < kStringCount; ++k)
        strings_[static_cast<std::size_t>(k)]->update(meters.strings[static_cast<std::size_t>(k)], beta);

    // The sounding string: the one bowed hardest now; otherwise the last one that was.
    double strongest = -1.0;
    for (int k = 0; k < kStringCount; ++k) {
        const StringMeter& m = meters.strings[static_cast<std::size_t>(k)];
        if (m.bowed && m.contactForce > strongest) {
            strongest = m.contactForce;
            soundingString_ = k;
        }
    }
    const StringMeter& sounding = meters.strings[static_cast<std::size_t>(soundingString_)];
    if (fresh || meters.samplesProcessed != lastSamples_)
        map_.update(soundingString_, sounding.contactForce, sounding.bowSpeed, sounding.bowed);
    cpp_.update(meters.cepstralPeakProminence, meters.peak);
    lastSamples_ = meters.samplesProcessed;

    juce::String status;
    if (processor_.instrumentError().isNotEmpty())
        status = processor_.instrumentError();
    else if (processor_.parameters().getRawParameterValue(kBypassId)->load() >= 0.5f)
        status = "bypassed";
    else if (processor_.getSampleRate() > 0.0)
        status = juce::String(processor_.getSampleRate() / 1000.0, 1) + " kHz, " + juce::String(processor_.getBlockSize()) +
                 "-sample blocks";
    status_.setText(status, juce::dontSendNotification);
    // A program chosen by the host shows here too.
    if (presets_.getSelectedId() != processor_.getCurrentProgram() + 1)
        presets_.setSelectedId(processor_.getCurrentProgram() + 1, juce::dontSendNotification);
}

} // namespace arco::plugin
