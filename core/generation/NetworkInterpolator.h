#pragma once
// Runs the trained network on a pair of drawings, padded to multiples of 16
// and cut into overlapping tiles so memory stays bounded on large scans.
// Not thread-safe: use one instance per thread (inference mode is per thread).

#include "generation/Interpolator.h"
#include "net/InbetweenNet.h"
#include "training/TrainingSettings.h"

#include <memory>

namespace ib {

struct TilingSettings {
    int tileSize = 1024;  // core size of a tile (multiple of 16)
    int margin = 64;      // context on each side (multiple of 16), blended
};

// What happens around the network at inference, from the training settings.
struct InferenceOptions {
    bool alignInputs = false;
    bool cleanOutput = false;
    DrawingMode mode = DrawingMode::Scan;
    // With aligned inputs and a residual network: false returns the aligned
    // drawings the network would correct (see CheckpointInfo::refinementAccepted).
    bool applyNetwork = true;
    MotionSettings motion;
    static InferenceOptions from(const TrainingSettings &s, bool refinementAccepted = true)
    {
        const bool checked = s.alignInputs && s.network.residual;
        return {s.alignInputs, s.cleanOutput, s.mode, !checked || (refinementAccepted && !s.erasesFromHeldDrawings()), s.motion};
    }
};

// An erase-only correction (NetworkConfig::eraseOnly) turns a pixel of ink
// to paper where the corrected gray is at least kEraseLevel and at least
// kEraseLift lighter than the ink was. Without the lift the faint edge of
// every line (gray 0.9–0.99, line at the metrics' threshold) went even where
// the network left it as it was: on synfig_eye_blink_ink, erasing from the
// arcs' frames, CD 18.36 against 17.35 for the motion alone, and 17.08 with
// a lift of 0.05 (docs/quality.md, "The correction erases only").
constexpr float kEraseLevel = 0.9f;
constexpr float kEraseLift = 0.05f;

// Ink is erased only where `other`, the pair's other drawing moved to the
// same place, has paper: a pixel both drawings put ink on is the motion's
// surest, and the network, trained on the cut's triplets (twice the motion
// of an inbetween), erased such ink from synfig_eye_open_ink's nearly
// right frames (CD 1.24 against 1.062 for the motion alone; 1.047 with
// this rule, and the blink's gain kept: docs/quality.md, "Ink both
// drawings agree on").
//
// `base` (the moved drawing the correction is of) with its ink (gray below
// the metrics' 0.99 line threshold) turned to white where `corrected` says
// so (kEraseLevel, kEraseLift) and `other` is paper; every other pixel is
// base's. All CV_32FC3 of one size; gray as the metrics take it
// (0.299 R + 0.587 G + 0.114 B).
cv::Mat keepErasures(const cv::Mat &base, const cv::Mat &other, const cv::Mat &corrected);

class MotionAligner;
struct AlignedPair;

class NetworkInterpolator : public Interpolator {
public:
    NetworkInterpolator(InbetweenNet net, torch::Device device, Precision precision = Precision::Float32,
                        TilingSettings tiling = {}, InferenceOptions options = {});
    ~NetworkInterpolator() override;

    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    // With aligned inputs and the correction not used, the motion alone:
    // each inbetween from the pair itself, along arcs where the model's
    // motion has them, exactly as MotionInterpolator makes it. With an
    // erase-only correction, those same frames with the network's erasures:
    // at each fraction it is run on the motion alone's drawing and the
    // other drawing moved to the same place (MotionAligner::lineArtPairsAt).
    // Otherwise SPEC.md §5's order, on drawings moved straight as the
    // network was trained (`around` is not read).
    std::vector<cv::Mat> inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                    const DrawingsAround &around = {}) override;
    // For the 1/2 frame of inbetweens(first, second, 2, around), with the
    // network's settings `config` and the model's motion in `aligner`: the
    // two moved drawings the network is run on (an erase-only correction's
    // lineArtPairsAt pair, nearer first; otherwise alignTowardMiddle's), and
    // the frame made without the correction. The trainer's check moves its
    // held-out drawings with these once, and runs the network on them at
    // each checkpoint (interpolate without an aligner).
    static AlignedPair networkInputs(MotionAligner &aligner, const NetworkConfig &config, const cv::Mat &first,
                                     const cv::Mat &second, const DrawingsAround &around);
    static cv::Mat halfwayWithoutCorrection(MotionAligner &aligner, const NetworkConfig &config, const cv::Mat &first,
                                            const cv::Mat &second, const DrawingsAround &around);
    std::string name() const override { return "model"; }

    // The network's base for already aligned drawings: the first one for a
    // residual-from-first network, otherwise the mean of both.
    static cv::Mat residualBase(const NetworkConfig &config, const cv::Mat &first, const cv::Mat &second);

private:
    // The base the correction is learnt on is the motion alone (see inbetweens).
    static bool baseIsMotion(const NetworkConfig &config, DrawingMode mode);
    bool erasesMotion() const;
    cv::Mat corrected(const cv::Mat &first, const cv::Mat &second); // the network, erase rule and clean-up
    cv::Mat runPadded(const cv::Mat &first, const cv::Mat &second);
    cv::Mat runTiled(const cv::Mat &first, const cv::Mat &second);
    InbetweenNet m_net;
    torch::Device m_device;
    Precision m_precision;
    TilingSettings m_tiling;
    InferenceOptions m_options;
    std::unique_ptr<MotionAligner> m_aligner;
};

} // namespace ib
