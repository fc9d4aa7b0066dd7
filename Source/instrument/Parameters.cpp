#include "instrument/Parameters.h"

#include <cmath>

namespace arco {

namespace {

constexpr std::string_view kControllers[] = {"gru", "mlp", "lookup", "manual"};
constexpr std::string_view kStrings[] = {"auto", "G", "D", "A", "E"};
constexpr std::string_view kStrokeModes[] = {"down-bow from the frog", "alternate"};
constexpr std::string_view kArticulations[] = {"arco", "pizzicato", "harmonic octave", "harmonic twelfth"};
constexpr std::string_view kOffOn[] = {"off", "on"};
constexpr std::string_view kPressureTargets[] = {"off", "expression", "vibrato depth", "auto"};

using P = ParameterId;
// Defaults: the paper's plant (beta 0.1, alpha_tip 0.5, rosin 1) under the GRU, at full expression,
// heard through the body. Ramps are long enough not to click and short enough to feel immediate;
// expression is slower (80 ms for its full range) because it accelerates the bow, and a faster
// change makes the string's own transient jump.
const std::array<ParameterInfo, kParameterCount> kTable{{
    {P::Controller, "controller", "Controller", "", 0, 3, 0, kControllers, 0.0},
    {P::ControllerAmount, "controller_amount", "Controller amount", "", 0, 1, 1, {}, 0.05},
    {P::ManualFrogForce, "manual_frog_force", "Manual frog force", "N", 0.005, 4.0, 1.6, {}, 0.05},
    {P::ManualBowSpeed, "manual_bow_speed", "Manual bow speed", "m/s", 0.02, 0.42, 0.30, {}, 0.05},
    {P::Beta, "beta", "Bow position (beta)", "", 0.04, 0.20, 0.10, {}, 0.0},
    {P::AlphaTip, "alpha_tip", "Force at the tip (alpha_tip)", "", 0.25, 1.0, 0.5, {}, 0.05},
    {P::Rosin, "rosin", "Rosin (friction scale)", "", 0.3, 1.5, 1.0, {}, 0.05},
    {P::Expression, "expression", "Expression", "", 0, 1, 1, {}, 0.08},
    {P::VibratoDepth, "vibrato_depth", "Vibrato depth", "cents", 0, 100, 0, {}, 0.05},
    {P::VibratoRate, "vibrato_rate", "Vibrato rate", "Hz", 3, 9, 5.5, {}, 0.05},
    {P::BendRange, "bend_range", "Pitch-bend range", "semitones", 0, 12, 2, {}, 0.0},
    {P::StringSelect, "string", "String", "", 0, 4, 0, kStrings, 0.0},
    {P::BodyAmount, "body_amount", "Body amount", "", 0, 1, 1, {}, 0.03},
    {P::OutputGain, "output_gain", "Output gain", "dB", -60, 12, 0, {}, 0.03},
    {P::StrokeMode, "stroke_mode", "Detached bowing", "", 0, 1, 0, kStrokeModes, 0.0},
    {P::ReleaseTime, "release_ms", "Bow lift time", "ms", 5, 500, 40, {}, 0.0},
    {P::Intonation, "intonation", "Intonation", "", 0, 1, 1, {}, 0.05},
    {P::TuningA4, "tuning_a4", "Tuning (A4)", "Hz", 415, 466, 440, {}, 0.05},
    {P::CentsC, "cents_c", "C offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsCSharp, "cents_cs", "C# offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsD, "cents_d", "D offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsDSharp, "cents_ds", "D# offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsE, "cents_e", "E offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsF, "cents_f", "F offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsFSharp, "cents_fs", "F# offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsG, "cents_g", "G offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsGSharp, "cents_gs", "G# offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsA, "cents_a", "A offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsASharp, "cents_as", "A# offset", "cents", -50, 50, 0, {}, 0.05},
    {P::CentsB, "cents_b", "B offset", "cents", -50, 50, 0, {}, 0.05},
    {P::BowNoise, "bow_noise", "Bow noise (hair and rosin)", "", 0, 0.2, 0.0, {}, 0.05},
    {P::PortamentoVelocity, "portamento_velocity", "Portamento below velocity", "", 0, 127, 32, {}, 0.0},
    {P::PortamentoTime, "portamento_ms", "Portamento time", "ms", 10, 1000, 150, {}, 0.0},
    {P::VibratoFadeIn, "vibrato_fade_in_ms", "Vibrato fade-in", "ms", 0, 2000, 350, {}, 0.0},
    {P::VibratoVariation, "vibrato_variation", "Vibrato variation", "", 0, 1, 0.3, {}, 0.05},
    {P::Articulation, "articulation", "Articulation", "", 0, 3, 0, kArticulations, 0.0},
    {P::PizzicatoPosition, "pizz_position", "Pizzicato position", "", 0.05, 0.5, 0.22, {}, 0.0},
    {P::PizzicatoWidth, "pizz_width", "Pizzicato finger width", "", 0.02, 0.2, 0.04, {}, 0.0},
    {P::Humanise, "humanise", "Humanise", "", 0, 1, 0, {}, 0.0},
    {P::Sordino, "sordino_g", "Sordino (mute mass)", "g", 0, 30, 0, {}, 0.0},
    {P::StereoWidth, "stereo_width", "Stereo width", "", 0, 1, 0, {}, 0.03},
    // MIDI (midi/MidiExpression.h). MPE's member range defaults to the specification's 48 semitones;
    // the master channel uses bend_range (2, the specification's master default).
    {P::Mpe, "mpe", "MPE (lower zone)", "", 0, 1, 0, kOffOn, 0.0},
    {P::MpeBendRange, "mpe_bend_range", "MPE member bend range", "semitones", 0, 96, 48, {}, 0.0},
    // Pressure: "auto" (midi/MidiExpression.h), so that a keyboard's aftertouch, which falls to 0
    // while the key is held, never silences a note as it would as expression.
    {P::PressureTarget, "pressure_target", "Channel pressure", "", 0, 3, 3, kPressureTargets, 0.0},
    {P::PolyPressureTarget, "poly_pressure_target", "Poly aftertouch", "", 0, 3, 3, kPressureTargets, 0.0},
    // Dynamics (docs/dynamics.md): expression scales the bow speed over expression_range dB, and the
    // force by that scale to the power 1 + expression_press.
    {P::ExpressionRange, "expression_range", "Expression range", "dB", 0, 30, 18, {}, 0.0},
    {P::ExpressionPress, "expression_press", "Expression presses the bow", "", 0, 0.5, 0.3, {}, 0.0},
    {P::Sympathetic, "sympathetic", "Sympathetic strings", "", 0, 1, 1.0, {}, 0.05},
    // The bow towards the bridge in a crescendo (docs/dynamics.md): beta x (1 + this)^(1 - expression),
    // at each stroke and gliding a grid node at a time inside it, under the learned bow taught at
    // that beta; 0: the bow stays at beta. Expression 1 is the preset's bow at any value. Off by
    // default: at 0.4 the soft end at beta 0.14 still slips twice a period on E and in some soft
    // starts, and G3 at expression 0.5 settles slower (docs/dynamics.md, "Why it is still off").
    {P::ExpressionBow, "expression_bow", "Expression moves the bow", "", 0, 1, 0.0, {}, 0.0},
    // The controllers learned the band at rosin 1; both Schelleng limits scale as 1 / (mu_s - mu_d),
    // so a player on worn rosin presses harder by 1 / rosin to stay in it (docs/instrument.md).
    {P::RosinCompensation, "rosin_compensation", "Rosin compensation", "", 0, 1, 1.0, {}, 0.0},
    // A tilted bow's ribbon: its bridge-side edge on the bow node, its far edge one grid node
    // (2 % of the string) towards the nut carrying this share of the force. The point contact
    // leaves the partials with a node at the bow free to ring on at the free string's pitch after
    // an attack or a bow change; the edge holds them (docs/instrument.md, "The hair ribbon").
    {P::RibbonEdge, "ribbon_edge", "Bow hair ribbon edge", "", 0, 0.5, 0.1, {}, 0.0},
    // The left hand moves on: a stopped note left ringing on one string while the bow plays another
    // loses its finger this long after the new note begins, and the lifting finger damps it (as a
    // released pizzicato's). Without it the old note rings on for seconds under the new one, at
    // another pitch (docs/instrument.md, "The finger lifts").
    {P::FingerLift, "finger_lift", "Finger lift after a crossing", "ms", 0, 1000, 50, {}, 0.0},
    // The ear hears the note an octave up (two equal slips a period, near the bridge at a light
    // force) and the player presses until it speaks (instrument/OctavePress.h).
    {P::OctavePress, "octave_press", "Press out of an octave", "", 0, 1, 0.5, {}, 0.0},
    // A soft stroke's bow bites: its attack presses harder than the velocity's scale of the force for
    // its first steps, then eases to it. Scaled down with its speed, the soft attack multiply slips
    // for 2-3 steps on G and D (docs/instrument.md, "The soft attack bites").
    {P::AttackBite, "attack_bite", "Soft attack bite", "", 0, 1, 0.4, {}, 0.0},
}};

} // namespace

const std::array<ParameterInfo, kParameterCount>& parameterTable() { return kTable; }

const ParameterInfo& parameterInfo(ParameterId id) { return kTable[static_cast<std::size_t>(id)]; }

const ParameterInfo* findParameter(std::string_view key)
{
    for (const ParameterInfo& p : kTable)
        if (p.key == key)
            return &p;
    return nullptr;
}

double sanitiseParameter(ParameterId id, double value)
{
    const ParameterInfo& p = parameterInfo(id);
    if (std::isnan(value))
        return p.defaultValue;
    value = value < p.minimum ? p.minimum : (value > p.maximum ? p.maximum : value);
    return p.discrete() ? std::round(value) : value;
}

} // namespace arco
