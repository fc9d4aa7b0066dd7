#pragma once
// The plugin's parameters, built from arco::parameterTable(): one JUCE parameter per row, in the
// table's order, with the row's key as its stable ParameterID (version hint 1), then the
// plugin-only parameters (bypass). New parameters are only ever appended, to the table or to the
// plugin-only list: hosts address parameters by id and by index.

#include <juce_audio_processors/juce_audio_processors.h>

#include "instrument/Parameters.h"

namespace arco::plugin {

inline constexpr int kParameterVersionHint = 1;
inline constexpr const char* kBypassId = "bypass";

juce::AudioProcessorValueTreeState::ParameterLayout createParameterLayout();

juce::String parameterKey(ParameterId id);

// The double a float parameter value stands for: the shortest decimal that reads back as the same
// float (0.3f -> 0.3), so a value typed or stored as a decimal reaches the instrument exactly as
// `arco render` and the presets give it. No allocation (audio thread).
double decimalValue(float value);

// How a value is shown: in the row's unit, with as many decimals as its range needs.
juce::String formatValue(const ParameterInfo& info, float value, bool withUnit = true, int maximumLength = 0);

} // namespace arco::plugin
