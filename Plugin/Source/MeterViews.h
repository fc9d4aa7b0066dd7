#pragma once
// The editor's live views. Each is drawn from plain values the editor's timer hands it (the
// instrument's meters, read on the message thread), and scales its text with its own size.

#include <array>
#include <optional>

#include <juce_gui_basics/juce_gui_basics.h>

#include "control/PlayabilityMap.h"
#include "instrument/Meters.h"

namespace arco::plugin {

namespace colours {
inline const juce::Colour background{0xff15171c}, panel{0xff1f232b}, frame{0xff343a46}, text{0xffe6e8ec},
    dim{0xff8f97a6}, helmholtz{0xff4fc38a}, warning{0xffe0a040}, bad{0xffe0605a}, accent{0xff6cb4ff}, bow{0xffd9c28f};
}

juce::Colour regimeColour(Regime regime);
juce::String regimeLabel(Regime regime);
juce::String noteName(int midiNote);

// One string: eta against the ideal 1 - beta with the regime, the slip frequency, the frog force and
// bow speed, and the stroke position with its direction.
class StringPanel final : public juce::Component {
public:
    explicit StringPanel(int string);
    void update(const StringMeter& meter, double beta);
    void paint(juce::Graphics& g) override;

private:
    int string_;
    StringMeter meter_;
    double beta_ = 0.1;
};

// The output's cepstral peak prominence (nepers) and peak level.
class CppMeter final : public juce::Component {
public:
    CppMeter();
    void update(double cpp, double peak);
    void paint(juce::Graphics& g) override;

private:
    double cpp_ = 0.0, peak_ = 0.0, held_ = 0.0;
};

// The playability map of the sounding string (Helmholtz cells shaded by their stick fraction), with
// the live command point (contact force, bow speed) and its recent trail: the paper's trajectory
// figure, live.
class MapView final : public juce::Component {
public:
    explicit MapView(const std::array<std::optional<PlayabilityMap>, kStringCount>& maps);
    void update(int string, double contactForce, double bowSpeed, bool bowed);
    void paint(juce::Graphics& g) override;

private:
    const std::array<std::optional<PlayabilityMap>, kStringCount>& maps_;
    std::array<juce::Image, kStringCount> images_;
    int string_ = 2;
    static constexpr int kTrail = 90;
    std::array<juce::Point<float>, kTrail> trail_{};
    int trailCount_ = 0, trailHead_ = 0;
    bool bowed_ = false;
};

} // namespace arco::plugin
