#pragma once
// Runs independent jobs (sweep cells, seeds) on a few threads. Each job index runs exactly once;
// results go wherever the job writes them, so callers keep their own output ordered by index.
// Offline only: never used on the audio thread.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace arco {

inline unsigned defaultThreadCount()
{
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1u : n;
}

// How parallelFor starts a worker thread. Tests substitute one that fails, as std::thread's
// constructor does when the process runs out of memory for stacks or of threads.
using ThreadStarter = std::function<std::thread(std::function<void()>)>;

inline std::thread startThread(std::function<void()> body) { return std::thread(std::move(body)); }

// Calls job(i) for i in [0, count) on `threads` threads; `done` (optional) after each job, from the
// worker thread. The first exception thrown by a job is rethrown here after all threads stop. If a
// thread cannot be started, no further work is handed out, the threads already running are joined,
// and a std::runtime_error says so: a std::thread still running when the exception unwinds past it
// would call std::terminate.
inline void parallelFor(std::size_t count, const std::function<void(std::size_t)>& job, unsigned threads = 0,
                        const std::function<void()>& done = {}, const ThreadStarter& start = startThread)
{
    if (threads == 0)
        threads = defaultThreadCount();
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(count, 1)));
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    const auto fail = [&](std::exception_ptr e) {
        std::lock_guard lock(failureMutex);
        if (!failure)
            failure = std::move(e);
        next = count;  // stop handing out work
    };
    auto worker = [&] {
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= count)
                return;
            try {
                job(i);
                if (done)
                    done();
            } catch (...) {
                fail(std::current_exception());
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) {
        try {
            pool.push_back(start(worker));
        } catch (const std::exception& e) {
            fail(std::make_exception_ptr(std::runtime_error("cannot start worker thread " + std::to_string(t + 1) + " of " +
                                                            std::to_string(threads) + " (" + e.what() +
                                                            "); ask for fewer threads")));
            break;
        }
    }
    worker();
    for (auto& t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace arco
