#include "training/Loss.h"
#include "evaluation/Metrics.h"
#include "net/InbetweenNet.h"

namespace ib {

namespace F = torch::nn::functional;

namespace {
// 0.299 R + 0.587 G + 0.114 B of N×3×H×W, as N×1×H×W.
torch::Tensor luma(const torch::Tensor &rgb)
{
    using torch::indexing::Slice;
    return 0.299 * rgb.index({Slice(), Slice(0, 1)}) + 0.587 * rgb.index({Slice(), Slice(1, 2)}) + 0.114 * rgb.index({Slice(), Slice(2, 3)});
}
} // namespace

torch::Tensor box5(const torch::Tensor &x)
{
    const torch::Tensor kernel = torch::ones({1, 1, 5, 5}, x.options());
    return F::conv2d(x, kernel, F::Conv2dFuncOptions().padding(2));
}

torch::Tensor scanWeights(const torch::Tensor &target)
{
    const torch::Tensor f = 1.0 - std::get<0>(target.min(1, /*keepdim=*/true));
    return box5(f).clamp(kMinLossWeight, kMaxLossWeight);
}

torch::Tensor celWeights(const torch::Tensor &target)
{
    const torch::Tensor f0 = 100.0 * luma(target);
    const torch::Tensor padded = F::pad(f0, F::PadFuncOptions({1, 1, 1, 1}).mode(torch::kReplicate));
    const torch::Tensor laplace = torch::tensor({0.f, 1.f, 0.f, 1.f, -4.f, 1.f, 0.f, 1.f, 0.f}, target.options()).view({1, 1, 3, 3});
    const torch::Tensor f1 = F::conv2d(padded, laplace).abs();
    return box5(f1).clamp(kMinLossWeight, kMaxLossWeight);
}

torch::Tensor lossWeights(const torch::Tensor &target, DrawingMode mode)
{
    return mode == DrawingMode::Scan ? scanWeights(target) : celWeights(target);
}

torch::Tensor weightedMse(const torch::Tensor &output, const torch::Tensor &target, const torch::Tensor &weights)
{
    // weights broadcast over channels; the mean divides by nb·nu·nv·nc.
    return (weights * (output - target).square()).mean();
}

namespace {
// The average of the high-res loss against `target` and the low-res loss
// against it downscaled to ½, each weighted by `weigh` of `weightSource`
// at that scale.
template <typename Weigh>
torch::Tensor twoScaleLoss(const torch::Tensor &high, const torch::Tensor &low, const torch::Tensor &target,
                           const torch::Tensor &weightSource, Weigh weigh)
{
    torch::Tensor weightsHigh, weightsLow, targetLow;
    {
        torch::NoGradGuard noGrad;
        weightsHigh = weigh(weightSource);
        targetLow = halfSize(target);
        weightsLow = weigh(halfSize(weightSource));
    }
    const torch::Tensor lossHigh = weightedMse(high, target, weightsHigh);
    const torch::Tensor lossLow = weightedMse(low, targetLow, weightsLow);
    return 0.5 * (lossHigh + lossLow);
}
} // namespace

torch::Tensor inbetweenLoss(const torch::Tensor &high, const torch::Tensor &low, const torch::Tensor &target, DrawingMode mode)
{
    return twoScaleLoss(high, low, target, target, [mode](const torch::Tensor &t) { return lossWeights(t, mode); });
}

torch::Tensor eraseWeights(const torch::Tensor &base)
{
    // The gray of grayOf (Metrics.h), as keepErasures measures it.
    const torch::Tensor gray = luma(base);
    return torch::where(gray < kLineThreshold, torch::ones_like(gray), torch::full_like(gray, kMinLossWeight));
}

torch::Tensor eraseLoss(const torch::Tensor &high, const torch::Tensor &low, const torch::Tensor &target, const torch::Tensor &base)
{
    return twoScaleLoss(high, low, target, base, [](const torch::Tensor &t) { return eraseWeights(t); });
}

torch::Tensor trainingLoss(const NetworkConfig &network, DrawingMode mode, const NetOutput &output, const torch::Tensor &target,
                           const torch::Tensor &first)
{
    const torch::Tensor high = output.high.to(torch::kFloat32);
    const torch::Tensor low = output.low.to(torch::kFloat32);
    return network.eraseOnly ? eraseLoss(high, low, target, first) : inbetweenLoss(high, low, target, mode);
}

} // namespace ib
