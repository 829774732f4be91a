#pragma once
// Independent pieces of work run side by side on plain threads, within the
// compute-thread budget (configureThreads sets it with OpenCV's). Plain
// std::threads rather than cv::parallel_for_: their start and join are
// what ThreadSanitizer sees, so the TSan run checks the work itself
// (OpenCV's TBB pool hands work over inside uninstrumented code, and every
// hand-over reads as a race there; the tests keep OpenCV at one thread).
// OpenCV calls made inside the tasks share OpenCV's one pool of the same
// budget, which caps how many of its threads run at once.

#include <cstddef>
#include <functional>

namespace ib {

// Runs task(0) … task(count − 1), each exactly once, on up to `threads`
// threads (the calling thread is one of them); returns when all are done.
// With threads ≤ 1, and when called from inside a task (the budget is
// spent already), they run in order on the calling thread. If tasks throw,
// the remaining ones are skipped and the first exception is rethrown here,
// after every thread has stopped.
// Thread-safety: tasks run concurrently; each must only write what no
// other task touches.
void runSideBySide(std::size_t count, int threads, const std::function<void(std::size_t)> &task);

// The budget for runSideBySide's callers in core; 1 until set. Thread-safe
// (an atomic). sideBySideThreads() is what a caller here may use: the
// budget, or 1 from inside a task.
void setSideBySideThreads(int threads);
int sideBySideThreads();

} // namespace ib
