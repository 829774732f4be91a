#pragma once
// Motion-aligned inputs: both drawings warped halfway toward each other
// along dense optical flow, so a network only has to learn the correction
// (what flow gets wrong: occlusion, line weight, topology) instead of the
// whole motion. An improvement over the paper measured in docs/quality.md;
// the paper's presets feed the raw drawings.
//
// Not thread-safe: owns a cv::DISOpticalFlow; use one instance per thread.

#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>

namespace ib {

struct AlignedPair {
    cv::Mat first;   // first drawing moved halfway toward the second
    cv::Mat second;  // second drawing moved halfway toward the first
};

class MotionAligner {
public:
    MotionAligner();

    // Flow from `from` to `to` (CV_32FC2): from(p) ≈ to(p + flow(p)).
    // Line art has texture only on its lines; the drawings are blurred first
    // so the flow is defined around lines too and follows strokes that move
    // more than their own width.
    cv::Mat flow(const cv::Mat &from, const cv::Mat &to);

    AlignedPair alignTowardMiddle(const cv::Mat &first, const cv::Mat &second);

private:
    cv::Ptr<cv::DISOpticalFlow> m_dis;
};

// `image` sampled at x − fraction·flow(x); white outside.
cv::Mat warpByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction);

// Returns near-white paper to white and keeps lines as dark as the inputs:
// grey values above `paperLevel` become 1, darker ones are stretched so that
// `paperLevel` maps to white. For line drawings (scan mode).
cv::Mat cleanLineArt(const cv::Mat &rgb, double paperLevel = 0.8);

} // namespace ib
