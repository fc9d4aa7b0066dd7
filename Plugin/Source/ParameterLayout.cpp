#include "ParameterLayout.h"

#include <charconv>
#include <cmath>

namespace arco::plugin {

namespace {

juce::String toJuce(std::string_view text) { return juce::String::fromUTF8(text.data(), static_cast<int>(text.size())); }

int decimalsFor(const ParameterInfo& info)
{
    const double span = info.maximum - info.minimum;
    return span >= 100.0 ? 0 : span >= 10.0 ? 1 : span >= 1.0 ? 2 : 3;
}

} // namespace

juce::String parameterKey(ParameterId id) { return toJuce(parameterInfo(id).key); }

double decimalValue(float value)
{
    if (!std::isfinite(value))
        return static_cast<double>(value);
    char text[32];
    const auto written = std::to_chars(text, text + sizeof text, value);
    double result = static_cast<double>(value);
    if (written.ec == std::errc{})
        std::from_chars(text, written.ptr, result);
    return result;
}

juce::String formatValue(const ParameterInfo& info, float value, bool withUnit, int maximumLength)
{
    juce::String text;
    if (info.discrete()) {
        const auto index = static_cast<std::size_t>(juce::jlimit(0, static_cast<int>(info.choices.size()) - 1,
                                                                 juce::roundToInt(value)));
        text = toJuce(info.choices[index]);
    } else {
        text = juce::String(value, decimalsFor(info));
        if (withUnit && !info.unit.empty())
            text << " " << toJuce(info.unit);
    }
    return maximumLength > 0 ? text.substring(0, maximumLength) : text;
}

juce::AudioProcessorValueTreeState::ParameterLayout createParameterLayout()
{
    juce::AudioProcessorValueTreeState::ParameterLayout layout;
    for (const ParameterInfo& row : parameterTable()) {
        const juce::ParameterID id{toJuce(row.key), kParameterVersionHint};
        const juce::String name = toJuce(row.name);
        if (row.discrete()) {
            juce::StringArray choices;
            for (std::string_view choice : row.choices)
                choices.add(toJuce(choice));
            layout.add(std::make_unique<juce::AudioParameterChoice>(
                id, name, choices, static_cast<int>(row.defaultValue),
                juce::AudioParameterChoiceAttributes().withLabel(toJuce(row.unit))));
        } else {
            const ParameterInfo* info = &row;
            layout.add(std::make_unique<juce::AudioParameterFloat>(
                id, name, juce::NormalisableRange<float>(static_cast<float>(row.minimum), static_cast<float>(row.maximum)),
                static_cast<float>(row.defaultValue),
                juce::AudioParameterFloatAttributes()
                    .withLabel(toJuce(row.unit))
                    .withStringFromValueFunction([info](float v, int length) { return formatValue(*info, v, false, length); })
                    .withValueFromStringFunction([](const juce::String& text) { return text.getFloatValue(); })));
        }
    }
    // Plugin-only parameters, appended after the table.
    layout.add(std::make_unique<juce::AudioParameterBool>(juce::ParameterID{kBypassId, kParameterVersionHint}, "Bypass", false));
    return layout;
}

} // namespace arco::plugin
