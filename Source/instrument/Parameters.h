#pragma once
// Every parameter of the instrument, with its range, unit and default: one table that the plugin,
// the presets, the renderer's score and the docs all read. The ids and keys are stable: new
// parameters are only ever appended.

#include <array>
#include <span>
#include <string_view>

namespace arco {

enum class ParameterId : int {
    Controller,        // which controller bows: gru, mlp, lookup, manual
    ControllerAmount,  // blend of the learned command with the manual one (1 = learned only)
    ManualFrogForce,   // N
    ManualBowSpeed,    // m/s
    Beta,              // bow position / sounding length (applies from the next stroke: the bow sits on a grid node)
    AlphaTip,          // force transmission at the tip
    Rosin,             // friction scale of the Stribeck part
    Expression,        // dynamic (CC11, CC2): scales bow speed and force together
    VibratoDepth,      // cents (CC1 sets it)
    VibratoRate,       // Hz
    BendRange,         // semitones for a full pitch bend
    StringSelect,      // auto, G, D, A, E
    BodyAmount,        // 0 = raw bridge force, 1 = through the violin body
    OutputGain,        // dB
    StrokeMode,        // detached notes: each a down-bow from the frog, or alternating bows
    ReleaseTime,       // ms for the bow to lift after note-off
    Intonation,        // 0 = the raw string's pitch (integer-period locking), 1 = the ear corrects it (docs/intonation.md)
    TuningA4,          // Hz, the A4 that the notes' targets are tuned to
    CentsC,            // per pitch class: cents added to the 12-TET target (a temperament), C ...
    CentsCSharp,
    CentsD,
    CentsDSharp,
    CentsE,
    CentsF,
    CentsFSharp,
    CentsG,
    CentsGSharp,
    CentsA,
    CentsASharp,
    CentsB,            // ... B
    BowNoise,          // depth of the hair's friction texture (instrument/HairTexture.h); 0 = the paper's noiseless bow
    // The left hand and the articulations (docs/instrument.md, "The left hand")
    PortamentoVelocity,  // an overlapping note softer than this MIDI velocity glides the finger; 0 = no portamento
    PortamentoTime,      // ms for a glide (CC5)
    VibratoFadeIn,       // ms for the vibrato to grow to its depth after the attack or a glide
    VibratoVariation,    // 0..1: how far each vibrato cycle's rate and depth wander
    Articulation,        // arco, pizzicato, harmonic octave, harmonic twelfth (keyswitches F1..G#1, CC17)
    PizzicatoPosition,   // where the finger plucks, as a fraction of the sounding length from the bridge
    PizzicatoWidth,      // the plucking finger's width, as a fraction of the sounding length
    Humanise,            // 0..1: seeded variation of each note's bow force, speed and finger
    Sordino,             // g: a mute's mass on the bridge (0 = none)
    StereoWidth,         // 0 = mono on both channels; 1 = two microphones' bodies (ViolinBody.h)
    Mpe,               // MIDI Polyphonic Expression, lower zone: each member channel's note, bend, pressure, CC74 on its string (midi/MidiExpression.h)
    MpeBendRange,      // semitones for a full pitch bend on an MPE member channel
    PressureTarget,    // what channel pressure moves: off, expression, vibrato depth
    PolyPressureTarget,  // what polyphonic aftertouch moves (on the string holding the note)
    // Dynamics as a player makes them (docs/dynamics.md)
    ExpressionRange,     // dB of bow speed between expression 0 and 1 (0: expression does nothing)
    ExpressionPress,     // how much faster than the bow speed the force grows with expression (0: together)
    Sympathetic,       // 0..1: the strings at rest ring with the bridge (instrument/SympatheticStrings.h); 0 = uncoupled, the paper's
    ExpressionBow,     // how much farther from the bridge expression 0 bows: beta x (1 + this)^(1 - expression); 0 = beta stays
    RosinCompensation, // 0..1: the learned bow presses harder on less rosin, force x rosin^-c (docs/instrument.md); 0 = as commanded
    RibbonEdge,        // share of the bow force on the hair ribbon's far edge, the next grid node (docs/instrument.md); 0 = the paper's point contact
    FingerLift,        // ms after a note starts on another string that a ringing stopped note's finger lifts and mutes it; 0 = the finger stays
    OctavePress,       // the learned bow's force x (1 + this) a control step while the note is heard an octave up (OctavePress.h); 0 = as learned
    AttackBite,        // the extra share of force a soft attack presses with for its first steps (docs/instrument.md); 0 = the attack mapping's force
    Count
};

inline constexpr int kParameterCount = static_cast<int>(ParameterId::Count);

struct ParameterInfo {
    ParameterId id;
    std::string_view key;     // stable id for presets, scores and the plugin ("controller_amount")
    std::string_view name;    // for people ("Controller amount")
    std::string_view unit;    // "N", "m/s", "dB", "" ...
    double minimum, maximum, defaultValue;
    std::span<const std::string_view> choices;  // discrete parameters: value = index into choices
    double rampSeconds;       // how long a change takes to arrive (0: applies at the next stroke or at once)

    bool discrete() const { return !choices.empty(); }
};

enum class ControllerKind : int { Gru, Mlp, Lookup, Manual };
enum class StringChoice : int { Auto, G, D, A, E };
enum class StrokeModeKind : int { DownBowFromFrog, Alternate };
enum class ArticulationKind : int { Arco, Pizzicato, HarmonicOctave, HarmonicTwelfth };
// Auto (the default): MPE member channels' pressure is their string's expression, any other
// pressure (a keyboard's aftertouch, the MPE master's, polyphonic aftertouch) adds vibrato depth.
enum class PressureTargetKind : int { Off, Expression, VibratoDepth, Auto };

const std::array<ParameterInfo, kParameterCount>& parameterTable();
const ParameterInfo& parameterInfo(ParameterId id);
// Looks a parameter up by key; returns nullptr when there is none.
const ParameterInfo* findParameter(std::string_view key);
// The per-pitch-class cents offset parameter of a MIDI note.
inline ParameterId centsParameterFor(int midiNote)
{
    return static_cast<ParameterId>(static_cast<int>(ParameterId::CentsC) + ((midiNote % 12) + 12) % 12);
}
inline constexpr int kPitchClasses = 12;

// Clamps into range (and rounds discrete values); a NaN becomes the default.
double sanitiseParameter(ParameterId id, double value);

} // namespace arco
