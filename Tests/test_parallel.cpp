// The thread pool of the offline experiments: every job once, failures reported after the workers
// have stopped, never std::terminate.

#include "simulation/Parallel.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <system_error>
#include <vector>

using namespace arco;

TEST_CASE("parallelFor runs every job exactly once", "[parallel]")
{
    std::vector<std::atomic<int>> runs(1000);
    parallelFor(runs.size(), [&](std::size_t i) { ++runs[i]; }, 4);
    for (const auto& r : runs)
        CHECK(r == 1);
}

TEST_CASE("parallelFor rethrows a job's exception after the workers stop", "[parallel]")
{
    std::atomic<int> running{0};
    CHECK_THROWS_WITH(parallelFor(
                          100,
                          [&](std::size_t i) {
                              ++running;
                              if (i == 7)
                                  throw std::runtime_error("job 7 failed");
                              --running;
                          },
                          4),
                      "job 7 failed");
    CHECK(running == 1);  // only the failed job is unfinished: nothing still runs
}

TEST_CASE("a worker thread that cannot start is reported, not std::terminate", "[parallel]")
{
    // The third thread fails to start, as std::thread does when stacks exhaust the address space.
    int started = 0;
    const ThreadStarter failing = [&](std::function<void()> body) {
        if (++started == 3)
            throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
        return std::thread(std::move(body));
    };
    CHECK_THROWS_WITH(parallelFor(
                          10000, [](std::size_t) {}, 8, {}, failing),
                      Catch::Contains("cannot start worker thread 4 of 8") && Catch::Contains("fewer threads"));
    CHECK(started == 3);
}
