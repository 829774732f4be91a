#pragma once
// Runs the trained network on a pair of drawings, padded to multiples of 16
// and cut into overlapping tiles so memory stays bounded on large scans.
// Not thread-safe: use one instance per thread (inference mode is per thread).

#include "generation/Interpolator.h"
#include "net/InbetweenNet.h"
#include "training/TrainingSettings.h"

namespace ib {

struct TilingSettings {
    int tileSize = 1024;  // core size of a tile (multiple of 16)
    int margin = 64;      // context on each side (multiple of 16), blended
};

class NetworkInterpolator : public Interpolator {
public:
    NetworkInterpolator(InbetweenNet net, torch::Device device, Precision precision = Precision::Float32,
                        TilingSettings tiling = {});

    cv::Mat interpolate(const cv::Mat &first, const cv::Mat &second) override;
    std::string name() const override { return "model"; }

private:
    cv::Mat runPadded(const cv::Mat &first, const cv::Mat &second);
    InbetweenNet m_net;
    torch::Device m_device;
    Precision m_precision;
    TilingSettings m_tiling;
};

} // namespace ib
