#include "util/SideBySide.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace ib {

namespace {
std::atomic<int> g_sideBySideThreads{1};
// Set on every thread while it runs tasks of runSideBySide, so that a task
// which itself calls runSideBySide does not start threads beyond the budget.
thread_local bool t_insideSideBySide = false;
} // namespace

void runSideBySide(std::size_t count, int threads, const std::function<void(std::size_t)> &task)
{
    const std::size_t workers = t_insideSideBySide ? 1 : std::min<std::size_t>(count, std::size_t(std::max(1, threads)));
    if (workers <= 1) {
        for (std::size_t i = 0; i < count; ++i)
            task(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr firstError;
    std::mutex errorMutex;
    auto work = [&] {
        t_insideSideBySide = true;
        for (std::size_t i = next++; i < count && !failed; i = next++) {
            try {
                task(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(errorMutex);
                if (!firstError)
                    firstError = std::current_exception();
                failed = true;
            }
        }
        t_insideSideBySide = false;
    };
    std::vector<std::thread> helpers;
    helpers.reserve(workers - 1);
    for (std::size_t w = 1; w < workers; ++w) {
        try {
            helpers.emplace_back(work);
        } catch (const std::system_error &) {
            break; // no thread to be had: the ones started and this one share the tasks
        }
    }
    work();
    for (std::thread &t : helpers)
        t.join();
    if (firstError)
        std::rethrow_exception(firstError);
}

void setSideBySideThreads(int threads) { g_sideBySideThreads = std::max(1, threads); }
int sideBySideThreads() { return t_insideSideBySide ? 1 : g_sideBySideThreads.load(); }

} // namespace ib
