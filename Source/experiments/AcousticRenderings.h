#pragma once
// The recordings the paper's "Acoustic Assessment" scores: the bridge force of a bow stroke, which
// is what drives the body (the body itself is not in these recordings).
//
// Table "cpp" drives one operating point six ways, all from the band start on the open string:
//   lookup           the map lookup (the teacher)
//   network          a trained network, full feedback
//   network_contact  the same under the contact disturbance
//   nocontrol        the start commands held for the whole stroke
//   frozen           the network with its string-state inputs r, eta, Delta f, Delta A frozen
//   frozen_contact   frozen, under the contact disturbance
// The contact disturbance is the paper's Table "contactdist" at its strongest level: the limiting
// friction drops to 40 % of its value at mid-stroke and stays there (a persistent change of
// condition, invisible in the commands).

#include <array>
#include <string_view>
#include <vector>

#include "experiments/RobustnessShared.h"
#include "control/BowController.h"
#include "control/Episode.h"
#include "physics/BowedString.h"
#include "simulation/Render.h"

namespace arco {

enum class AcousticCondition { Lookup, Network, NetworkContact, NoControl, Frozen, FrozenContact };

inline constexpr std::array<AcousticCondition, 6> kAcousticConditions{
    AcousticCondition::Lookup,     AcousticCondition::Network, AcousticCondition::NetworkContact,
    AcousticCondition::NoControl,  AcousticCondition::Frozen,  AcousticCondition::FrozenContact};

// lookup, network, network_contact, nocontrol, frozen, frozen_contact
std::string_view acousticConditionId(AcousticCondition c);
// "Map lookup", "Trained network", ... (the paper's row names)
std::string_view acousticConditionName(AcousticCondition c);
// Whether the condition runs a trained network (four of the six).
bool usesNetwork(AcousticCondition c);
bool contactDisturbed(AcousticCondition c);

// The paper's strongest reduction of the friction characteristic, from mid-stroke to the end: the
// contact disturbance of Table "cpp" (ContactDisturbance is shared with `arco reproduce contact`).
inline constexpr ContactDisturbance kAcousticContactDisturbance{0.40, 0.5};

struct RenderedStroke {
    double sampleRate = 0.0;
    std::vector<double> bridgeForce;  // N, every sample of the stroke
    EpisodeRecord episode;
    double disturbanceSeconds = -1.0; // when the friction dropped; < 0 without a disturbance
};

// One stroke from the band start under `controller` (already wrapped for the frozen conditions),
// with the contact disturbance when `disturbance` is given. The episode is scored exactly as
// runEpisode scores it; the stroke ends at s >= 0.98 or the step limit.
RenderedStroke renderBandStroke(const BowedStringSetup& setup, BowController& controller,
                                const ContactDisturbance* disturbance, const ControlSettings& control = {});

// A held note at a fixed contact force and bow speed (the map's own commands, no stroke profile),
// as long as a stroke at that speed would take, at most the episode's step limit.
Trace renderFixedCommands(const BowedStringSetup& setup, double contactForce, double bowSpeed,
                          const ControlSettings& control = {});

} // namespace arco
