#include "generation/NetworkInterpolator.h"
#include "evaluation/Metrics.h"
#include "generation/MotionAlignment.h"
#include "net/TensorImage.h"
#include "training/Precision.h"

#include <algorithm>

namespace ib {

NetworkInterpolator::NetworkInterpolator(InbetweenNet net, torch::Device device, Precision precision, TilingSettings tiling,
                                         InferenceOptions options)
    : m_net(std::move(net)), m_device(device), m_precision(precision), m_tiling(tiling), m_options(options)
{
    if (m_options.alignInputs)
        m_aligner = std::make_unique<MotionAligner>(m_options.mode, m_options.motion);
    m_tiling.tileSize = std::max(16, m_tiling.tileSize / 16 * 16);
    m_tiling.margin = std::max(0, m_tiling.margin / 16 * 16);
    m_net->eval();
}

cv::Mat NetworkInterpolator::runPadded(const cv::Mat &first, const cv::Mat &second)
{
    torch::InferenceMode inference;
    PrecisionScope precision(m_precision, m_device);
    const NetOutput out = m_net->forward(toTensor(first).to(m_device), toTensor(second).to(m_device));
    return toMat(out.high.to(torch::kFloat32));
}

namespace {
// Weight that fades over `margin` pixels at the sides that face another tile.
cv::Mat featherMask(cv::Size size, int margin, bool left, bool top, bool right, bool bottom)
{
    cv::Mat mask(size, CV_32F);
    for (int y = 0; y < size.height; ++y) {
        float *row = mask.ptr<float>(y);
        float wy = 1.f;
        if (margin > 0) {
            if (top) wy = std::min(wy, (y + 0.5f) / margin);
            if (bottom) wy = std::min(wy, (size.height - y - 0.5f) / margin);
        }
        for (int x = 0; x < size.width; ++x) {
            float wx = 1.f;
            if (margin > 0) {
                if (left) wx = std::min(wx, (x + 0.5f) / margin);
                if (right) wx = std::min(wx, (size.width - x - 0.5f) / margin);
            }
            row[x] = std::max(1e-4f, std::min(wx, wy));
        }
    }
    return mask;
}
} // namespace

NetworkInterpolator::~NetworkInterpolator() = default;

cv::Mat keepErasures(const cv::Mat &base, const cv::Mat &other, const cv::Mat &corrected)
{
    CV_Assert(base.type() == CV_32FC3 && other.type() == CV_32FC3 && corrected.type() == CV_32FC3 && base.size() == other.size() &&
              base.size() == corrected.size());
    const cv::Mat baseGray = grayOf(base), otherGray = grayOf(other), correctedGray = grayOf(corrected);
    const cv::Mat erased = (baseGray < kLineThreshold) & (otherGray >= kLineThreshold) & (correctedGray >= kEraseLevel) &
                           (correctedGray - baseGray >= kEraseLift);
    cv::Mat out = base.clone();
    out.setTo(cv::Scalar::all(1.0), erased);
    return out;
}

cv::Mat NetworkInterpolator::residualBase(const NetworkConfig &config, const cv::Mat &first, const cv::Mat &second)
{
    if (config.residualFromFirst)
        return first.clone();
    cv::Mat mean;
    cv::addWeighted(first, 0.5, second, 0.5, 0.0, mean);
    return mean;
}

bool NetworkInterpolator::erasesMotion() const
{
    return m_aligner && m_aligner->mode() == DrawingMode::Scan && m_net->config().eraseOnly;
}

cv::Mat NetworkInterpolator::corrected(const cv::Mat &first, const cv::Mat &second)
{
    cv::Mat out = runTiled(first, second);
    if (m_net->config().eraseOnly)
        out = keepErasures(residualBase(m_net->config(), first, second), second, out);
    if (m_options.cleanOutput && m_options.mode == DrawingMode::Scan)
        out = cleanLineArt(out);
    return out;
}

AlignedPair NetworkInterpolator::networkInputs(MotionAligner &aligner, const NetworkConfig &config, const cv::Mat &first,
                                               const cv::Mat &second, const DrawingsAround &around)
{
    if (config.eraseOnly && aligner.mode() == DrawingMode::Scan) {
        MovedPair pair = aligner.lineArtPairsAt(first, second, {0.5}, around).front();
        return {std::move(pair.nearer), std::move(pair.farther)};
    }
    return aligner.alignTowardMiddle(first, second);
}

bool NetworkInterpolator::baseIsMotion(const NetworkConfig &config, DrawingMode mode)
{
    // The motion alone is the base the preset corrects: the first moved
    // drawing for line art, the mean of both for cels. A model whose base
    // is the other one (trained before line art was moved forward) keeps
    // the order of SPEC.md §5.
    return config.residualFromFirst == (mode == DrawingMode::Scan);
}

cv::Mat NetworkInterpolator::halfwayWithoutCorrection(MotionAligner &aligner, const NetworkConfig &config, const cv::Mat &first,
                                                      const cv::Mat &second, const DrawingsAround &around)
{
    if (baseIsMotion(config, aligner.mode()))
        return aligner.inbetweensAt(first, second, {0.5}, around).front();
    const AlignedPair inputs = aligner.alignTowardMiddle(first, second);
    return residualBase(config, inputs.first, inputs.second);
}

cv::Mat NetworkInterpolator::interpolate(const cv::Mat &first, const cv::Mat &second)
{
    // Without an aligner the drawings are moved already (the trainer's check).
    if (!m_aligner)
        return corrected(first, second);
    if (!m_options.applyNetwork)
        return halfwayWithoutCorrection(*m_aligner, m_net->config(), first, second, {});
    const AlignedPair inputs = networkInputs(*m_aligner, m_net->config(), first, second, {});
    return corrected(inputs.first, inputs.second);
}

std::vector<cv::Mat> NetworkInterpolator::inbetweens(const cv::Mat &first, const cv::Mat &second, int factor,
                                                     const DrawingsAround &around)
{
    if (m_aligner && !m_options.applyNetwork && baseIsMotion(m_net->config(), m_aligner->mode()))
        return m_aligner->inbetweensAt(first, second, inbetweenFractions(factor), around);
    if (erasesMotion()) {
        std::vector<cv::Mat> frames;
        for (const MovedPair &pair : m_aligner->lineArtPairsAt(first, second, inbetweenFractions(factor), around))
            frames.push_back(corrected(pair.nearer, pair.farther));
        return frames;
    }
    return Interpolator::inbetweens(first, second, factor);
}

cv::Mat NetworkInterpolator::runTiled(const cv::Mat &firstIn, const cv::Mat &secondIn)
{
    const cv::Size size = firstIn.size();
    const cv::Mat first = padToMultiple(firstIn), second = padToMultiple(secondIn);
    const int W = first.cols, H = first.rows, T = m_tiling.tileSize, M = m_tiling.margin;
    if (W <= T + 2 * M && H <= T + 2 * M)
        return cropTo(runPadded(first, second), size);

    cv::Mat sum(first.size(), CV_32FC3, cv::Scalar::all(0)), weight(first.size(), CV_32F, cv::Scalar(0));
    for (int y0 = 0; y0 < H; y0 += T) {
        for (int x0 = 0; x0 < W; x0 += T) {
            // The tile's input window: its core plus margin, inside the padded image.
            const int ix0 = std::max(0, x0 - M), iy0 = std::max(0, y0 - M);
            const int ix1 = std::min(W, x0 + T + M), iy1 = std::min(H, y0 + T + M);
            const cv::Rect r(ix0, iy0, ix1 - ix0, iy1 - iy0); // multiples of 16 throughout
            const cv::Mat out = runPadded(first(r).clone(), second(r).clone());
            const cv::Mat mask = featherMask(r.size(), M, ix0 > 0, iy0 > 0, ix1 < W, iy1 < H);
            cv::Mat mask3;
            cv::merge(std::vector<cv::Mat>{mask, mask, mask}, mask3);
            sum(r) += out.mul(mask3);
            weight(r) += mask;
        }
    }
    cv::Mat weight3;
    cv::merge(std::vector<cv::Mat>{weight, weight, weight}, weight3);
    cv::Mat result;
    cv::divide(sum, weight3, result);
    return cropTo(result, size);
}

} // namespace ib
