#pragma once
// Conversions between drawings (cv::Mat CV_32FC3 RGB) and network tensors
// (N×3×H×W float), and the white padding to multiples of 16 (SPEC.md §1).

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include <vector>

namespace ib {

constexpr int kSizeMultiple = 16;

// Pads right and bottom with white so both sides are multiples of `multiple`.
cv::Mat padToMultiple(const cv::Mat &rgb, int multiple = kSizeMultiple);
// Crops the padding back off: the top-left `size` region.
cv::Mat cropTo(const cv::Mat &rgb, cv::Size size);

// 1×3×H×W tensor sharing nothing with the Mat (a copy).
torch::Tensor toTensor(const cv::Mat &rgb);
// Stacks same-size drawings into N×3×H×W.
torch::Tensor toBatch(const std::vector<cv::Mat> &rgb);
// One image of a batch back to CV_32FC3, clamped to [0,1].
cv::Mat toMat(const torch::Tensor &batch, int index = 0);

} // namespace ib
