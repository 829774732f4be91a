#include "net/CpuMemory.h"

#include <c10/core/CPUAllocator.h>
#include <c10/core/impl/alloc_cpu.h>
#include <c10/util/Exception.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sys/mman.h>
#include <unistd.h>
#include <unordered_map>

#if defined(__SANITIZE_ADDRESS__)
#define IB_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IB_UNDER_ASAN 1
#endif
#endif

namespace ib {

namespace {

constexpr size_t kLargeBuffer = size_t(1) << 20;   // cached from this size up
constexpr size_t kBufferAlignment = size_t(2) << 20; // a transparent huge page
constexpr size_t kMaxCacheBytes = size_t(4) << 30;

size_t roundUp(size_t n, size_t to) { return (n + to - 1) / to * to; }

// The cache's state. Leaked on purpose: tensors may be freed during exit,
// after function-local statics would have been destroyed.
struct Cache {
    std::mutex mutex;
    std::unordered_map<void *, size_t> live;  // large buffers in use → size
    std::multimap<size_t, void *> free;        // cached buffers by size
    size_t cachedBytes = 0;
    size_t liveBytes = 0;
    size_t hits = 0;
    size_t misses = 0;
    size_t limitOverride = 0;
};

Cache &cache()
{
    static Cache *c = new Cache;
    return *c;
}

std::atomic<bool> g_active{false};

void freeAll(std::multimap<size_t, void *> &buffers)
{
    for (auto &entry : buffers)
        std::free(entry.second);
    buffers.clear();
}

void freeBuffer(void *p)
{
    if (!p)
        return;
    Cache &c = cache();
    std::unique_lock lock(c.mutex);
    const auto it = c.live.find(p);
    if (it == c.live.end()) {
        lock.unlock();
        c10::free_cpu(p); // a small buffer, allocated by alloc_cpu
        return;
    }
    const size_t size = it->second;
    c.live.erase(it);
    c.liveBytes -= size;
    const size_t limit = c.limitOverride ? c.limitOverride : cacheLimitBytes();
    if (c.cachedBytes + size <= limit) {
        c.free.emplace(size, p);
        c.cachedBytes += size;
        return;
    }
    lock.unlock();
    std::free(p);
}

void *allocateLarge(size_t n)
{
    const size_t size = roundUp(n, kBufferAlignment);
    Cache &c = cache();
    {
        std::lock_guard lock(c.mutex);
        // The smallest cached buffer that fits without wasting more than a
        // quarter: shapes repeat exactly, so most requests hit their size.
        const auto it = c.free.lower_bound(size);
        if (it != c.free.end() && it->first <= size + size / 4) {
            void *p = it->second;
            const size_t got = it->first;
            c.free.erase(it);
            c.cachedBytes -= got;
            c.live.emplace(p, got);
            c.liveBytes += got;
            ++c.hits;
            return p;
        }
        ++c.misses;
    }
    void *p = nullptr;
    if (posix_memalign(&p, kBufferAlignment, size) != 0) {
        // What the cache holds may be what is missing.
        releaseCachedCpuMemory();
        if (posix_memalign(&p, kBufferAlignment, size) != 0)
            p = nullptr;
    }
    TORCH_CHECK(p, "not enough memory: tried to allocate ", n, " bytes");
#ifdef MADV_HUGEPAGE
    madvise(p, size, MADV_HUGEPAGE); // best effort: fewer, larger page faults
#endif
    std::lock_guard lock(c.mutex);
    c.live.emplace(p, size);
    c.liveBytes += size;
    return p;
}

class CachingCpuAllocator final : public c10::Allocator {
public:
    c10::DataPtr allocate(size_t n) const override
    {
        void *p = n < kLargeBuffer ? c10::alloc_cpu(n) : allocateLarge(n);
        return {p, p, &freeBuffer, c10::Device(c10::DeviceType::CPU)};
    }
    c10::DeleterFnPtr raw_deleter() const override { return &freeBuffer; }
};

} // namespace

size_t cacheLimitBytes()
{
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageSize = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || pageSize <= 0)
        return size_t(1) << 30;
    return std::min(kMaxCacheBytes, size_t(pages) * size_t(pageSize) / 4);
}

bool installCpuMemoryCache()
{
    static const bool installed = [] {
#ifdef IB_UNDER_ASAN
        return false;
#else
        const char *setting = std::getenv("IB_CPU_MEMORY_CACHE");
        if (setting && std::strcmp(setting, "0") == 0)
            return false;
        cache();
        // Priority above the default allocator's (0); the allocator lives
        // as long as the process.
        c10::SetCPUAllocator(new CachingCpuAllocator, 1);
        g_active.store(true);
        return true;
#endif
    }();
    return installed;
}

bool cpuMemoryCacheActive() { return g_active.load(); }

void releaseCachedCpuMemory()
{
    std::multimap<size_t, void *> buffers;
    {
        Cache &c = cache();
        std::lock_guard lock(c.mutex);
        buffers.swap(c.free);
        c.cachedBytes = 0;
    }
    freeAll(buffers);
}

CpuMemoryStats cpuMemoryStats()
{
    Cache &c = cache();
    std::lock_guard lock(c.mutex);
    return {c.cachedBytes, c.liveBytes, c.hits, c.misses};
}

void setCacheLimitBytesForTesting(size_t bytes)
{
    Cache &c = cache();
    std::lock_guard lock(c.mutex);
    c.limitOverride = bytes;
}

} // namespace ib
