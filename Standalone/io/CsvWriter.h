#pragma once
// Streaming CSV output for sweeps and time series, written atomically (see AtomicFile): rows go to
// the file's temporary as they are produced, and the destination appears only when the AtomicFile
// (or the OutputSet holding it) commits.

#include "io/AtomicFile.h"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace arco::cli {

class CsvWriter {
public:
    // Writes into file.tempPath(), which must outlive the writer. Throws std::runtime_error naming
    // the destination if the temporary cannot be created, std::invalid_argument for an empty header.
    CsvWriter(const AtomicFile& file, std::vector<std::string> header);

    // One row of numbers, each with 17 significant digits so it reads back to the same double.
    // Throws std::invalid_argument if the count differs from the header's, std::logic_error
    // after close().
    void row(std::initializer_list<double> values);
    void row(std::span<const double> values);
    // One row of ready-made fields (e.g. a regime id next to numbers from formatCsvNumber),
    // quoted where CSV requires it.
    void textRow(const std::vector<std::string>& fields);

    // Flushes and closes the temporary; throws std::runtime_error if any write failed. The file
    // still needs its commit: without one, nothing appears at the destination.
    void close();

    std::size_t rowCount() const noexcept { return rows_; }
    const std::filesystem::path& path() const noexcept { return file_.destination(); }

private:
    void writeLine(const std::string& line);
    void checkWidth(std::size_t fields) const;

    const AtomicFile& file_;
    std::ofstream out_;
    bool closed_ = false;
    std::size_t columns_;
    std::size_t rows_ = 0;
};

// "%.17g" formatting, locale-independent: a CSV must not change its decimal separator with the
// user's locale, and 17 digits round-trip every double.
std::string formatCsvNumber(double value);
// The field as-is, or double-quoted with inner quotes doubled if it contains , " CR or LF.
std::string quoteCsvField(std::string_view field);

} // namespace arco::cli
