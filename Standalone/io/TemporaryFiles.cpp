#include "io/TemporaryFiles.h"

#include <array>
#include <atomic>
#include <climits>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace arco::cli {

namespace {

// A signal handler may only make async-signal-safe calls: no allocation, no locks, no iostreams.
// So the paths live in fixed buffers, and each slot's state is a lock-free atomic that the handler
// reads: Free -> Filling (only the registering thread touches the buffer) -> Active (the handler may
// unlink it) -> Free.
// A created directory is ActiveDirectory: removed (if empty) after every file is gone.
enum SlotState : int { Free, Filling, Active, ActiveDirectory };

struct Slot {
    std::atomic<int> state{Free};
    char path[PATH_MAX];
};

std::array<Slot, TemporaryRegistration::kMaxRegisteredTemporaries> gSlots;
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

// SIGPIPE too: `arco ... --csv - | head` ends with one, and stdout's temporary must go with it.
constexpr std::array<int, 4> kSignals{SIGINT, SIGTERM, SIGHUP, SIGPIPE};

extern "C" void removeTemporariesAndDie(int signal)
{
    for (Slot& slot : gSlots)
        if (slot.state.load(std::memory_order_acquire) == Active)
            (void)::unlink(slot.path);
    for (Slot& slot : gSlots)
        if (slot.state.load(std::memory_order_acquire) == ActiveDirectory)
            (void)::rmdir(slot.path);  // only an empty one: what someone else put there stays
    // Die of the same signal, so the parent sees "killed by SIGTERM" and not an ordinary exit.
    struct sigaction fallback {};
    fallback.sa_handler = SIG_DFL;
    sigemptyset(&fallback.sa_mask);
    (void)::sigaction(signal, &fallback, nullptr);
    (void)::raise(signal);
}

} // namespace

void removeTemporariesOnSignals()
{
    for (const int signal : kSignals) {
        struct sigaction current {};
        if (::sigaction(signal, nullptr, &current) != 0 || current.sa_handler == SIG_IGN)
            continue;
        struct sigaction handler {};
        handler.sa_handler = removeTemporariesAndDie;
        sigemptyset(&handler.sa_mask);
        for (const int other : kSignals)
            sigaddset(&handler.sa_mask, other);  // a second signal waits until the first has cleaned up
        (void)::sigaction(signal, &handler, nullptr);
    }
}

TemporaryRegistration::TemporaryRegistration(const std::filesystem::path& path, Kind kind) noexcept
{
    const std::string& text = path.native();
    if (text.size() >= PATH_MAX)
        return;
    for (int k = 0; k < kMaxRegisteredTemporaries; ++k) {
        int expected = Free;
        if (gSlots[static_cast<std::size_t>(k)].state.compare_exchange_strong(expected, Filling, std::memory_order_acquire)) {
            Slot& slot = gSlots[static_cast<std::size_t>(k)];
            std::memcpy(slot.path, text.c_str(), text.size() + 1);
            slot.state.store(kind == Kind::Directory ? ActiveDirectory : Active, std::memory_order_release);
            slot_ = k;
            return;
        }
    }
}

void TemporaryRegistration::release() noexcept
{
    if (slot_ < 0)
        return;
    gSlots[static_cast<std::size_t>(slot_)].state.store(Free, std::memory_order_release);
    slot_ = -1;
}

} // namespace arco::cli
