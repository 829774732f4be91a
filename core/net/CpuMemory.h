#pragma once
// A cache of large CPU buffers for LibTorch's tensors and OpenCV's images.
//
// LibTorch's CPU allocator hands every tensor to malloc, and glibc serves
// blocks above 32 MiB with a fresh mmap each time and unmaps them on free.
// A forward pass at width 1 on a 1152×1152 tile allocates and frees about
// a hundred such activations, so every one of their pages was faulted in
// and zeroed by the kernel again on every tile: measured here, that was
// 2.1 s of a 3.3 s forward pass (docs/benchmarks.md). Shapes repeat from
// tile to tile and from step to step, so keeping freed buffers of 1 MiB and
// more and handing them out again removes that cost. OpenCV's images of
// 32 MiB and more (cv::Mat's default allocator) come from the same cache,
// for the same reason: a 2480×3508 scan is 104 MB as RGB floats, and
// generating ×4 from motion alone on a cut of 3200×2000 drawings spent a
// fifth of its time faulting such pages in (docs/benchmarks.md).
//
// Buffers are 2 MiB-aligned and marked for transparent huge pages, the
// cache holds at most cacheLimitBytes() (freed buffers beyond it go back to
// the system), and releaseCachedCpuMemory() returns all of it — called when
// a training run or a generation ends, so an idle studio does not keep the
// memory of its last job. Installing it also fixes glibc's mmap threshold
// at 32 MiB and its trim threshold at 1 GiB (see installCpuMemoryCache) so
// that OpenCV's images below 32 MiB keep coming from the reused heap.
//
// Not installed under AddressSanitizer (reusing buffers would hide
// use-after-free from it), nor when the environment sets
// IB_CPU_MEMORY_CACHE=0 (for comparisons).
//
// Thread-safety: every function may be called from any thread; tensors may
// be freed on any thread.

#include <cstddef>

namespace ib {

// Makes the cache LibTorch's CPU allocator, once per process (later calls
// do nothing). Returns whether the cache is in use.
bool installCpuMemoryCache();

// Whether installCpuMemoryCache() put the cache in place.
bool cpuMemoryCacheActive();

// Frees every cached (unused) buffer.
void releaseCachedCpuMemory();

// Calls releaseCachedCpuMemory() when it goes out of scope: declare one at
// the start of a job (a training run, a generation), before the tensors and
// modules it owns, so that their buffers are cached first and then freed.
class CpuMemoryJobScope {
public:
    CpuMemoryJobScope() = default;
    ~CpuMemoryJobScope() { releaseCachedCpuMemory(); }
    CpuMemoryJobScope(const CpuMemoryJobScope &) = delete;
    CpuMemoryJobScope &operator=(const CpuMemoryJobScope &) = delete;
};

struct CpuMemoryStats {
    size_t cachedBytes = 0;   // freed buffers kept for reuse
    size_t liveBytes = 0;     // buffers in use: tensors' of 1 MiB and more, images' of 32 MiB and more
    size_t hits = 0;          // allocations served from the cache
    size_t misses = 0;        // allocations of 1 MiB and more that were not
};
CpuMemoryStats cpuMemoryStats();

// The most the cache keeps: a quarter of the machine's memory, at most 4 GiB.
size_t cacheLimitBytes();
// For tests: a different limit (0 = the default).
void setCacheLimitBytesForTesting(size_t bytes);

} // namespace ib
