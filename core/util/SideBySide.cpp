#include "util/SideBySide.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ib {

void runSideBySide(std::size_t count, int threads, const std::function<void(std::size_t)> &task)
{
    const std::size_t workers = std::min<std::size_t>(count, std::size_t(std::max(1, threads)));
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
    };
    std::vector<std::thread> helpers;
    helpers.reserve(workers - 1);
    for (std::size_t w = 1; w < workers; ++w)
        helpers.emplace_back(work);
    work();
    for (std::thread &t : helpers)
        t.join();
    if (firstError)
        std::rethrow_exception(firstError);
}

namespace {
std::atomic<int> g_sideBySideThreads{1};
}

void setSideBySideThreads(int threads) { g_sideBySideThreads = std::max(1, threads); }
int sideBySideThreads() { return g_sideBySideThreads; }

} // namespace ib
