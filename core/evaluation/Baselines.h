#pragma once
// The methods a learned inbetween has to beat (issue 7): repeating the
// previous drawing, a cross-fade, and optical-flow interpolation.
//
// Thread-safety: Repeat and CrossFade keep no state and may be shared
// between threads. OpticalFlowInterpolator owns a cv::DISOpticalFlow, which
// is not safe to call from two threads at once: use one instance per thread.
// None of them sets OpenCV's thread count (a process-wide setting with the
// TBB backend): the caller picks it with cv::setNumThreads, tests use 1.

#include "generation/Interpolator.h"

#include <opencv2/video/tracking.hpp>

namespace ib {

// The first drawing, unchanged: what an animator gets by holding the drawing.
class RepeatInterpolator : public Interpolator {
public:
    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    std::string name() const override { return "repeat"; }
};

// 0.5·first + 0.5·second: the double exposure of an onion skin.
class CrossFadeInterpolator : public Interpolator {
public:
    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    std::string name() const override { return "cross-fade"; }
};

// Dense optical flow (OpenCV DIS on 8-bit gray) in both directions; each
// drawing is warped half-way toward the other along its flow (backward
// warping with cv::remap, bilinear, white outside the drawing) and the two
// warped drawings are averaged.
//   first→second flow F: first(p) ≈ second(p + F(p)); the middle frame at x
//   takes first(x − F(x)/2) and second(x − B(x)/2), B the reverse flow.
// Sampling the flow at x rather than at the (unknown) source point is the
// usual first-order approximation; it is exact for uniform motion.
class OpticalFlowInterpolator : public Interpolator {
public:
    // preset: cv::DISOpticalFlow::PRESET_ULTRAFAST, _FAST or _MEDIUM.
    explicit OpticalFlowInterpolator(int preset = cv::DISOpticalFlow::PRESET_MEDIUM);

    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    std::string name() const override { return "optical-flow"; }

    // Drawings whose shorter side is below this get zero flow (DIS needs a
    // few patches of image to work on).
    static constexpr int kMinimumFlowSide = 16;

    // The flow from `from` to `to` (CV_32FC2, pixels): from(p) ≈ to(p + flow(p)).
    cv::Mat flow(const cv::Mat &from, const cv::Mat &to);

private:
    cv::Ptr<cv::DISOpticalFlow> m_dis;
};

// `image` sampled at x − fraction·flow(x), white where that falls outside.
cv::Mat warpAlongFlow(const cv::Mat &image, const cv::Mat &flow, double fraction);

} // namespace ib
