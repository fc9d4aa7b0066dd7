#include "MeterViews.h"

#include <cmath>

#include <juce_audio_basics/juce_audio_basics.h>

namespace arco::plugin {

namespace {

constexpr const char* kStringNames[kStringCount] = {"G", "D", "A", "E"};

float textScale(const juce::Component& c) { return juce::jmax(0.6f, juce::jmin(c.getWidth() / 175.0f, c.getHeight() / 330.0f)); }

void drawBar(juce::Graphics& g, juce::Rectangle<float> r, double fraction, juce::Colour colour)
{
    g.setColour(colours::background);
    g.fillRoundedRectangle(r, r.getHeight() * 0.25f);
    const auto f = static_cast<float>(juce::jlimit(0.0, 1.0, std::isfinite(fraction) ? fraction : 0.0));
    g.setColour(colour);
    g.fillRoundedRectangle(r.withWidth(r.getWidth() * f), r.getHeight() * 0.25f);
}

} // namespace

juce::Colour regimeColour(Regime regime)
{
    switch (regime) {
    case Regime::Helmholtz: return colours::helmholtz;
    case Regime::MultipleSlipping:
    case Regime::Subharmonic: return colours::warning;
    case Regime::Raucous:
    case Regime::Sticking:
    case Regime::Slipping: return colours::bad;
    }
    return colours::dim;
}

juce::String regimeLabel(Regime regime)
{
    switch (regime) {
    case Regime::Helmholtz: return "Helmholtz";
    case Regime::MultipleSlipping: return "multiple slipping";
    case Regime::Raucous: return "raucous";
    case Regime::Subharmonic: return "sub-harmonic";
    case Regime::Sticking: return "sticking";
    case Regime::Slipping: return "slipping";
    }
    return "?";
}

juce::String noteName(int midiNote)
{
    if (midiNote < 0)
        return "-";
    return juce::MidiMessage::getMidiNoteName(midiNote, true, true, 4);
}

StringPanel::StringPanel(int string) : string_(string)
{
    setTitle(juce::String(kStringNames[string]) + " string meters");
    setDescription("Stick fraction against the ideal 1 - beta, regime, slip frequency, frog force, bow speed and stroke "
                   "position of the " + juce::String(kStringNames[string]) + " string");
    setOpaque(true);
}

void StringPanel::update(const StringMeter& meter, double beta)
{
    meter_ = meter;
    beta_ = beta;
    repaint();
}

void StringPanel::paint(juce::Graphics& g)
{
    g.fillAll(colours::background);
    auto area = getLocalBounds().toFloat().reduced(3.0f);
    g.setColour(colours::panel);
    g.fillRoundedRectangle(area, 6.0f);
    g.setColour(meter_.bowed ? colours::bow : colours::frame);
    g.drawRoundedRectangle(area, 6.0f, meter_.bowed ? 2.0f : 1.0f);
    area = area.reduced(area.getWidth() * 0.06f, 6.0f);

    const float s = textScale(*this);
    const float row = area.getHeight() / 11.0f;
    auto next = [&](float rows = 1.0f) { return area.removeFromTop(row * rows); };
    auto font = [&](float size, bool bold = false) { g.setFont(juce::Font(size * s, bold ? juce::Font::bold : juce::Font::plain)); };

    // Header: string, note, state.
    auto header = next(1.4f);
    font(22.0f, true);
    g.setColour(colours::text);
    g.drawText(kStringNames[string_], header, juce::Justification::centredLeft);
    font(14.0f);
    const juce::String state = meter_.bowed ? "bowed" : meter_.sounding ? "ringing" : "at rest";
    g.setColour(meter_.bowed ? colours::bow : colours::dim);
    g.drawText(noteName(meter_.note) + "  " + state, header, juce::Justification::centredRight);

    const bool live = meter_.bowed || meter_.sounding;
    const juce::Colour valueColour = live ? colours::text : colours::dim;

    // eta against the ideal 1 - beta, and the regime.
    const double ideal = 1.0 - beta_;
    font(12.5f);
    g.setColour(colours::dim);
    const auto etaLabel = next();
    g.drawText(juce::CharPointer_UTF8("stick fraction \xce\xb7"), etaLabel, juce::Justification::bottomLeft);
    font(13.5f, true);
    g.setColour(live ? regimeColour(meter_.regime) : colours::dim);
    g.drawText(live ? regimeLabel(meter_.regime) : juce::String("-"), etaLabel, juce::Justification::bottomRight);
    auto bar = next(0.8f).reduced(0.0f, row * 0.12f);
    drawBar(g, bar, meter_.stickFraction, live ? regimeColour(meter_.regime) : colours::frame);
    const float idealX = bar.getX() + bar.getWidth() * static_cast<float>(ideal);
    g.setColour(colours::text);
    g.drawLine(idealX, bar.getY() - 3.0f, idealX, bar.getBottom() + 3.0f, 2.0f);
    auto etaText = next();
    font(13.5f);
    g.setColour(valueColour);
    g.drawText(juce::String(meter_.stickFraction, 3) + " / ideal " + juce::String(ideal, 3), etaText,
               juce::Justification::centredLeft);

    // Slip frequency against the nominal pitch.
    font(12.5f);
    g.setColour(colours::dim);
    g.drawText("slip frequency", next(), juce::Justification::bottomLeft);
    font(13.5f);
    g.setColour(valueColour);
    const auto slipRow = next();
    g.drawText(std::isfinite(meter_.slipFrequency) && meter_.slipFrequency > 0.0 ? juce::String(meter_.slipFrequency, 1) + " Hz"
                                                                                 : juce::String("- Hz"),
               slipRow, juce::Justification::centredLeft);
    g.setColour(colours::dim);
    g.drawText(meter_.pitchHz > 0.0 ? "of " + juce::String(meter_.pitchHz, 1) + " Hz" : juce::String(), slipRow,
               juce::Justification::centredRight);

    // Frog force and bow speed.
    auto labelled = [&](const juce::String& label, const juce::String& value, double fraction, juce::Colour colour) {
        auto line = next();
        font(12.5f);
        g.setColour(colours::dim);
        g.drawText(label, line, juce::Justification::bottomLeft);
        g.setColour(valueColour);
        g.drawText(value, line, juce::Justification::bottomRight);
        drawBar(g, next(0.6f).reduced(0.0f, row * 0.1f), fraction, live ? colour : colours::frame);
    };
    labelled("frog force", juce::String(meter_.frogForce, 2) + " N", meter_.frogForce / 4.0, colours::accent);
    labelled("bow speed", juce::String(meter_.bowSpeed, 3) + " m/s", meter_.bowSpeed / 0.42, colours::accent);

    // Stroke position, frog to tip, with the direction.
    auto line = next();
    font(12.5f);
    g.setColour(colours::dim);
    g.drawText("frog", line, juce::Justification::bottomLeft);
    g.drawText("tip", line, juce::Justification::bottomRight);
    g.setColour(valueColour);
    g.drawText(meter_.direction > 0 ? juce::String(juce::CharPointer_UTF8("down-bow \xe2\x86\x92"))
                                  : juce::String(juce::CharPointer_UTF8("\xe2\x86\x90 up-bow")),
               line, juce::Justification::centredBottom);
    auto stroke = next(0.9f).reduced(0.0f, row * 0.2f);
    g.setColour(colours::background);
    g.fillRoundedRectangle(stroke, stroke.getHeight() * 0.3f);
    const float x = stroke.getX() + stroke.getWidth() * static_cast<float>(juce::jlimit(0.0, 1.0, meter_.strokePosition));
    const float h = stroke.getHeight();
    juce::Path arrow;
    const float d = static_cast<float>(meter_.direction > 0 ? 1 : -1);
    arrow.addTriangle(x + d * h * 0.9f, stroke.getCentreY(), x - d * h * 0.3f, stroke.getY() - h * 0.35f, x - d * h * 0.3f,
                      stroke.getBottom() + h * 0.35f);
    g.setColour(live ? colours::bow : colours::frame);
    g.fillPath(arrow);
}

CppMeter::CppMeter()
{
    setTitle("Output CPP meter");
    setDescription("Cepstral peak prominence of the raw bridge force (nepers) and the output peak level");
}

void CppMeter::update(double cpp, double peak)
{
    cpp_ = std::isfinite(cpp) ? cpp : 0.0;
    peak_ = std::isfinite(peak) ? peak : 0.0;
    held_ = std::max(held_ * 0.97, peak_);
    repaint();
}

void CppMeter::paint(juce::Graphics& g)
{
    auto area = getLocalBounds().toFloat().reduced(3.0f);
    g.setColour(colours::panel);
    g.fillRoundedRectangle(area, 6.0f);
    area = area.reduced(10.0f, 4.0f);
    const float s = juce::jmax(0.6f, area.getHeight() / 26.0f);
    g.setFont(juce::Font(13.0f * s));
    auto label = area.removeFromLeft(area.getWidth() * 0.16f);
    g.setColour(colours::dim);
    g.drawText("output CPP", label, juce::Justification::centredLeft);
    auto level = area.removeFromRight(area.getWidth() * 0.28f);
    auto value = area.removeFromRight(area.getWidth() * 0.2f);
    g.setColour(colours::text);
    g.drawText(juce::String(cpp_, 2) + " Np", value, juce::Justification::centred);

    // 0 .. 2 nepers; the shipped string's Helmholtz motion sits near 1.1-1.2, a bow that never grips near 0.2.
    auto bar = area.reduced(0.0f, area.getHeight() * 0.3f);
    drawBar(g, bar, cpp_ / 2.0, cpp_ > 0.6 ? colours::helmholtz : colours::warning);
    g.setColour(colours::dim);
    for (double mark : {0.18, 1.2}) {
        const float x = bar.getX() + bar.getWidth() * static_cast<float>(mark / 2.0);
        g.drawLine(x, bar.getY() - 2.0f, x, bar.getBottom() + 2.0f, 1.0f);
    }

    const double db = held_ > 1e-9 ? 20.0 * std::log10(held_) : -180.0;
    g.setColour(held_ >= 1.0 ? colours::bad : colours::text);
    g.drawText("peak " + (db > -120.0 ? juce::String(db, 1) + " dBFS" : juce::String("-inf")), level,
               juce::Justification::centredRight);
}

MapView::MapView(const std::array<std::optional<PlayabilityMap>, kStringCount>& maps) : maps_(maps)
{
    setTitle("Playability map");
    setDescription("Helmholtz region of the sounding string over contact force and bow speed, with the live command point");
    for (int k = 0; k < kStringCount; ++k) {
        const auto& map = maps_[static_cast<std::size_t>(k)];
        if (!map)
            continue;
        juce::Image image(juce::Image::ARGB, map->grid.forces, map->grid.speeds, true);
        for (int i = 0; i < map->grid.forces; ++i)
            for (int j = 0; j < map->grid.speeds; ++j) {
                const MapCell& cell = map->at(i, j);
                juce::Colour c = colours::background;
                if (cell.regime == Regime::Helmholtz)
                    c = colours::helmholtz.withMultipliedBrightness(static_cast<float>(0.55 + 0.45 * cell.stickFraction));
                else if (cell.regime != Regime::Sticking && cell.regime != Regime::Slipping)
                    c = colours::frame;
                image.setPixelAt(i, map->grid.speeds - 1 - j, c);  // speed upwards
            }
        images_[static_cast<std::size_t>(k)] = image;
    }
}

void MapView::update(int string, double contactForce, double bowSpeed, bool bowed)
{
    if (string != string_) {
        string_ = string;
        trailCount_ = 0;
    }
    bowed_ = bowed;
    const auto& map = maps_[static_cast<std::size_t>(string_)];
    if (map && bowed && std::isfinite(contactForce) && std::isfinite(bowSpeed)) {
        const MapGrid& grid = map->grid;
        const float fx = static_cast<float>((contactForce - grid.forceMin) / (grid.forceMax - grid.forceMin));
        const float fy = static_cast<float>((bowSpeed - grid.speedMin) / (grid.speedMax - grid.speedMin));
        trail_[static_cast<std::size_t>(trailHead_)] = {fx, fy};
        trailHead_ = (trailHead_ + 1) % kTrail;
        trailCount_ = std::min(trailCount_ + 1, kTrail);
    }
    repaint();
}

void MapView::paint(juce::Graphics& g)
{
    auto area = getLocalBounds().toFloat().reduced(3.0f);
    g.setColour(colours::panel);
    g.fillRoundedRectangle(area, 6.0f);
    area = area.reduced(8.0f);
    const float s = juce::jmax(0.6f, juce::jmin(area.getWidth(), area.getHeight()) / 300.0f);
    g.setFont(juce::Font(13.0f * s, juce::Font::bold));
    g.setColour(colours::text);
    g.drawText(juce::String(kStringNames[string_]) + " string: playability (seconds map)", area.removeFromTop(18.0f * s),
               juce::Justification::centredLeft);
    // Legend, one row under the title.
    {
        g.setFont(juce::Font(11.0f * s));
        auto legend = area.removeFromTop(16.0f * s);
        const std::pair<juce::Colour, juce::String> entries[] = {
            {colours::helmholtz, juce::String(juce::CharPointer_UTF8("Helmholtz (brighter: higher \xce\xb7)"))},
            {colours::frame, "other regimes"},
            {colours::background, "sticks or slips"}};
        for (const auto& [colour, text] : entries) {
            const float width = juce::jmin(legend.getWidth(), g.getCurrentFont().getStringWidthFloat(text) + 22.0f * s);
            auto item = legend.removeFromLeft(width);
            g.setColour(colour);
            g.fillRect(item.removeFromLeft(12.0f * s).reduced(1.5f * s));
            g.setColour(colours::frame);
            g.drawRect(item.getX() - 12.0f * s + 1.5f * s, item.getY() + 1.5f * s, 9.0f * s, item.getHeight() - 3.0f * s, 1.0f);
            g.setColour(colours::dim);
            g.drawText(text, item.withTrimmedLeft(4.0f * s), juce::Justification::centredLeft);
        }
    }
    g.setFont(juce::Font(11.5f * s));
    auto xAxis = area.removeFromBottom(16.0f * s);
    auto yAxis = area.removeFromLeft(16.0f * s);
    const float side = juce::jmin(area.getWidth(), area.getHeight());
    auto plot = area.withSizeKeepingCentre(side, side);
    xAxis = xAxis.withX(plot.getX()).withWidth(plot.getWidth());
    g.setColour(colours::dim);
    g.drawText("0.05", xAxis, juce::Justification::centredLeft);
    g.drawText("contact force (N)", xAxis, juce::Justification::centred);
    g.drawText("4", xAxis, juce::Justification::centredRight);
    {
        juce::Graphics::ScopedSaveState save(g);
        g.addTransform(juce::AffineTransform::rotation(-juce::MathConstants<float>::halfPi, yAxis.getCentreX(), plot.getCentreY()));
        const juce::Rectangle<float> label(yAxis.getCentreX() - plot.getHeight() / 2, plot.getCentreY() - yAxis.getWidth() / 2,
                                           plot.getHeight(), yAxis.getWidth());
        g.drawText("bow speed (m/s)", label, juce::Justification::centred);
        g.drawText("0.02", label, juce::Justification::centredLeft);
        g.drawText("0.42", label, juce::Justification::centredRight);
    }

    const juce::Image& image = images_[static_cast<std::size_t>(string_)];
    if (image.isNull()) {
        g.drawText("map not found", plot, juce::Justification::centred);
        return;
    }
    {
        juce::Graphics::ScopedSaveState save(g);
        g.setImageResamplingQuality(juce::Graphics::lowResamplingQuality);
        g.drawImage(image, plot, juce::RectanglePlacement::stretchToFit);
    }
    g.setColour(colours::frame);
    g.drawRect(plot, 1.0f);

    // Each cell's centre is at (i + 0.5) / n of the plot: the grid's first value sits half a cell in.
    const MapGrid& grid = maps_[static_cast<std::size_t>(string_)]->grid;
    auto toPlot = [&](juce::Point<float> f) {
        const float u = (f.x * static_cast<float>(grid.forces - 1) + 0.5f) / static_cast<float>(grid.forces);
        const float v = (f.y * static_cast<float>(grid.speeds - 1) + 0.5f) / static_cast<float>(grid.speeds);
        return juce::Point<float>(plot.getX() + plot.getWidth() * juce::jlimit(0.0f, 1.0f, u),
                                  plot.getBottom() - plot.getHeight() * juce::jlimit(0.0f, 1.0f, v));
    };
    if (trailCount_ > 1) {
        juce::Path path;
        for (int k = 0; k < trailCount_; ++k) {
            const int index = (trailHead_ - trailCount_ + k + kTrail) % kTrail;
            const auto p = toPlot(trail_[static_cast<std::size_t>(index)]);
            if (k == 0)
                path.startNewSubPath(p);
            else
                path.lineTo(p);
        }
        g.setColour(colours::bow.withAlpha(0.6f));
        g.strokePath(path, juce::PathStrokeType(1.5f * s));
    }
    if (trailCount_ > 0) {
        const auto p = toPlot(trail_[static_cast<std::size_t>((trailHead_ - 1 + kTrail) % kTrail)]);
        const float r = 5.0f * s;
        g.setColour(bowed_ ? colours::bow : colours::dim);
        g.fillEllipse(p.x - r, p.y - r, 2 * r, 2 * r);
        g.setColour(colours::background);
        g.drawEllipse(p.x - r, p.y - r, 2 * r, 2 * r, 1.5f);
    }
}

} // namespace arco::plugin
