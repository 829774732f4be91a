#include "training/Loss.h"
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

} // namespace ib
