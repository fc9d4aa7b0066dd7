#include "report/Progress.h"

#include <algorithm>
#include <utility>

#include <unistd.h>

namespace arco::cli {

namespace {

constexpr std::int64_t nanosecondsPerSecond = 1'000'000'000;
constexpr std::int64_t terminalIntervalNs = nanosecondsPerSecond / 5;
constexpr std::int64_t logIntervalUnknownTotalNs = 5 * nanosecondsPerSecond;

bool isTerminal(std::FILE* stream)
{
    return stream != nullptr && ::isatty(::fileno(stream)) == 1;
}

} // namespace

Progress::Progress(std::string label, std::size_t total, bool enabled, std::FILE* stream)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled && stream != nullptr),
      stream_(stream),
      terminal_(isTerminal(stream)),
      // Logs with a known total are paced by tenths; the interval only stops a burst of tenths
      // (fast work) from printing ten lines within a fraction of a second.
      minimumIntervalNs_(terminal_ || total > 0 ? terminalIntervalNs : logIntervalUnknownTotalNs),
      start_(std::chrono::steady_clock::now()),
      // No line before the first interval: commands that finish quickly print only the final line.
      nextLineNs_(minimumIntervalNs_)
{
}

Progress::~Progress()
{
    std::lock_guard lock(printMutex_);
    if (lineOpen_) {
        std::fputc('\n', stream_);
        std::fflush(stream_);
    }
}

void Progress::advance(std::size_t n)
{
    const std::size_t count = done_.fetch_add(n, std::memory_order_relaxed) + n;
    if (!enabled_) return;
    if (elapsedNanoseconds() < nextLineNs_.load(std::memory_order_relaxed)) return;

    // A worker that finds another one printing skips its line: the next is at most 0.2 s away,
    // and waiting would stall the computation for the sake of cosmetics.
    std::unique_lock lock(printMutex_, std::try_to_lock);
    if (!lock.owns_lock() || finished_ || !lineDue(count)) return;
    nextLineNs_.store(elapsedNanoseconds() + minimumIntervalNs_, std::memory_order_relaxed);
    // Re-read under the lock rather than print this thread's `count`: another worker may have
    // printed a larger count meanwhile, and the shown count must never go backwards.
    printLine(done(), false);
}

void Progress::finish()
{
    if (!enabled_) return;
    std::lock_guard lock(printMutex_);
    if (finished_) return;
    finished_ = true;
    printLine(done(), true);
}

bool Progress::lineDue(std::size_t count) const
{
    if (terminal_ || total_ == 0) return true;
    // 100 % is left to finish(), so a log does not show the last line twice.
    const std::size_t tenth = std::min(count, total_) * 10 / total_;
    return tenth > lastTenth_ && tenth < 10;
}

void Progress::printLine(std::size_t count, bool final)
{
    const double seconds = static_cast<double>(elapsedNanoseconds()) / nanosecondsPerSecond;
    char numbers[96];
    if (total_ > 0) {
        const std::size_t percent = std::min(count, total_) * 100 / total_;
        std::snprintf(numbers, sizeof numbers, ": %zu/%zu (%zu%%) %.1f s", count, total_, percent, seconds);
        lastTenth_ = std::min(count, total_) * 10 / total_;
    } else {
        std::snprintf(numbers, sizeof numbers, ": %zu %.1f s", count, seconds);
    }
    std::string line = label_ + numbers;

    if (terminal_) {
        // '\r' only moves the cursor: blank out whatever of a longer previous line would remain.
        const std::size_t width = line.size();
        if (width < lastLineWidth_) line.append(lastLineWidth_ - width, ' ');
        lastLineWidth_ = width;
        line.insert(line.begin(), '\r');
        if (final) line += '\n';
        lineOpen_ = !final;
    } else {
        line += '\n';
    }
    // One call per line, so the line is not interleaved with other stderr output mid-way.
    std::fputs(line.c_str(), stream_);
    std::fflush(stream_);
}

std::int64_t Progress::elapsedNanoseconds() const
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_).count();
}

} // namespace arco::cli
