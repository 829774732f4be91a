#include "evaluation/Baselines.h"
#include "evaluation/Metrics.h"
#include "generation/MotionAlignment.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace ib {

namespace {
// DIS works on 8-bit single-channel images.
cv::Mat gray8(const cv::Mat &rgb)
{
    cv::Mat out;
    grayOf(rgb).convertTo(out, CV_8U, 255.0);
    return out;
}
} // namespace

cv::Mat RepeatInterpolator::interpolate(const cv::Mat &first, const cv::Mat &)
{
    return first.clone();
}

cv::Mat CrossFadeInterpolator::interpolate(const cv::Mat &first, const cv::Mat &second)
{
    CV_Assert(first.size() == second.size() && first.type() == second.type());
    cv::Mat out;
    cv::addWeighted(first, 0.5, second, 0.5, 0.0, out);
    return out;
}

OpticalFlowInterpolator::OpticalFlowInterpolator(int preset)
    : m_dis(cv::DISOpticalFlow::create(preset))
{
}

cv::Mat OpticalFlowInterpolator::flow(const cv::Mat &from, const cv::Mat &to)
{
    CV_Assert(from.size() == to.size());
    // DIS refuses images smaller than a couple of its patches; there is no
    // motion to measure in a thumbnail, so it gets zero flow (a cross-fade).
    if (std::min(from.cols, from.rows) < kMinimumFlowSide)
        return cv::Mat(from.size(), CV_32FC2, cv::Scalar::all(0));
    cv::Mat f;
    m_dis->calc(gray8(from), gray8(to), f);
    return f;
}

cv::Mat warpAlongFlow(const cv::Mat &image, const cv::Mat &flow, double fraction)
{
    return warpByFlow(image, flow, fraction);
}

cv::Mat OpticalFlowInterpolator::interpolate(const cv::Mat &first, const cv::Mat &second)
{
    CV_Assert(first.size() == second.size() && first.type() == CV_32FC3 && second.type() == CV_32FC3);
    const cv::Mat forward = flow(first, second);
    const cv::Mat backward = flow(second, first);
    cv::Mat out;
    cv::addWeighted(warpAlongFlow(first, forward, 0.5), 0.5, warpAlongFlow(second, backward, 0.5), 0.5, 0.0, out);
    return out;
}

} // namespace ib
