#pragma once
// Progress lines on stderr for long commands (sweeps, benchmarks), fed from worker threads.
//
//   label: 37/128 (29%) 2.1 s
//
// On a terminal the line is redrawn in place ('\r') at most 5 times a second. Into a file or
// pipe (CI logs) a new line is written only when another tenth of the work is done, so a log
// holds about ten lines however long the run. Output stays on stderr so stdout remains clean
// for tables and JSON.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace arco::cli {

class Progress {
public:
    // total == 0 means unknown: the line then shows the count without a percentage, and logs get
    // a line every 5 s. Disabled (e.g. --quiet) prints nothing at all. `stream` is for tests.
    Progress(std::string label, std::size_t total, bool enabled, std::FILE* stream = stderr);
    // Ends a half-drawn terminal line so a following error message starts on its own line.
    ~Progress();

    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // Thread-safe and cheap (one atomic add, one clock read) unless a line is due. Only one
    // thread prints at a time; a thread finding the printer busy skips rather than waits.
    void advance(std::size_t n = 1);
    // Prints the final line (always, when enabled). Later calls and advances print nothing.
    void finish();

    std::size_t done() const noexcept { return done_.load(std::memory_order_relaxed); }

private:
    bool lineDue(std::size_t count) const;          // requires printMutex_
    void printLine(std::size_t count, bool final);  // requires printMutex_
    std::int64_t elapsedNanoseconds() const;

    const std::string label_;
    const std::size_t total_;
    const bool enabled_;
    std::FILE* const stream_;
    const bool terminal_;
    const std::int64_t minimumIntervalNs_;
    const std::chrono::steady_clock::time_point start_;

    std::atomic<std::size_t> done_{0};
    // Lets advance() dismiss most calls without touching the mutex.
    std::atomic<std::int64_t> nextLineNs_;

    std::mutex printMutex_;
    std::size_t lastTenth_ = 0;         // guarded by printMutex_
    std::size_t lastLineWidth_ = 0;     // guarded by printMutex_
    bool lineOpen_ = false;             // a '\r' line awaits its '\n'; guarded by printMutex_
    bool finished_ = false;             // guarded by printMutex_
};

} // namespace arco::cli
