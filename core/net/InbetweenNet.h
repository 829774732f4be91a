#pragma once
// The two-resolution inbetweening network of Yagi (2017), Table 1.
// Not thread-safe: one thread uses a module instance at a time (generation
// works on its own copy, see Generator).

#include "net/LayerTable.h"

#include <torch/torch.h>

#include <string>

namespace ib {

enum class OutputActivation { ReLU, Identity, Sigmoid };
const char *activationName(OutputActivation a);
bool parseActivation(const std::string &name, OutputActivation *out);

struct NetworkConfig {
    NetworkShape shape;
    OutputActivation output = OutputActivation::ReLU; // the paper's choice
    // Not in the paper: predict a correction to the mean of the two inputs
    // (output layers start at zero, so an untrained network returns the
    // cross-fade of its inputs — with motion-aligned inputs, the optical-flow
    // inbetween — and every iteration refines it).
    bool residual = false;
    // With `residual`: correct the first input instead of the mean. Used for
    // line art with motion-aligned inputs, where the first input is a clean
    // drawing moved forward along the flow and the mean of two would double
    // every line the flow does not align exactly.
    bool residualFromFirst = false;
    // With `residualFromFirst` on line art: the correction may only erase.
    // Where the first moved drawing has ink (gray below the 0.99 line
    // threshold), the second has paper and the corrected value is at least
    // kEraseLevel (keepErasures, generation/NetworkInterpolator.h), the
    // pixel becomes paper; every other pixel keeps the moved drawing's
    // value. The network is trained on that decision (eraseLoss,
    // training/Loss.h: SPEC.md's squared error weighted on the first
    // input's ink, not the target's). Its free output hedged between line and paper where it
    // was unsure, and the grey it drew there counts as line at the 0.99
    // threshold: the refinement check rejected it on every line-art cut.
    // Restricted to erasing misplaced ink (knots where the flow folds,
    // copies left by a lid that closes) it can add no grey and no line
    // (docs/quality.md, "The correction erases only").
    bool eraseOnly = false;
};

struct NetOutput {
    torch::Tensor high; // x^{1,29}: N×3×H×W
    torch::Tensor low;  // x^{0,26}: N×3×H/2×W/2
};

class InbetweenNetImpl : public torch::nn::Module {
public:
    explicit InbetweenNetImpl(const NetworkConfig &config);

    // first, second: N×3×H×W in [0,1], H and W multiples of 16.
    NetOutput forward(const torch::Tensor &first, const torch::Tensor &second);

    const NetworkConfig &config() const { return m_config; }

    // He (Kaiming normal, fan-in) weights and zero biases, as in the paper.
    void resetParameters();

private:
    torch::Tensor activate(const torch::Tensor &y, bool isOutput) const;

    NetworkConfig m_config;
    // Names become checkpoint keys: keep them stable.
    std::vector<torch::nn::Conv2d> m_high; // layers 0..28
    std::vector<torch::nn::Conv2d> m_low;  // layers 3..25 at index ℓ-3
};
TORCH_MODULE(InbetweenNet);

// Downscale used for the low-res stream and its target (bilinear, ×1/2).
torch::Tensor halfSize(const torch::Tensor &images);

int64_t parameterCount(torch::nn::Module &module);

} // namespace ib
