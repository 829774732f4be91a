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
        return {s.alignInputs, s.cleanOutput, s.mode, refinementAccepted || !(s.alignInputs && s.network.residual), s.motion};
    }
};

// Corrected gray at or above which an erase-only correction
// (NetworkConfig::eraseOnly) turns a pixel of ink to paper.
constexpr float kEraseLevel = 0.9f;

// `base` (the first moved drawing) with its ink (gray below the metrics'
// 0.99 line threshold) turned to white where `corrected` is at least
// kEraseLevel; every other pixel is base's. Both CV_32FC3 of one size; gray
// as the metrics take it (0.299 R + 0.587 G + 0.114 B).
cv::Mat keepErasures(const cv::Mat &base, const cv::Mat &corrected);

class MotionAligner;

class NetworkInterpolator : public Interpolator {
public:
    NetworkInterpolator(InbetweenNet net, torch::Device device, Precision precision = Precision::Float32,
                        TilingSettings tiling = {}, InferenceOptions options = {});
    ~NetworkInterpolator() override;

    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    // SPEC.md §5's order while the network runs (on drawings moved straight,
    // as it was trained; `around` is not read). With aligned inputs and the
    // correction not used, the motion alone: each inbetween from the pair
    // itself, along arcs where the model's motion has them, exactly as
    // MotionInterpolator makes it.
    std::vector<cv::Mat> inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                    const DrawingsAround &around = {}) override;
    std::string name() const override { return "model"; }

    // The network's base for already aligned drawings: the first one for a
    // residual-from-first network, otherwise the mean of both.
    static cv::Mat residualBase(const NetworkConfig &config, const cv::Mat &first, const cv::Mat &second);

private:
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
