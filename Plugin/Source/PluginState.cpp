#include "PluginState.h"

#include <charconv>
#include <cmath>
#include <map>

namespace arco::plugin {

namespace {

juce::String shortestFloat(float value)
{
    char text[32];
    const auto written = std::to_chars(text, text + sizeof text, value);
    return juce::String(text, static_cast<size_t>(written.ptr - text));
}

bool parseFloat(const juce::String& text, float& value)
{
    const std::string s = text.toStdString();
    const char* end = s.data() + s.size();
    const auto parsed = std::from_chars(s.data(), end, value);
    return parsed.ec == std::errc{} && parsed.ptr == end && !s.empty();
}

bool parseInt(const juce::String& text, int& value)
{
    const std::string s = text.toStdString();
    const char* end = s.data() + s.size();
    const auto parsed = std::from_chars(s.data(), end, value);
    return parsed.ec == std::errc{} && parsed.ptr == end && !s.empty();
}

} // namespace

void writeState(juce::AudioProcessorValueTreeState& parameters, int program, juce::MemoryBlock& destination)
{
    juce::XmlElement root(kStateTag);
    root.setAttribute("version", kStateVersion);
    root.setAttribute("program", program);
    for (juce::AudioProcessorParameter* p : parameters.processor.getParameters()) {
        auto* ranged = dynamic_cast<juce::RangedAudioParameter*>(p);
        if (ranged == nullptr)
            continue;
        auto* child = root.createNewChildElement("PARAM");
        child->setAttribute("id", ranged->paramID);
        child->setAttribute("value", shortestFloat(parameters.getRawParameterValue(ranged->paramID)->load()));
    }
    destination.reset();
    juce::AudioProcessor::copyXmlToBinary(root, destination);
}

ReadState readState(const void* data, int sizeInBytes, juce::AudioProcessorValueTreeState& parameters, int programCount)
{
    ReadState result;
    const std::unique_ptr<juce::XmlElement> xml = juce::AudioProcessor::getXmlFromBinary(data, sizeInBytes);
    if (xml == nullptr) {
        result.error = "not an Arco state: no XML in " + juce::String(sizeInBytes) + " bytes";
        return result;
    }
    if (!xml->hasTagName(kStateTag)) {
        result.error = "not an Arco state: the root element is <" + xml->getTagName() + ">";
        return result;
    }
    int version = 0;
    if (!xml->hasAttribute("version") || !parseInt(xml->getStringAttribute("version"), version) || version < 1) {
        result.error = "corrupt state: no valid version attribute";
        return result;
    }
    if (version > kStateVersion) {
        result.error = "state version " + juce::String(version) + " is from a newer Arco (this build reads up to version " +
                       juce::String(kStateVersion) + ")";
        return result;
    }
    if (xml->hasAttribute("program")) {
        if (!parseInt(xml->getStringAttribute("program"), result.program) || result.program < 0 ||
            result.program >= std::max(1, programCount)) {
            result.error = "corrupt state: program '" + xml->getStringAttribute("program").substring(0, 20) + "' out of range";
            return result;
        }
    }

    std::map<juce::String, float> values;
    for (const juce::XmlElement* child : xml->getChildIterator()) {
        if (!child->hasTagName("PARAM") || !child->hasAttribute("id") || !child->hasAttribute("value")) {
            result.error = "corrupt state: element <" + child->getTagName() + "> is not <PARAM id=... value=...>";
            return result;
        }
        const juce::String id = child->getStringAttribute("id");
        const juce::String text = child->getStringAttribute("value");
        float value = 0.0f;
        if (!parseFloat(text, value) || !std::isfinite(value)) {
            result.error = "corrupt state: parameter '" + id.substring(0, 40) + "' has value '" + text.substring(0, 40) +
                           "', not a finite number";
            return result;
        }
        if (values.count(id) != 0) {
            result.error = "corrupt state: parameter '" + id.substring(0, 40) + "' is given twice";
            return result;
        }
        juce::RangedAudioParameter* parameter = parameters.getParameter(id);
        if (parameter == nullptr) {
            result.notes.add("unknown parameter '" + id.substring(0, 40) + "' ignored");
            continue;
        }
        const juce::NormalisableRange<float>& range = parameter->getNormalisableRange();
        if (value < range.start || value > range.end) {
            result.error = "corrupt state: parameter '" + id + "' = " + text + " is outside [" + shortestFloat(range.start) +
                           ", " + shortestFloat(range.end) + "]";
            return result;
        }
        values[id] = value;
    }

    result.tree = juce::ValueTree(kStateTag);
    for (juce::AudioProcessorParameter* p : parameters.processor.getParameters()) {
        auto* ranged = dynamic_cast<juce::RangedAudioParameter*>(p);
        if (ranged == nullptr)
            continue;
        const auto found = values.find(ranged->paramID);
        const float value = found != values.end() ? found->second : ranged->convertFrom0to1(ranged->getDefaultValue());
        juce::ValueTree child("PARAM");
        child.setProperty("id", ranged->paramID, nullptr);
        child.setProperty("value", static_cast<double>(value), nullptr);
        result.tree.appendChild(child, nullptr);
    }
    return result;
}

} // namespace arco::plugin
