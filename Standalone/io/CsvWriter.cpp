#include "io/CsvWriter.h"

#include <charconv>
#include <stdexcept>
#include <utility>

namespace arco::cli {

namespace {

std::string joinFields(const std::vector<std::string>& fields)
{
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) line += ',';
        line += quoteCsvField(fields[i]);
    }
    line += '\n';
    return line;
}

} // namespace

std::string formatCsvNumber(double value)
{
    char buffer[64];
    // to_chars with general format and precision 17 is exactly printf's %.17g, minus the locale.
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
    if (error != std::errc()) throw std::logic_error("formatCsvNumber: buffer too small");
    return std::string(buffer, end);
}

std::string quoteCsvField(std::string_view field)
{
    if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
    std::string quoted = "\"";
    for (char c : field) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

CsvWriter::CsvWriter(const AtomicFile& file, std::vector<std::string> header)
    : file_(file), columns_(header.size())
{
    if (header.empty()) throw std::invalid_argument("CSV '" + file_.destination().string() + "' needs at least one column");
    out_.open(file_.tempPath(), std::ios::binary | std::ios::trunc);
    if (!out_) {
        throw std::runtime_error("cannot write '" + file_.destination().string() + "': cannot create temporary file '" +
                                 file_.tempPath().string() + "'");
    }
    writeLine(joinFields(header));
}

void CsvWriter::row(std::initializer_list<double> values)
{
    row(std::span<const double>(values.begin(), values.size()));
}

void CsvWriter::row(std::span<const double> values)
{
    checkWidth(values.size());
    std::string line;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) line += ',';
        line += formatCsvNumber(values[i]);
    }
    line += '\n';
    writeLine(line);
    ++rows_;
}

void CsvWriter::textRow(const std::vector<std::string>& fields)
{
    checkWidth(fields.size());
    writeLine(joinFields(fields));
    ++rows_;
}

void CsvWriter::close()
{
    if (closed_) throw std::logic_error("CsvWriter::close called twice for '" + path().string() + "'");
    closed_ = true;
    out_.close();
    // The stream's failbit is sticky, so this one check covers every row written before.
    if (!out_) throw std::runtime_error("cannot write '" + path().string() + "': writing failed (disk full?)");
}

void CsvWriter::writeLine(const std::string& line)
{
    if (closed_) throw std::logic_error("CsvWriter: row written after close of '" + path().string() + "'");
    out_.write(line.data(), static_cast<std::streamsize>(line.size()));
}

void CsvWriter::checkWidth(std::size_t fields) const
{
    if (fields != columns_) {
        throw std::invalid_argument("CSV '" + path().string() + "': row has " + std::to_string(fields) +
                                    " fields, header has " + std::to_string(columns_));
    }
}

} // namespace arco::cli
