#pragma once
// A player who hears the note sound an octave up presses the bow into the string until it speaks.
//
// Near the bridge at a light force (sul ponticello, pp) a re-bowed string can settle into two
// equal slips a period: a stable, periodic motion heard an octave above the note, which the learned
// bow holds for as long as the note lasts (E5 at velocity 10 under sul-ponticello: +1200 c for
// over a second, while the steps' force creeps up 0.01 N a step). More force per bow speed is what
// ends it (Schelleng's minimum force is that of the second slip). The ear (instrument/Intonation.h)
// tells the octave from the two unequal slips of a soft attack near the bridge, heard at the note's
// pitch (Intonation::kOctaveAperiodicity): each control step that ends heard an octave up is
// pressed, a factor of (1 + press) on the learned frog force, and the press is let go at the first
// step heard at the note. At the default 0.5 that E5 speaks in 97 ms (held presses of 0.1: 178,
// 0.2: 142, 0.3: 132 ms), one press of 0.86 -> 1.30 N. A press never happens where the ear hears
// the note itself, so every other attack is bit-identical with it. press 0 leaves the learned bow
// as it is.

namespace arco {

class OctavePress {
public:
    // After each control step of a held stroke: the factor on the learned frog force (1: none).
    double afterStep(bool octaveHeard, double press)
    {
        if (press > 0.0 && octaveHeard) {
            pressed_ *= 1.0 + press;
            return 1.0 + press;
        }
        const double release = 1.0 / pressed_;
        pressed_ = 1.0;
        return release;
    }
    void reset() { pressed_ = 1.0; }

private:
    double pressed_ = 1.0;  // the press held now, as a factor on the learned force
};

} // namespace arco
