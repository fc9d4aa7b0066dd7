#include "report/ResultReport.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace arco::cli {

namespace {

constexpr std::size_t columnCount = 6;
constexpr std::size_t noteColumn = columnCount - 1;
constexpr std::string_view columnGap = "  ";
constexpr std::array<std::string_view, columnCount> headings = {"id", "quantity", "unit", "paper", "measured", "note"};
// paper and measured hold numbers, whose magnitudes compare best right-aligned.
constexpr std::array<bool, columnCount> rightAligned = {false, false, false, true, true, false};

using Cells = std::array<std::string, columnCount>;

// Characters as a terminal shows them: UTF-8 continuation bytes (10xxxxxx) take no column.
std::size_t displayWidth(std::string_view text)
{
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
}

void appendPadded(std::string& out, const std::string& cell, std::size_t width, bool right)
{
    const std::string padding(width - std::min(width, displayWidth(cell)), ' ');
    if (right) out += padding;
    out += cell;
    if (!right) out += padding;
}

void appendRow(std::string& out, const Cells& cells, const std::array<std::size_t, columnCount>& widths)
{
    std::string line;
    for (std::size_t column = 0; column < noteColumn; ++column) {
        appendPadded(line, cells[column], widths[column], rightAligned[column]);
        line += columnGap;
    }
    const std::size_t noteIndent = displayWidth(line);

    // Continuation lines of a multi-line note start under the note column.
    std::string_view note = cells[noteColumn];
    for (std::size_t lineNumber = 0;; ++lineNumber) {
        const std::size_t breakAt = note.find('\n');
        if (lineNumber > 0) line = std::string(noteIndent, ' ');
        line += note.substr(0, breakAt);
        // Trailing padding would only show as noise in diffs and copied logs.
        line.erase(line.find_last_not_of(' ') + 1);
        out += line;
        out += '\n';
        if (breakAt == std::string_view::npos) break;
        note.remove_prefix(breakAt + 1);
    }
}

Cells cellsOf(const ResultRow& row)
{
    return {row.id, row.quantity, row.unit, formatResultValue(row.paper), formatResultValue(row.measured), row.note};
}

} // namespace

std::string formatResultValue(const ResultValue& value)
{
    if (const auto* number = std::get_if<double>(&value)) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.6g", *number);
        return buffer;
    }
    if (const auto* word = std::get_if<std::string>(&value)) return *word;
    return "-";
}

std::string formatResultTable(const ResultTable& table)
{
    std::vector<Cells> rows;
    rows.reserve(table.size());
    for (const ResultRow& row : table) rows.push_back(cellsOf(row));

    std::array<std::size_t, columnCount> widths{};
    for (std::size_t column = 0; column < columnCount; ++column) widths[column] = headings[column].size();
    for (const Cells& cells : rows) {
        for (std::size_t column = 0; column < columnCount; ++column) {
            widths[column] = std::max(widths[column], displayWidth(cells[column]));
        }
    }

    Cells headingCells;
    Cells ruleCells;
    for (std::size_t column = 0; column < columnCount; ++column) {
        headingCells[column] = std::string(headings[column]);
        // The note's rule only spans its heading: a long note must not widen the whole table.
        ruleCells[column] = std::string(column == noteColumn ? headings[column].size() : widths[column], '-');
    }

    std::string out;
    appendRow(out, headingCells, widths);
    appendRow(out, ruleCells, widths);
    for (const Cells& cells : rows) appendRow(out, cells, widths);
    return out;
}

namespace {

// One builder for both JSON flavours: nlohmann::json (what callers compose with) sorts keys,
// ordered_json keeps the table's column order for the printed report.
template <class Json>
Json valueToJson(const ResultValue& value)
{
    if (const auto* number = std::get_if<double>(&value)) return std::isfinite(*number) ? Json(*number) : Json(nullptr);
    if (const auto* word = std::get_if<std::string>(&value)) return Json(*word);
    return Json(nullptr);
}

template <class Json>
Json tableToJson(const ResultTable& table)
{
    Json rows = Json::array();
    for (const ResultRow& row : table) {
        Json object = Json::object();
        object["id"] = row.id;
        object["quantity"] = row.quantity;
        object["unit"] = row.unit;
        object["paper"] = valueToJson<Json>(row.paper);
        object["measured"] = valueToJson<Json>(row.measured);
        object["note"] = row.note;
        rows.push_back(std::move(object));
    }
    return rows;
}

} // namespace

nlohmann::json resultValueToJson(const ResultValue& value)
{
    return valueToJson<nlohmann::json>(value);
}

nlohmann::json resultTableToJson(const ResultTable& table)
{
    return tableToJson<nlohmann::json>(table);
}

std::string formatResultJson(const ResultTable& table)
{
    return tableToJson<nlohmann::ordered_json>(table).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

} // namespace arco::cli
