#pragma once
// Something that makes the drawings between two drawings. The network is
// one; the motion alone and the evaluation baselines are others.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace ib {

// The drawings before the first and after the second drawing of a pair, in
// the cut's order; empty where the cut has none (its ends) or holds them
// (drawingsAround(), Generation.h).
struct DrawingsAround {
    cv::Mat before;
    cv::Mat after;
    bool complete() const { return !before.empty() && !after.empty(); }
};

class Interpolator {
public:
    virtual ~Interpolator() = default;
    // The drawing halfway between. first, second: CV_32FC3 RGB [0,1] of one
    // size. Returns the same size.
    virtual cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) = 0;

    // The factor − 1 inbetweens of one pair (factor 2 or 4), in order. By
    // default the generation order of SPEC.md §5: the 1/2 frame from the
    // pair, the 1/4 and 3/4 frames from a drawing and that generated 1/2
    // frame. An interpolator that can place a drawing anywhere between the
    // two (the motion alone) makes each from the pair itself instead.
    // `around`: the drawings before and after the pair where the cut has
    // them (drawingsAround(), Generation.h); only the motion alone moves along arcs
    // through them (MotionSettings::arcs), the others leave them unread.
    // Every override repeats the default, so a call reads the same whatever
    // the static type.
    virtual std::vector<cv::Mat> inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                            const DrawingsAround &around = {});

    virtual std::string name() const = 0;
};

// Where the inbetweens of one pair fall: 1/2 for factor 2; 1/4, 1/2, 3/4 for 4.
std::vector<double> inbetweenFractions(int factor);

} // namespace ib
