#pragma once
// How the batched sweeps share out their work: items in blocks of kBatchLanes (one BowedStringBatch
// step serves eight), blocks pulled from a shared counter by one job per thread (load balance:
// cells differ in cost), and each thread keeping one worker, typically a batch and its buffers,
// for all the blocks it takes (a batch costs a scan of the friction curve and 200 KB, worth
// amortising over a whole sweep). Offline (spawns threads).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>

#include "physics/BowedStringBatch.h"
#include "simulation/Parallel.h"

namespace arco {

// makeWorker() is called once per thread and returns a callable worker(first, count) that handles
// items [first, first + count), count <= kBatchLanes. `threads` = 0 uses every hardware thread.
// onDone(count), if given, is called from the worker's thread after each block. The first
// exception stops the other threads after their current block and is rethrown here.
template <class MakeWorker>
void forEachBatchBlock(std::size_t items, unsigned threads, MakeWorker makeWorker,
                       const std::function<void(std::size_t)>& onDone)
{
    constexpr std::size_t lanes = kBatchLanes;
    const std::size_t blocks = (items + lanes - 1) / lanes;
    if (blocks == 0)
        return;
    if (threads == 0)
        threads = defaultThreadCount();
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, blocks));
    std::atomic<std::size_t> nextBlock{0};
    parallelFor(
        threads,
        [&](std::size_t) {
            auto worker = makeWorker();
            for (std::size_t block = nextBlock++; block < blocks; block = nextBlock++) {
                const std::size_t first = block * lanes;
                const std::size_t count = std::min(lanes, items - first);
                try {
                    worker(first, count);
                    if (onDone)
                        onDone(count);
                } catch (...) {
                    nextBlock = blocks;  // the other workers stop after their current block
                    throw;               // parallelFor rethrows the first failure to the caller
                }
            }
        },
        threads);
}

} // namespace arco
