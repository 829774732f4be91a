#pragma once
// The paper's weighted mean squared error (SPEC.md §3).

#include "io/Cut.h"
#include "net/InbetweenNet.h"

#include <torch/torch.h>

namespace ib {

constexpr double kMinLossWeight = 1.0 / 20.0;
constexpr double kMaxLossWeight = 1.0;

// Σ over the 5×5 neighbourhood, zero outside the image. x: N×1×H×W.
torch::Tensor box5(const torch::Tensor &x);

// Per-pixel weights (N×1×H×W) from a target batch N×3×H×W.
torch::Tensor scanWeights(const torch::Tensor &target);
torch::Tensor celWeights(const torch::Tensor &target);
torch::Tensor lossWeights(const torch::Tensor &target, DrawingMode mode);

// mean(w · (x − t)²) over batch, pixels and channels.
torch::Tensor weightedMse(const torch::Tensor &output, const torch::Tensor &target, const torch::Tensor &weights);

// The training objective: the average of the high-res loss and the low-res
// loss against the target downscaled to ½ (weights from that target).
torch::Tensor inbetweenLoss(const torch::Tensor &high, const torch::Tensor &low, const torch::Tensor &target, DrawingMode mode);

// Weights for an erase-only correction (NetworkConfig::eraseOnly) of `base`
// (N×3×H×W): 1 on base's ink (gray < kLineThreshold, the pixels where
// keepErasures decides between keeping and erasing), kMinLossWeight on its
// paper, whose output generation throws away.
torch::Tensor eraseWeights(const torch::Tensor &base);

// The objective of an erase-only correction: inbetweenLoss's two terms with
// eraseWeights of the drawing being corrected instead of the target's scan
// weights. The target's weights are low on misplaced ink far from the
// target's lines, the very pixels to be erased, and high on lines the base
// lacks, which such a correction may not draw.
torch::Tensor eraseLoss(const torch::Tensor &high, const torch::Tensor &low, const torch::Tensor &target, const torch::Tensor &base);

// What training minimises for `network`: eraseLoss of its first input for
// an erase-only correction, inbetweenLoss (the paper's) otherwise.
torch::Tensor trainingLoss(const NetworkConfig &network, DrawingMode mode, const NetOutput &output, const torch::Tensor &target,
                           const torch::Tensor &first);

} // namespace ib
