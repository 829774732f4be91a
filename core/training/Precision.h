#pragma once
// Mixed precision for one scope: bf16 autocast on CPUs (AMX / AVX-512-BF16)
// and on CUDA. Autocast state is thread-local: construct it in the thread
// that runs the network.

#include "training/TrainingSettings.h"

#include <ATen/autocast_mode.h>
#include <torch/torch.h>

namespace ib {

class PrecisionScope {
public:
    PrecisionScope(Precision precision, torch::Device device)
        : m_active(precision == Precision::BFloat16)
        , m_cuda(device.is_cuda())
    {
        if (!m_active)
            return;
        if (m_cuda) {
            m_wasEnabled = at::autocast::is_enabled();
            at::autocast::set_autocast_gpu_dtype(at::kBFloat16);
            at::autocast::set_enabled(true);
        } else {
            m_wasEnabled = at::autocast::is_cpu_enabled();
            at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
            at::autocast::set_cpu_enabled(true);
        }
        at::autocast::increment_nesting();
    }
    ~PrecisionScope()
    {
        if (!m_active)
            return;
        if (at::autocast::decrement_nesting() == 0)
            at::autocast::clear_cache();
        if (m_cuda)
            at::autocast::set_enabled(m_wasEnabled);
        else
            at::autocast::set_cpu_enabled(m_wasEnabled);
    }
    PrecisionScope(const PrecisionScope &) = delete;
    PrecisionScope &operator=(const PrecisionScope &) = delete;

private:
    bool m_active;
    bool m_cuda;
    bool m_wasEnabled = false;
};

} // namespace ib
