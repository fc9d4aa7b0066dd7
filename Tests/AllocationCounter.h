#pragma once
// Counts heap allocations made by the current thread while a scope is open. The test binary
// replaces the global operator new (AllocationCounter.cpp) with one that forwards to malloc and,
// when counting is on for the calling thread, counts. Used to prove that the real-time paths
// (a string sample, a control step, an inference step) never allocate.

#include <cstddef>

namespace arco::testing {

class AllocationCounter {
public:
    AllocationCounter();
    ~AllocationCounter();
    std::size_t count() const;

private:
    std::size_t start_;
};

} // namespace arco::testing
