#pragma once
// The bow as the player commands it (paper section "Bow Forces"): force at the frog, transmitted to
// the contact as F_N = alpha(s) F_frog with alpha(s) = 1 - (1 - alpha_tip) s, and the stroke
// position s in [0, 1] advancing by v_b dt / L_bow. This is the one place alpha(s) is written.

#include <algorithm>

#include "physics/StringTable.h"

namespace arco {

struct BowStroke {
    double position = 0.0;        // s: 0 at the frog, 1 at the tip
    double alphaTip = 0.5;        // transmission factor at the tip
    double bowLength = kBowLength;

    // alpha(s) for a bow whose tip transmits alphaTip.
    static double transmission(double alphaTip, double s) { return 1.0 - (1.0 - alphaTip) * s; }
    double transmissionAt(double s) const { return transmission(alphaTip, s); }
    double transmission() const { return transmissionAt(position); }
    double contactForce(double frogForce) const { return transmission() * frogForce; }
    void advance(double bowSpeed, double dt) { position = std::min(1.0, position + bowSpeed * dt / bowLength); }
    bool atTip() const { return position >= 1.0; }
};

} // namespace arco
