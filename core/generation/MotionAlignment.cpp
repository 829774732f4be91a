#include "generation/MotionAlignment.h"

#include <opencv2/imgproc.hpp>

namespace ib {

namespace {
cv::Mat flowInput(const cv::Mat &rgb)
{
    cv::Mat gray, blurred, out;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    // σ of a few pixels spreads thin lines into gradients DIS can follow;
    // the blur is scaled with the drawing so scans and sprites behave alike.
    const double sigma = std::max(1.5, std::min(rgb.cols, rgb.rows) / 200.0);
    cv::GaussianBlur(gray, blurred, cv::Size(), sigma);
    blurred.convertTo(out, CV_8U, 255.0);
    return out;
}
} // namespace

MotionAligner::MotionAligner()
    : m_dis(cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM))
{
}

cv::Mat MotionAligner::flow(const cv::Mat &from, const cv::Mat &to)
{
    CV_Assert(from.size() == to.size());
    if (std::min(from.cols, from.rows) < 32)
        return cv::Mat(from.size(), CV_32FC2, cv::Scalar::all(0));
    cv::Mat f;
    m_dis->calc(flowInput(from), flowInput(to), f);
    return f;
}

AlignedPair MotionAligner::alignTowardMiddle(const cv::Mat &first, const cv::Mat &second)
{
    const cv::Mat forward = flow(first, second);
    const cv::Mat backward = flow(second, first);
    return {warpByFlow(first, forward, 0.5), warpByFlow(second, backward, 0.5)};
}

cv::Mat warpByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction)
{
    CV_Assert(flow.type() == CV_32FC2 && flow.size() == image.size());
    cv::Mat map(flow.size(), CV_32FC2);
    const float k = float(fraction);
    for (int y = 0; y < flow.rows; ++y) {
        const cv::Vec2f *f = flow.ptr<cv::Vec2f>(y);
        cv::Vec2f *m = map.ptr<cv::Vec2f>(y);
        for (int x = 0; x < flow.cols; ++x)
            m[x] = cv::Vec2f(float(x) - k * f[x][0], float(y) - k * f[x][1]);
    }
    cv::Mat out;
    cv::remap(image, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(1.0));
    return out;
}

cv::Mat cleanLineArt(const cv::Mat &rgb, double paperLevel)
{
    cv::Mat out;
    // v' = min(1, v / paperLevel): paper and haze above paperLevel → 1.
    rgb.convertTo(out, CV_32F, 1.0 / paperLevel);
    cv::min(out, 1.0, out);
    return out;
}

} // namespace ib
