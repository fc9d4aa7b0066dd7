#pragma once
// The outputs of one command, all or nothing. A command that writes a WAV and a CSV must not leave
// a new WAV beside an old CSV because the CSV failed, nor let two outputs overwrite each other. So:
//   1. before any work, every output is named here: its path is checked (AtomicFile policy) and
//      compared with the others, so two outputs on one file are refused before anything runs;
//   2. the command writes each output into its temporary file;
//   3. commitAll() prepares every file (flush, re-check, mode) and only then renames them all.
// A failure while writing or preparing leaves every destination as it was, and no temporary behind.
// Only a rename can then still fail, and within a checked directory that takes the directory itself
// changing underneath the command.

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/AtomicFile.h"
#include "io/FileIdentity.h"

namespace arco::cli {

class OutputSet {
public:
    // Checks `path` and refuses it (std::invalid_argument) when another output of the command names
    // the same file, e.g. "--out and --png both name 'm.png'". `option` is how the user named the
    // output, for that message. Returns the file to write into; it lives as long as the set.
    AtomicFile& add(const std::string& option, const std::filesystem::path& path);
    // A file the command reads: an output added after it that names the same file is refused
    // ("--csv names 'm.csv', which is the --map input"). Add the inputs first.
    void addInput(const std::string& option, const std::filesystem::path& path);

    // Renames every output into place (or copies it to stdout), once every one has been prepared.
    void commitAll();

    // Where the command prints its report: stdout, or stderr when an output is written to stdout.
    std::FILE* reportStream() const;

private:
    struct Output {
        std::string option;
        std::unique_ptr<AtomicFile> file;
    };
    std::vector<Output> outputs_;
    DistinctFiles distinct_;
};

} // namespace arco::cli
