#pragma once
// Something that makes the drawing halfway between two drawings. The
// network is one; the evaluation baselines are others.

#include <opencv2/core.hpp>

#include <string>

namespace ib {

class Interpolator {
public:
    virtual ~Interpolator() = default;
    // first, second: CV_32FC3 RGB [0,1] of one size. Returns the same size.
    virtual cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) = 0;
    virtual std::string name() const = 0;
};

} // namespace ib
