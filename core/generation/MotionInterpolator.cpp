#include "generation/MotionInterpolator.h"

namespace ib {

MotionInterpolator::MotionInterpolator(DrawingMode mode, MotionSettings motion) : m_motion(motion), m_aligner(mode, motion) {}

MotionInterpolator MotionInterpolator::forCut(const std::vector<cv::Mat> &drawings, DrawingMode mode)
{
    return MotionInterpolator(mode, calibrateMotion(drawings, mode));
}

cv::Mat MotionInterpolator::interpolate(const cv::Mat &first, const cv::Mat &second)
{
    // Line art: averaging two moved drawings doubles every line the flow does not
    // align exactly, so the first drawing alone is moved (MotionAlignment.h).
    if (m_aligner.mode() == DrawingMode::Scan)
        return m_aligner.firstTowardMiddle(first, second);
    const AlignedPair aligned = m_aligner.alignTowardMiddle(first, second);
    cv::Mat mean;
    cv::addWeighted(aligned.first, 0.5, aligned.second, 0.5, 0.0, mean);
    return mean;
}

std::vector<cv::Mat> MotionInterpolator::inbetweens(const cv::Mat &first, const cv::Mat &second, int factor)
{
    return m_aligner.inbetweensAt(first, second, inbetweenFractions(factor));
}

} // namespace ib
