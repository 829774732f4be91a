#include "net/InbetweenNet.h"

#include <ATen/autocast_mode.h>

namespace ib {

namespace F = torch::nn::functional;

const char *activationName(OutputActivation a)
{
    switch (a) {
    case OutputActivation::ReLU: return "relu";
    case OutputActivation::Identity: return "identity";
    case OutputActivation::Sigmoid: return "sigmoid";
    }
    return "relu";
}

bool parseActivation(const std::string &name, OutputActivation *out)
{
    for (OutputActivation a : {OutputActivation::ReLU, OutputActivation::Identity, OutputActivation::Sigmoid}) {
        if (name == activationName(a)) {
            *out = a;
            return true;
        }
    }
    return false;
}

namespace {
torch::nn::Conv2d conv3x3(int in, int out, int stride)
{
    return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(true));
}

// Turns autocast off for one scope (autocast state is thread-local) and
// restores it. The output layers run in fp32 under bf16 autocast: bf16 keeps
// 8 bits of mantissa, so an output near paper white would come in steps of
// 1/256, and whether a pixel is "line" (gray < 0.99) would flip on rounding.
class Fp32Scope {
public:
    Fp32Scope()
        : m_cpu(at::autocast::is_cpu_enabled())
        , m_gpu(at::autocast::is_enabled())
    {
        at::autocast::set_cpu_enabled(false);
        at::autocast::set_enabled(false);
    }
    ~Fp32Scope()
    {
        at::autocast::set_cpu_enabled(m_cpu);
        at::autocast::set_enabled(m_gpu);
    }
    Fp32Scope(const Fp32Scope &) = delete;
    Fp32Scope &operator=(const Fp32Scope &) = delete;

private:
    bool m_cpu, m_gpu;
};

torch::Tensor convInFp32(torch::nn::Conv2d &conv, const torch::Tensor &in)
{
    const Fp32Scope fp32;
    return conv->forward(in.to(conv->weight.scalar_type()));
}

torch::Tensor upsample2(const torch::Tensor &x)
{
    return F::interpolate(x, F::InterpolateFuncOptions()
                                 .scale_factor(std::vector<double>{2.0, 2.0})
                                 .mode(torch::kBilinear)
                                 .align_corners(false));
}
} // namespace

torch::Tensor halfSize(const torch::Tensor &images)
{
    // Exactly ½ with align_corners=false: each output is the mean of a 2×2 block.
    return F::interpolate(images, F::InterpolateFuncOptions()
                                      .size(std::vector<int64_t>{images.size(2) / 2, images.size(3) / 2})
                                      .mode(torch::kBilinear)
                                      .align_corners(false));
}

InbetweenNetImpl::InbetweenNetImpl(const NetworkConfig &config)
    : m_config(config)
{
    const NetworkShape &s = m_config.shape;
    const auto &table = paperLayerTable();
    for (int l = 0; l <= kLastHighLayer; ++l) {
        int in = s.highChannels(l);
        if (l >= kFirstCrossLayer && l <= kLastCrossLayer)
            in += s.lowChannels(l);
        m_high.push_back(register_module("high" + std::to_string(l), conv3x3(in, s.highChannels(l + 1), table[l].stride)));
    }
    for (int l = kFirstLowLayer; l <= kLastLowLayer; ++l)
        m_low.push_back(register_module("low" + std::to_string(l), conv3x3(s.lowChannels(l), s.lowChannels(l + 1), table[l].stride)));
    resetParameters();
}

void InbetweenNetImpl::resetParameters()
{
    torch::NoGradGuard noGrad;
    for (auto *list : {&m_high, &m_low}) {
        for (auto &c : *list) {
            torch::nn::init::kaiming_normal_(c->weight, 0.0, torch::kFanIn, torch::kReLU);
            torch::nn::init::zeros_(c->bias);
        }
    }
    if (m_config.residual) {
        torch::nn::init::zeros_(m_high.back()->weight);
        torch::nn::init::zeros_(m_low.back()->weight);
    }
}

torch::Tensor InbetweenNetImpl::activate(const torch::Tensor &y, bool isOutput) const
{
    if (!isOutput)
        return torch::relu(y);
    switch (m_config.output) {
    case OutputActivation::ReLU: return torch::relu(y);
    case OutputActivation::Identity: return y;
    case OutputActivation::Sigmoid: return torch::sigmoid(y);
    }
    return y;
}

NetOutput InbetweenNetImpl::forward(const torch::Tensor &first, const torch::Tensor &second)
{
    TORCH_CHECK(first.dim() == 4 && first.sizes() == second.sizes(), "inputs must be two N×3×H×W tensors of one size");
    TORCH_CHECK(first.size(2) % 16 == 0 && first.size(3) % 16 == 0, "input height and width must be multiples of 16");
    // Channels-last (NHWC) activations on the CPU: oneDNN's convolutions of
    // the narrow full-resolution layers (6–24 channels at quarter width) ran
    // 2–10× faster in this layout than in NCHW (docs/benchmarks.md); the
    // outputs go back to NCHW for the callers.
    torch::Tensor full = torch::cat({first, second}, 1);
    if (full.device().is_cpu())
        full = full.contiguous(torch::MemoryFormat::ChannelsLast);

    // Low-res stream: lowStates[ℓ - 3] = x^{0,ℓ} for ℓ = 3..26.
    std::vector<torch::Tensor> lowStates;
    lowStates.reserve(kLastLowLayer - kFirstLowLayer + 2);
    lowStates.push_back(halfSize(full));
    for (int l = kFirstLowLayer; l <= kLastLowLayer; ++l) {
        auto &conv = m_low[l - kFirstLowLayer];
        torch::Tensor y = activate(l == kLastLowLayer ? convInFp32(conv, lowStates.back()) : conv->forward(lowStates.back()),
                                   l == kLastLowLayer);
        if (lowStreamUpsamplesAfter(l))
            y = upsample2(y);
        lowStates.push_back(y);
    }

    torch::Tensor x = full;
    for (int l = 0; l <= kLastHighLayer; ++l) {
        torch::Tensor in = x;
        if (l >= kFirstCrossLayer && l <= kLastCrossLayer)
            in = torch::cat({x, lowStates[l - kFirstLowLayer]}, 1);
        x = activate(l == kLastHighLayer ? convInFp32(m_high[l], in) : m_high[l]->forward(in), l == kLastHighLayer);
        if (highStreamUpsamplesAfter(l))
            x = upsample2(x);
    }
    if (!m_config.residual)
        return {x.contiguous(), lowStates.back().contiguous()};
    const torch::Tensor base = m_config.residualFromFirst ? first : 0.5 * (first + second);
    return {(base + x).contiguous(), (halfSize(base) + lowStates.back()).contiguous()};
}

int64_t parameterCount(torch::nn::Module &module)
{
    int64_t n = 0;
    for (const auto &p : module.parameters())
        n += p.numel();
    return n;
}

} // namespace ib
