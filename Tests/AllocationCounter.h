#pragma once
// Counts heap allocations made by the current thread while a scope is open. The test binary
// interposes malloc and its relatives (and routes operator new through them, AllocationCounter.cpp);
// under AddressSanitizer, which owns malloc, the sanitizer's allocation hook counts instead. When
// counting is on for the calling thread, every heap allocation is counted, Eigen's included. Used to
// prove that the real-time paths (a string sample, a control step, an inference step) never allocate.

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
