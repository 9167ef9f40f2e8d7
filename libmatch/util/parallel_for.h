// One way to run independent tasks on several threads, with one thread-count rule for the whole
// library: 0 = all cores (std::thread::hardware_concurrency()), n > 0 = at most n threads.
#pragma once

#include <functional>

namespace libmatch {

// The number of threads `threads` stands for: itself when > 0, all cores when 0.
// Throws InputError when negative.
int ResolveThreads(int threads);

// Runs task(i) for every i in [0, count) on up to ResolveThreads(threads) threads (the calling
// thread is one of them); tasks are handed out in increasing order as threads become free. If a
// task throws, the remaining tasks are skipped and the first exception is rethrown here once
// every thread has stopped. Results are independent of the thread count as long as each task
// writes only its own outputs.
void ParallelFor(int count, int threads, const std::function<void(int)>& task);

}  // namespace libmatch
