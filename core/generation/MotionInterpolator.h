#pragma once
// Inbetweens from motion alone, with no network and no training: each pair
// moved along optical flow exactly as the aligned presets move it before
// their network (line art: the nearer drawing's lines moved forward; cels:
// both drawings warped and mixed, blended with the cross-fade by the
// motion's warp share; along arcs through the drawings around the pair
// where the cut's motion says so), each inbetween from the pair itself. This is what
// those presets generate when their network's correction is not used, so a
// cut gets it in seconds, before (or instead of) training.
// Not thread-safe: use one instance per thread (it owns a DIS flow object).

#include "generation/Interpolator.h"
#include "generation/MotionAlignment.h"

#include <opencv2/core.hpp>

#include <vector>

namespace ib {

class MotionInterpolator : public Interpolator {
public:
    // `mode`: detectMode(cut) when the user has not said.
    MotionInterpolator(DrawingMode mode, MotionSettings motion);
    // The motion picked for this cut on its own drawings (calibrateMotion).
    static MotionInterpolator forCut(const std::vector<cv::Mat> &drawings, DrawingMode mode);

    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    // Each inbetween from the pair itself, at 1/4, 1/2 and 3/4 of the motion
    // (MotionAligner::inbetweensAt): nothing is made from a generated frame,
    // and the flow is measured once per pair instead of once per frame.
    // Along arcs through `around` where the cut's motion says so.
    std::vector<cv::Mat> inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                    const DrawingsAround &around = {}) override;
    std::string name() const override { return "motion"; }

    DrawingMode mode() const { return m_aligner.mode(); }
    const MotionSettings &motion() const { return m_motion; }

private:
    MotionSettings m_motion;
    MotionAligner m_aligner;
};

} // namespace ib
