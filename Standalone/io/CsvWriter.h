#pragma once
// Streaming CSV output for sweeps and time series, written atomically (see AtomicFile):
// rows go to a temporary file as they are produced, and the destination appears only on commit().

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
    // Throws std::runtime_error naming the path if it cannot be written (checked before any row
    // is computed), std::invalid_argument for an empty header.
    CsvWriter(std::filesystem::path path, std::vector<std::string> header);

    // One row of numbers, each with 17 significant digits so it reads back to the same double.
    // Throws std::invalid_argument if the count differs from the header's, std::logic_error
    // after commit().
    void row(std::initializer_list<double> values);
    void row(std::span<const double> values);
    // One row of ready-made fields (e.g. a regime id next to numbers from formatCsvNumber),
    // quoted where CSV requires it.
    void textRow(const std::vector<std::string>& fields);

    // Flushes and moves the file into place. Without it, destruction leaves no file behind.
    void commit();

    std::size_t rowCount() const noexcept { return rows_; }
    const std::filesystem::path& path() const noexcept { return file_.destination(); }

private:
    void writeLine(const std::string& line);
    void checkWidth(std::size_t fields) const;

    AtomicFile file_;      // declared before out_: the stream closes before the temporary is removed
    std::ofstream out_;
    std::size_t columns_;
    std::size_t rows_ = 0;
};

// "%.17g" formatting, locale-independent: a CSV must not change its decimal separator with the
// user's locale, and 17 digits round-trip every double.
std::string formatCsvNumber(double value);
// The field as-is, or double-quoted with inner quotes doubled if it contains , " CR or LF.
std::string quoteCsvField(std::string_view field);

} // namespace arco::cli
