#include "training/Loss.h"
#include "evaluation/Metrics.h"
#include "net/InbetweenNet.h"

namespace ib {

namespace F = torch::nn::functional;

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
    using torch::indexing::Slice;
    const torch::Tensor f0 = 100.0 * (0.299 * target.index({Slice(), Slice(0, 1)}) + 0.587 * target.index({Slice(), Slice(1, 2)}) +
                                      0.114 * target.index({Slice(), Slice(2, 3)}));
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

torch::Tensor inbetweenLoss(const torch::Tensor &high, const torch::Tensor &low, const torch::Tensor &target, DrawingMode mode)
{
    torch::Tensor weightsHigh, weightsLow, targetLow;
    {
        torch::NoGradGuard noGrad;
        weightsHigh = lossWeights(target, mode);
        targetLow = halfSize(target);
        weightsLow = lossWeights(targetLow, mode);
    }
    const torch::Tensor lossHigh = weightedMse(high, target, weightsHigh);
    const torch::Tensor lossLow = weightedMse(low, targetLow, weightsLow);
    return 0.5 * (lossHigh + lossLow);
}

torch::Tensor eraseWeights(const torch::Tensor &base)
{
    using torch::indexing::Slice;
    // The gray of grayOf (Metrics.h), as keepErasures measures it.
    const torch::Tensor gray = 0.299 * base.index({Slice(), Slice(0, 1)}) + 0.587 * base.index({Slice(), Slice(1, 2)}) +
                               0.114 * base.index({Slice(), Slice(2, 3)});
    return torch::where(gray < kLineThreshold, torch::ones_like(gray), torch::full_like(gray, kMinLossWeight));
}

torch::Tensor eraseLoss(const torch::Tensor &high, const torch::Tensor &low, const torch::Tensor &target, const torch::Tensor &base)
{
    torch::Tensor weightsHigh, weightsLow, targetLow;
    {
        torch::NoGradGuard noGrad;
        weightsHigh = eraseWeights(base);
        targetLow = halfSize(target);
        weightsLow = eraseWeights(halfSize(base));
    }
    const torch::Tensor lossHigh = weightedMse(high, target, weightsHigh);
    const torch::Tensor lossLow = weightedMse(low, targetLow, weightsLow);
    return 0.5 * (lossHigh + lossLow);
}

torch::Tensor trainingLoss(const NetworkConfig &network, DrawingMode mode, const NetOutput &output, const torch::Tensor &target,
                           const torch::Tensor &first)
{
    const torch::Tensor high = output.high.to(torch::kFloat32);
    const torch::Tensor low = output.low.to(torch::kFloat32);
    return network.eraseOnly ? eraseLoss(high, low, target, first) : inbetweenLoss(high, low, target, mode);
}

} // namespace ib
