#pragma once
// A cancel request shared between the thread that asks and the thread that
// works. cancel() is safe from any thread and from signal handlers.

#include <atomic>

namespace ib {

class CancelToken {
public:
    void cancel() { m_cancelled.store(true); }
    bool cancelled() const { return m_cancelled.load(); }

private:
    std::atomic<bool> m_cancelled{false};
};

} // namespace ib
