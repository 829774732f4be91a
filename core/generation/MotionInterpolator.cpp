#include "generation/MotionInterpolator.h"

namespace ib {

MotionInterpolator::MotionInterpolator(DrawingMode mode, MotionSettings motion) : m_motion(motion), m_aligner(mode, motion) {}

MotionInterpolator MotionInterpolator::forCut(const std::vector<cv::Mat> &drawings, DrawingMode mode)
{
    return MotionInterpolator(mode, calibrateMotion(drawings, mode));
}

cv::Mat MotionInterpolator::interpolate(const cv::Mat &first, const cv::Mat &second)
{
    // One way to place a drawing between two: the 1/2 frame is the ×2 case
    // of inbetweensAt (line art the first drawing moved alone, since
    // averaging two moved drawings doubles every line the flow does not
    // align exactly; cels the mean of both warps).
    return m_aligner.inbetweensAt(first, second, {0.5}).front();
}

std::vector<cv::Mat> MotionInterpolator::inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                                    const DrawingsAround &around)
{
    return m_aligner.inbetweensAt(first, second, inbetweenFractions(factor), around);
}

} // namespace ib
