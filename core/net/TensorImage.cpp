#include "net/TensorImage.h"

#include <opencv2/imgproc.hpp>

namespace ib {

cv::Mat padToMultiple(const cv::Mat &rgb, int multiple)
{
    const int w = (rgb.cols + multiple - 1) / multiple * multiple;
    const int h = (rgb.rows + multiple - 1) / multiple * multiple;
    if (w == rgb.cols && h == rgb.rows)
        return rgb;
    cv::Mat out;
    cv::copyMakeBorder(rgb, out, 0, h - rgb.rows, 0, w - rgb.cols, cv::BORDER_CONSTANT, cv::Scalar::all(1.0));
    return out;
}

cv::Mat cropTo(const cv::Mat &rgb, cv::Size size)
{
    return rgb(cv::Rect(0, 0, size.width, size.height)).clone();
}

torch::Tensor toTensor(const cv::Mat &rgb)
{
    CV_Assert(rgb.type() == CV_32FC3);
    cv::Mat c = rgb.isContinuous() ? rgb : rgb.clone();
    return torch::from_blob(c.data, {1, c.rows, c.cols, 3}, torch::kFloat32).permute({0, 3, 1, 2}).contiguous();
}

torch::Tensor toBatch(const std::vector<cv::Mat> &rgb)
{
    std::vector<torch::Tensor> parts;
    parts.reserve(rgb.size());
    for (const cv::Mat &m : rgb)
        parts.push_back(toTensor(m));
    return torch::cat(parts, 0);
}

cv::Mat toMat(const torch::Tensor &batch, int index)
{
    const torch::Tensor hwc = batch[index].detach().to(torch::kCPU, torch::kFloat32).clamp(0, 1).permute({1, 2, 0}).contiguous();
    cv::Mat out(int(hwc.size(0)), int(hwc.size(1)), CV_32FC3);
    std::memcpy(out.data, hwc.data_ptr<float>(), size_t(hwc.numel()) * sizeof(float));
    return out;
}

} // namespace ib
