#include "generation/MotionAlignment.h"
#include "evaluation/Metrics.h"
#include "generation/Generation.h"
#include "util/SideBySide.h"

#include <QCoreApplication>
#include <QString>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <iterator>
#include <map>
#include <tuple>
#include <vector>

namespace ib {

namespace {
cv::Mat blurredGray(const cv::Mat &rgb, double sigmaPerSide)
{
    cv::Mat gray, blurred, out;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    // The blur is scaled with the drawing so scans and sprites behave alike.
    const double sigma = std::max(1.5, std::min(rgb.cols, rgb.rows) * sigmaPerSide);
    cv::GaussianBlur(gray, blurred, cv::Size(), sigma);
    blurred.convertTo(out, CV_8U, 255.0);
    return out;
}

// Distance to the nearest line pixel (gray < 0.9), as 8-bit brightness that
// falls from 255 on a line to 0 at `reach` (8 % of the shorter side): a
// smooth landscape around every stroke that DIS can descend from far away.
cv::Mat distanceField(const cv::Mat &rgb)
{
    cv::Mat gray, paper, distance, out;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    cv::compare(gray, 0.9, paper, cv::CMP_GE);
    cv::distanceTransform(paper, distance, cv::DIST_L2, 5);
    const double reach = std::max(4.0, 0.08 * std::min(rgb.cols, rgb.rows));
    distance.convertTo(out, CV_8U, -255.0 / reach, 255.0);
    return out;
}


// Where each pixel p lands, p + scale × flow(p), as a map for cv::remap
// (scale −fraction: where a backward warp reads from).
cv::Mat landingPoints(const cv::Mat &flow, float scale = 1.0f)
{
    cv::Mat landing(flow.size(), CV_32FC2);
    for (int y = 0; y < flow.rows; ++y) {
        const cv::Vec2f *f = flow.ptr<cv::Vec2f>(y);
        cv::Vec2f *m = landing.ptr<cv::Vec2f>(y);
        for (int x = 0; x < flow.cols; ++x)
            m[x] = cv::Vec2f(float(x) + scale * f[x][0], float(y) + scale * f[x][1]);
    }
    return landing;
}

// Ink (gray < 0.99, the chamfer distance's line) next to paper, 255; a line
// less than three pixels wide is all edge, a filled shape its outline.
cv::Mat lineEdges(const cv::Mat &rgb)
{
    cv::Mat gray, ink, inside, edges;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    cv::compare(gray, kLineThreshold, ink, cv::CMP_LT);
    cv::erode(ink, inside, cv::Mat::ones(3, 3, CV_8U));
    cv::subtract(ink, inside, edges);
    return edges;
}

// The fusion's reach (also its smoothing) and sharpness (fuseLineFlows),
// picked in tools/quality-lab/fuse_flows.py on the five moving line-art
// sequences of ../shared/data among reaches of 0.5 and 1 %, smoothings of
// 0.5–2 % and sharpnesses of 0.5–2 px; the sequences of our own making,
// which the lab never saw, checked them (docs/quality.md).
constexpr double kFusionReach = 0.005; // σ, share of the shorter side
constexpr double kFusionSharpness = 1.0; // px of score per factor e of weight
// The smoothed weights are raised to this power before the flows are
// averaged by them: where the candidates disagree by many pixels, the one
// that scores better takes the region nearly whole instead of an average
// that carries the line between them (a lid's line spread into a ladder of
// copies). The smoothing before it still keeps a line on one flow. Picked
// among 1, 2, 4, 8 and 16 on the moving line-art sequences of ../shared/data
// and those of our own making, at ×2 and ×4 (docs/quality.md, "Flows fused
// region by region").
constexpr double kFusionFocus = 8.0;

// A drawing's line edges as the fusion scores by them: as the drawing a
// flow starts from, the edges and their density over the fusion's σ; as
// the one it ends on, the distance to its nearest edge.
struct LineEdgeMaps {
    bool any = false;  // the drawing has line edges at all
    cv::Mat edges;     // CV_8U, 255 on an edge
    cv::Mat density;   // CV_32F, edges (as 0 or 1) blurred by σ
    cv::Mat distance;  // CV_32F, px to the nearest edge
};

double fusionSigma(cv::Size size) { return std::max(1.0, kFusionReach * std::min(size.width, size.height)); }

LineEdgeMaps lineEdgeMaps(const cv::Mat &rgb)
{
    LineEdgeMaps maps;
    maps.edges = lineEdges(rgb);
    maps.any = cv::countNonZero(maps.edges) > 0;
    if (!maps.any)
        return maps;
    cv::Mat notEdge, weight;
    cv::compare(maps.edges, 0, notEdge, cv::CMP_EQ);
    cv::distanceTransform(notEdge, maps.distance, cv::DIST_L2, 5);
    maps.edges.convertTo(weight, CV_32F, 1.0 / 255.0);
    cv::GaussianBlur(weight, maps.density, cv::Size(), fusionSigma(rgb.size()));
    return maps;
}

cv::Mat fuseByLineEdges(const std::vector<cv::Mat> &candidates, const LineEdgeMaps &from, const LineEdgeMaps &to, size_t fallback)
{
    CV_Assert(!candidates.empty() && fallback < candidates.size());
    const cv::Size size = candidates.front().size();
    for (const cv::Mat &c : candidates)
        CV_Assert(c.type() == CV_32FC2 && c.size() == size);
    if (!from.any || !to.any)
        return candidates[fallback].clone(); // nothing to score by
    CV_Assert(from.edges.size() == size && to.edges.size() == size);
    const int W = size.width, H = size.height;
    const double sigma = fusionSigma(size);
    const cv::Mat &distanceToEdges = to.distance, &edgeDensity = from.density;
    cv::Mat edgeWeight;
    from.edges.convertTo(edgeWeight, CV_32F, 1.0 / 255.0);

    // Each candidate's score: the distance where it carries each edge,
    // averaged over the edges around.
    std::vector<cv::Mat> scores(candidates.size());
    for (size_t c = 0; c < candidates.size(); ++c) {
        cv::Mat landed, weighted;
        cv::remap(distanceToEdges, landed, landingPoints(candidates[c]), cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        cv::GaussianBlur(landed.mul(edgeWeight), weighted, cv::Size(), sigma);
        scores[c] = weighted / cv::max(edgeDensity, 1e-6);
    }

    // Weights: near edges exp(−(score − best) / sharpness), away from them
    // the fallback alone; then smoothed, so that no line is torn, and
    // raised to kFusionFocus.
    constexpr float kNearEdges = 1e-3f; // edge density about 4σ from an edge
    std::vector<cv::Mat> weights(candidates.size());
    for (size_t c = 0; c < candidates.size(); ++c)
        weights[c].create(size, CV_32F);
    for (int y = 0; y < H; ++y) {
        const float *density = edgeDensity.ptr<float>(y);
        for (int x = 0; x < W; ++x) {
            float best = scores[0].ptr<float>(y)[x];
            for (size_t c = 1; c < candidates.size(); ++c)
                best = std::min(best, scores[c].ptr<float>(y)[x]);
            for (size_t c = 0; c < candidates.size(); ++c) {
                float &w = weights[c].ptr<float>(y)[x];
                if (density[x] > kNearEdges)
                    w = std::exp(-(scores[c].ptr<float>(y)[x] - best) / float(kFusionSharpness));
                else
                    w = c == fallback ? 1.0f : 0.0f;
            }
        }
    }
    cv::Mat fused(size, CV_32FC2, cv::Scalar::all(0)), total(size, CV_32F, cv::Scalar::all(0));
    for (size_t c = 0; c < candidates.size(); ++c) {
        cv::GaussianBlur(weights[c], weights[c], cv::Size(), sigma);
        cv::pow(weights[c], kFusionFocus, weights[c]);
        total += weights[c];
        for (int y = 0; y < H; ++y) {
            const float *w = weights[c].ptr<float>(y);
            const cv::Vec2f *f = candidates[c].ptr<cv::Vec2f>(y);
            cv::Vec2f *out = fused.ptr<cv::Vec2f>(y);
            for (int x = 0; x < W; ++x)
                out[x] += w[x] * f[x];
        }
    }
    for (int y = 0; y < H; ++y) {
        const float *t = total.ptr<float>(y);
        cv::Vec2f *out = fused.ptr<cv::Vec2f>(y);
        for (int x = 0; x < W; ++x)
            out[x] /= std::max(t[x], 1e-12f);
    }
    return fused;
}
} // namespace

uint64_t drawingKey(const cv::Mat &m)
{
    constexpr uint64_t kMultiplier = 0x9E3779B97F4A7C15ull;
    uint64_t h = (uint64_t(uint32_t(m.rows)) << 32 | uint32_t(m.cols)) ^ (uint64_t(m.type()) << 56);
    auto mix = [&](uint64_t word) {
        h = (h ^ word) * kMultiplier;
        h ^= h >> 29;
    };
    mix(0);
    const size_t rowBytes = size_t(m.cols) * m.elemSize();
    for (int y = 0; y < m.rows; ++y) {
        const uchar *row = m.ptr(y);
        size_t i = 0;
        for (; i + 8 <= rowBytes; i += 8) {
            uint64_t word;
            std::memcpy(&word, row + i, 8);
            mix(word);
        }
        uint64_t tail = 0;
        std::memcpy(&tail, row + i, rowBytes - i);
        mix(tail ^ (uint64_t(y) << 8));
    }
    return h;
}

cv::Mat fuseLineFlows(const std::vector<cv::Mat> &candidates, const cv::Mat &from, const cv::Mat &to, size_t fallback)
{
    CV_Assert(from.size() == to.size() && !candidates.empty() && candidates.front().size() == from.size());
    return fuseByLineEdges(candidates, lineEdgeMaps(from), lineEdgeMaps(to), fallback);
}

namespace {
struct MotionText {
    Q_DECLARE_TR_FUNCTIONS(Motion)
};

// QString in the signature: lupdate loses the context of a function whose
// return type names std::.
QString motionText(const MotionSettings &motion, DrawingMode mode)
{
    const double blur = motion.blur > 0 ? motion.blur : MotionAligner::defaultBlur(mode);
    QString text = motion.flow == MotionFlow::Blur ? MotionText::tr("flow on drawings blurred by %1 % of their size").arg(blur * 100, 0, 'g', 2)
                   : motion.flow == MotionFlow::DistanceField ? MotionText::tr("flow on distance to the lines")
                   : motion.flow == MotionFlow::Fused ? MotionText::tr("three flows fused region by region")
                                                      : MotionText::tr("none (drawings held)");
    if (motion.flow != MotionFlow::Hold && mode == DrawingMode::Cel && motion.warpShare < 1.0)
        text = MotionText::tr("%1, blended %2 % with the cross-fade").arg(text).arg(std::lround((1.0 - motion.warpShare) * 100));
    if (motion.flow != MotionFlow::Hold && motion.arcs)
        text = MotionText::tr("%1, along arcs").arg(text);
    return text;
}
} // namespace

std::string describeMotion(const MotionSettings &motion, DrawingMode mode) { return motionText(motion, mode).toStdString(); }

const char *motionFlowName(MotionFlow f)
{
    switch (f) {
    case MotionFlow::Blur: return "blur";
    case MotionFlow::DistanceField: return "distance";
    case MotionFlow::Hold: return "hold";
    case MotionFlow::Fused: return "fused";
    }
    return "blur";
}

bool parseMotionFlow(const std::string &name, MotionFlow *out)
{
    for (MotionFlow f : {MotionFlow::Blur, MotionFlow::DistanceField, MotionFlow::Hold, MotionFlow::Fused}) {
        if (name == motionFlowName(f)) {
            *out = f;
            return true;
        }
    }
    return false;
}

double MotionAligner::defaultBlur(DrawingMode mode) { return mode == DrawingMode::Scan ? 0.01 : 0.005; }

bool FlowMemo::Kind::operator<(const Kind &o) const { return std::tie(flow, blur) < std::tie(o.flow, o.blur); }
bool FlowMemo::Kind::operator==(const Kind &o) const { return flow == o.flow && blur == o.blur; }
bool FlowMemo::Key::operator<(const Key &o) const { return std::tie(from, to, kind) < std::tie(o.from, o.to, o.kind); }

FlowMemo::Kind FlowMemo::kindOf(const MotionSettings &motion)
{
    return {motion.flow, motion.flow == MotionFlow::Blur ? motion.blur : 0.0};
}

cv::Mat FlowMemo::find(const Key &key) const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto it = m_flows.find(key);
    return it == m_flows.end() ? cv::Mat() : it->second;
}

void FlowMemo::keep(const Key &key, const cv::Mat &flow)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_onlyOneKind || key.kind == m_kind)
        m_flows.emplace(key, flow);
}

void FlowMemo::keepOnly(const Kind &kind)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_onlyOneKind = true;
    m_kind = kind;
    for (auto it = m_flows.begin(); it != m_flows.end();)
        it = it->first.kind == kind ? std::next(it) : m_flows.erase(it);
}

MotionAligner::MotionAligner(DrawingMode mode, MotionSettings motion, std::shared_ptr<FlowMemo> memo)
    : m_mode(mode == DrawingMode::Scan ? DrawingMode::Scan : DrawingMode::Cel), m_motion(motion), m_memo(std::move(memo)),
      m_dis(cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM))
{
    if (m_motion.blur <= 0)
        m_motion.blur = defaultBlur(m_mode);
    if (m_motion.flow == MotionFlow::Fused && m_mode != DrawingMode::Scan)
        m_motion.flow = MotionFlow::Blur; // the fusion scores line edges; a cel is edges everywhere
}

struct MotionAligner::FlowInputs {
    uint64_t key = 0; // drawingKey of the drawing
    cv::Size size;
    cv::Mat blurred;      // Blur: σ = blur; Fused: 1 %
    cv::Mat blurredMore;  // Fused: 2 %
    cv::Mat distance;     // DistanceField, Fused: distanceField()
    LineEdgeMaps edges;   // Fused: what the fusion scores by
};

MotionAligner::FlowInputs MotionAligner::makeInputs(const cv::Mat &drawing, uint64_t key) const
{
    FlowInputs in;
    in.key = key;
    in.size = drawing.size();
    if (std::min(drawing.cols, drawing.rows) < 32)
        return in; // too small to measure: flowWith returns no motion
    switch (m_motion.flow) {
    case MotionFlow::Hold:
        break;
    case MotionFlow::Fused:
        in.blurred = blurredGray(drawing, 0.01);
        in.blurredMore = blurredGray(drawing, 0.02);
        in.distance = distanceField(drawing);
        in.edges = lineEdgeMaps(drawing);
        break;
    case MotionFlow::DistanceField:
        in.distance = distanceField(drawing);
        break;
    case MotionFlow::Blur:
        in.blurred = blurredGray(drawing, m_motion.blur);
        break;
    }
    return in;
}

std::vector<std::shared_ptr<const MotionAligner::FlowInputs>> MotionAligner::inputsOf(const std::vector<const cv::Mat *> &drawings)
{
    std::vector<uint64_t> keys;
    for (const cv::Mat *d : drawings)
        keys.push_back(drawingKey(*d));
    auto kept = [&](uint64_t key, const std::vector<std::shared_ptr<const FlowInputs>> &among) -> std::shared_ptr<const FlowInputs> {
        for (const auto &in : among)
            if (in && in->key == key)
                return in;
        return nullptr;
    };
    std::vector<size_t> missing; // the first of `drawings` with each key not kept
    for (size_t i = 0; i < drawings.size(); ++i) {
        const bool listed = std::any_of(missing.begin(), missing.end(), [&](size_t j) { return keys[j] == keys[i]; });
        if (!listed && !kept(keys[i], m_keptInputs))
            missing.push_back(i);
    }
    std::vector<std::shared_ptr<const FlowInputs>> made(missing.size());
    runSideBySide(missing.size(), sideBySideThreads(), [&](size_t k) {
        made[k] = std::make_shared<const FlowInputs>(makeInputs(*drawings[missing[k]], keys[missing[k]]));
    });
    std::vector<std::shared_ptr<const FlowInputs>> out;
    for (uint64_t key : keys) {
        std::shared_ptr<const FlowInputs> in = kept(key, m_keptInputs);
        out.push_back(in ? in : kept(key, made));
    }
    m_keptInputs = out;
    return out;
}

cv::Mat MotionAligner::flow(const cv::Mat &from, const cv::Mat &to)
{
    const auto in = inputsOf({&from, &to});
    return flowWith(*m_dis, *in[0], *in[1]);
}

cv::Mat MotionAligner::flowWith(cv::DISOpticalFlow &dis, const FlowInputs &from, const FlowInputs &to) const
{
    CV_Assert(from.size == to.size);
    if (std::min(from.size.width, from.size.height) < 32 || m_motion.flow == MotionFlow::Hold)
        return cv::Mat(from.size, CV_32FC2, cv::Scalar::all(0));
    // One DIS flow, from the memo if it has it.
    auto measured = [&](MotionFlow flow, double blur, const cv::Mat &fromImage, const cv::Mat &toImage) {
        const FlowMemo::Key key{from.key, to.key, FlowMemo::kindOf({flow, blur})};
        cv::Mat f = m_memo ? m_memo->find(key) : cv::Mat();
        if (f.empty()) {
            dis.calc(fromImage, toImage, f);
            if (m_memo)
                m_memo->keep(key, f);
        }
        return f;
    };
    if (m_motion.flow == MotionFlow::Fused) {
        const FlowMemo::Key key{from.key, to.key, FlowMemo::kindOf(m_motion)};
        cv::Mat fused = m_memo ? m_memo->find(key) : cv::Mat();
        if (fused.empty()) {
            const std::vector<cv::Mat> candidates{measured(MotionFlow::Blur, 0.01, from.blurred, to.blurred),
                                                  measured(MotionFlow::Blur, 0.02, from.blurredMore, to.blurredMore),
                                                  measured(MotionFlow::DistanceField, 0, from.distance, to.distance)};
            fused = fuseByLineEdges(candidates, from.edges, to.edges, 0);
            if (m_memo)
                m_memo->keep(key, fused);
        }
        return fused;
    }
    if (m_motion.flow == MotionFlow::DistanceField)
        return measured(MotionFlow::DistanceField, 0, from.distance, to.distance);
    return measured(MotionFlow::Blur, m_motion.blur, from.blurred, to.blurred);
}

void MotionAligner::forwardAndBackward(const std::function<void(cv::DISOpticalFlow &)> &forwardWork,
                                       const std::function<void(cv::DISOpticalFlow &)> &backwardWork)
{
    // With one compute thread the two run one after the other on one DIS
    // object (each calc starts afresh; no initial flow is passed). Side by
    // side, the backward one gets its own, made when first needed: a DIS
    // object keeps its image pyramids, about 50 MB at 1280×800.
    const int threads = sideBySideThreads();
    if (threads <= 1) {
        forwardWork(*m_dis);
        backwardWork(*m_dis);
        return;
    }
    if (!m_disBackward)
        m_disBackward = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
    runSideBySide(2, threads, [&](size_t i) { i == 0 ? forwardWork(*m_dis) : backwardWork(*m_disBackward); });
}

AlignedPair MotionAligner::alignTowardMiddle(const cv::Mat &first, const cv::Mat &second)
{
    if (m_mode != DrawingMode::Scan) {
        cv::Mat forward, backward;
        bothFlows(first, second, &forward, &backward);
        return celsToward(first, second, forward, backward, 0.5);
    }
    AlignedPair pair;
    const auto in = inputsOf({&first, &second});
    forwardAndBackward([&](cv::DISOpticalFlow &dis) { pair.first = moveLinesByFlow(first, flowWith(dis, *in[0], *in[1]), 0.5); },
                       [&](cv::DISOpticalFlow &dis) { pair.second = moveLinesByFlow(second, flowWith(dis, *in[1], *in[0]), 0.5); });
    return pair;
}

void MotionAligner::bothFlows(const cv::Mat &first, const cv::Mat &second, cv::Mat *forward, cv::Mat *backward)
{
    const auto in = inputsOf({&first, &second});
    forwardAndBackward([&](cv::DISOpticalFlow &dis) { *forward = flowWith(dis, *in[0], *in[1]); },
                       [&](cv::DISOpticalFlow &dis) { *backward = flowWith(dis, *in[1], *in[0]); });
}

AlignedPair MotionAligner::celsToward(const cv::Mat &first, const cv::Mat &second, const cv::Mat &forward, const cv::Mat &backward,
                                      double fraction) const
{
    return celsAlong(first, second, fraction, [&](size_t i, cv::Mat *reached) {
        return i == 0 ? moveByFlow(first, forward, fraction, reached) : moveByFlow(second, backward, 1.0 - fraction, reached);
    });
}

AlignedPair MotionAligner::celsMoved(const cv::Mat &first, const cv::Mat &second, const cv::Mat &firstMove, const cv::Mat &secondMove,
                                     double fraction) const
{
    return celsAlong(first, second, fraction, [&](size_t i, cv::Mat *reached) {
        return moveByFlow(i == 0 ? first : second, i == 0 ? firstMove : secondMove, 1.0, reached);
    });
}

AlignedPair MotionAligner::celsAlong(const cv::Mat &first, const cv::Mat &second, double fraction,
                                     const std::function<cv::Mat(size_t, cv::Mat *)> &move) const
{
    // Each cel moved forward along its own flow, the two side by side, with
    // the destinations each one reached.
    cv::Mat movedFirst, movedSecond, reachedFirst, reachedSecond;
    runSideBySide(2, sideBySideThreads(), [&](size_t i) {
        if (i == 0)
            movedFirst = move(0, &reachedFirst);
        else
            movedSecond = move(1, &reachedSecond);
    });

    // Where a cel's own pixels did not reach (a limb uncovers what was
    // behind it), the other cel's moved pixels stand in, and where neither
    // did, the cross-fade. So (1 − t) × first + t × second is, per pixel,
    // the weighted mean of the moved cels that reached it.
    cv::Mat crossFade;
    cv::addWeighted(first, 1.0 - fraction, second, fraction, 0.0, crossFade);
    AlignedPair pair{crossFade, crossFade.clone()};
    for (int y = 0; y < first.rows; ++y) {
        const cv::Vec3f *a = movedFirst.ptr<cv::Vec3f>(y), *b = movedSecond.ptr<cv::Vec3f>(y);
        const uchar *ra = reachedFirst.ptr<uchar>(y), *rb = reachedSecond.ptr<uchar>(y);
        cv::Vec3f *p = pair.first.ptr<cv::Vec3f>(y), *q = pair.second.ptr<cv::Vec3f>(y);
        for (int x = 0; x < first.cols; ++x) {
            if (ra[x])
                p[x] = a[x];
            else if (rb[x])
                p[x] = b[x];
            if (rb[x])
                q[x] = b[x];
            else if (ra[x])
                q[x] = a[x];
        }
    }
    if (m_motion.warpShare < 1.0) {
        cv::addWeighted(pair.first, m_motion.warpShare, first, 1.0 - m_motion.warpShare, 0.0, pair.first);
        cv::addWeighted(pair.second, m_motion.warpShare, second, 1.0 - m_motion.warpShare, 0.0, pair.second);
    }
    return pair;
}

namespace {
constexpr size_t kMaxCalibrationTriplets = 6;
constexpr double kSwitchMargin = 0.95; // another candidate must be 5 % better than the default
// Cels with nothing to calibrate on (two drawings, say: two keys at ×4):
// the flow blended ¾ with the cross-fade. On twelve two-drawing synthetic
// cel cuts of our own at ×4 (make-synthetic-sequence --style cel, seeds
// 300-311, motion 0.02-0.06) share ¾ scored +0.45 dB over the best
// baseline against +0.33 for the flow alone, −0.51 for ½ and −1.90 for ¼
// (docs/quality.md, "Cels with nothing to calibrate on").
constexpr double kUncalibratedCelWarpShare = 0.75;

// `count` of `items`, spread evenly over them.
std::vector<size_t> spreadOver(const std::vector<size_t> &items, size_t count)
{
    const size_t n = std::min(count, items.size());
    std::vector<size_t> picked;
    for (size_t k = 0; k < n; ++k)
        picked.push_back(items[k * items.size() / n]);
    return picked;
}

// Calibration's last step: whether `motion` moved straight beats it along
// arcs through the drawings around by more than 5 %, on the cut's triplets
// that have a drawing on each side (compared at `scale`, as the rest of
// calibration). Without such triplets, arcs stay.
bool straightIsBetter(const std::vector<cv::Mat> &drawings, DrawingMode mode, const MotionSettings &motion, double scale,
                      const std::shared_ptr<FlowMemo> &memo)
{
    std::vector<size_t> starts;
    for (size_t i = 2; i + 4 < drawings.size(); ++i)
        if (cv::norm(drawings[i], drawings[i + 2], cv::NORM_INF) > 0 && drawingsAround(drawings, int(i), int(i + 2)).complete())
            starts.push_back(i);
    if (starts.empty())
        return false;
    const std::vector<size_t> checked = spreadOver(starts, kMaxCalibrationTriplets);
    std::map<size_t, cv::Mat> compared;
    for (size_t i : checked)
        for (size_t j : {i - 2, i, i + 1, i + 2, i + 4})
            if (!compared.count(j)) {
                if (scale < 1.0)
                    cv::resize(drawings[j], compared[j], cv::Size(), scale, scale, cv::INTER_AREA);
                else
                    compared[j] = drawings[j];
            }

    // (triplet, straight or arcs) side by side, summed in a fixed order.
    MotionSettings alongArcs = motion;
    alongArcs.arcs = true;
    std::vector<double> scores(2 * checked.size());
    runSideBySide(scores.size(), sideBySideThreads(), [&](size_t task) {
        const size_t i = checked[task / 2];
        const bool arcs = task % 2 == 1;
        MotionAligner aligner(mode, arcs ? alongArcs : motion, memo);
        const DrawingsAround around{compared.at(i - 2), compared.at(i + 4)};
        const cv::Mat predicted = aligner.inbetweensAt(compared.at(i), compared.at(i + 2), {0.5}, arcs ? around : DrawingsAround{}).front();
        const cv::Mat &target = compared.at(i + 1);
        if (mode == DrawingMode::Scan) {
            scores[task] = chamferTerms(predicted, target, kLineThreshold).chamfer();
            return;
        }
        cv::Mat diff;
        cv::subtract(predicted, target, diff, cv::noArray(), CV_64F);
        scores[task] = diff.dot(diff);
    });
    double straight = 0, arcs = 0;
    for (size_t k = 0; k < checked.size(); ++k) {
        straight += scores[2 * k];
        arcs += scores[2 * k + 1];
    }
    return straight < kSwitchMargin * arcs;
}
} // namespace

MotionSettings calibrateMotion(const std::vector<cv::Mat> &drawings, DrawingMode mode)
{
    std::vector<MotionSettings> flows;
    if (mode == DrawingMode::Scan) {
        flows = {{MotionFlow::Fused, 0}, {MotionFlow::Blur, 0.01}, {MotionFlow::Blur, 0.02}, {MotionFlow::DistanceField, 0}, {MotionFlow::Hold, 0}};
    } else {
        flows = {{MotionFlow::Blur, 0.005}, {MotionFlow::Blur, 0.01}, {MotionFlow::Hold, 0}};
    }
    // Cels: every flow is also tried blended with the cross-fade. The flow is
    // measured once per candidate; the blends only re-weigh its warps.
    const std::vector<double> shares = mode == DrawingMode::Scan ? std::vector<double>{1.0} : std::vector<double>{1.0, 0.75, 0.5, 0.25};

    std::vector<size_t> starts;
    for (size_t i = 0; i + 2 < drawings.size(); ++i)
        if (cv::norm(drawings[i], drawings[i + 2], cv::NORM_INF) > 0)
            starts.push_back(i);
    if (starts.empty()) {
        MotionSettings fallback = flows.front();
        fallback.arcs = true; // as every moving pick, unless the cut shows otherwise
        if (mode != DrawingMode::Scan)
            fallback.warpShare = kUncalibratedCelWarpShare;
        return fallback;
    }
    const std::vector<size_t> checked = spreadOver(starts, kMaxCalibrationTriplets);

    // The checked triplets' drawings, as compared. Every candidate is
    // described relative to the drawing's size (blur and distance-field
    // reach as a share of the shorter side, warp shares), so a large scan
    // is compared on smaller copies and the pick carries over: at full size
    // nine A4 scans at 300 dpi took about a minute on one core.
    const int shorterSide = std::min(drawings.front().cols, drawings.front().rows);
    const double scale = shorterSide > kCalibrationShorterSide ? double(kCalibrationShorterSide) / shorterSide : 1.0;
    std::map<size_t, cv::Mat> compared;
    for (size_t i : checked) {
        for (size_t j : {i, i + 1, i + 2}) {
            if (compared.count(j))
                continue;
            if (scale < 1.0)
                cv::resize(drawings[j], compared[j], cv::Size(), scale, scale, cv::INTER_AREA);
            else
                compared[j] = drawings[j];
        }
    }
    std::vector<cv::Mat> crossFades; // cels: the same for every flow
    if (mode != DrawingMode::Scan) {
        for (size_t i : checked) {
            cv::Mat crossFade;
            cv::addWeighted(compared.at(i), 0.5, compared.at(i + 2), 0.5, 0.0, crossFade);
            crossFades.push_back(crossFade);
        }
    }

    auto sharesOf = [&](const MotionSettings &flow) {
        return flow.flow == MotionFlow::Hold ? std::vector<double>{1.0} : shares;
    };
    // Each (candidate, triplet) is scored on its own, with its own aligner,
    // side by side; the scores are summed afterwards in a fixed order, so
    // the pick does not depend on the number of threads. The aligners share
    // their flows (the fused candidate, first, measures the three single
    // flows after it; the arcs' last step the pairs' flows again): a flow
    // from the memo is the one measured afresh, bit for bit.
    const auto memo = std::make_shared<FlowMemo>();
    const size_t tasks = flows.size() * checked.size();
    std::vector<std::vector<double>> taskScores(tasks);
    runSideBySide(tasks, sideBySideThreads(), [&](size_t task) {
        const MotionSettings &flow = flows[task / checked.size()];
        const size_t k = task % checked.size();
        const size_t i = checked[k];
        const cv::Mat &first = compared.at(i), &target = compared.at(i + 1), &last = compared.at(i + 2);
        std::vector<double> &scores = taskScores[task];
        MotionAligner aligner(mode, flow, memo);
        if (mode == DrawingMode::Scan) {
            // Line art is judged on the first drawing moved alone.
            scores = {chamferTerms(aligner.firstTowardMiddle(first, last), target, kLineThreshold).chamfer()};
            return;
        }
        const AlignedPair pair = aligner.alignTowardMiddle(first, last);
        cv::Mat warpMean;
        cv::addWeighted(pair.first, 0.5, pair.second, 0.5, 0.0, warpMean);
        for (double share : sharesOf(flow)) {
            cv::Mat predicted, diff;
            cv::addWeighted(warpMean, share, crossFades[k], 1.0 - share, 0.0, predicted);
            cv::subtract(predicted, target, diff, cv::noArray(), CV_64F);
            scores.push_back(diff.dot(diff));
        }
    });

    MotionSettings best = flows.front();
    double defaultScore = -1, bestScore = 0;
    for (size_t c = 0; c < flows.size(); ++c) {
        const std::vector<double> tried = sharesOf(flows[c]);
        std::vector<double> scores(tried.size(), 0.0);
        for (size_t k = 0; k < checked.size(); ++k)
            for (size_t s = 0; s < tried.size(); ++s)
                scores[s] += taskScores[c * checked.size() + k][s];
        for (size_t s = 0; s < tried.size(); ++s) {
            MotionSettings candidate = flows[c];
            candidate.warpShare = tried[s];
            if (defaultScore < 0) {
                defaultScore = bestScore = scores[s];
            } else if (scores[s] < bestScore) {
                bestScore = scores[s];
                best = candidate;
            }
        }
    }
    MotionSettings chosen = bestScore < kSwitchMargin * defaultScore ? best : flows.front();
    // The last step measures only the chosen kind: its flows of the
    // triplets above are kept for it, the rest let go.
    memo->keepOnly(FlowMemo::kindOf(chosen));
    chosen.arcs = chosen.flow != MotionFlow::Hold && !straightIsBetter(drawings, mode, chosen, scale, memo);
    return chosen;
}
cv::Mat MotionAligner::firstTowardMiddle(const cv::Mat &first, const cv::Mat &second)
{
    if (m_mode != DrawingMode::Scan)
        return alignTowardMiddle(first, second).first;
    return moveLinesByFlow(first, flow(first, second), 0.5);
}

cv::Mat arcDisplacement(const cv::Mat &toOther, const cv::Mat &toBefore, const cv::Mat &afterFromOther, double t)
{
    CV_Assert(toOther.type() == CV_32FC2 && toBefore.type() == CV_32FC2 && afterFromOther.type() == CV_32FC2);
    CV_Assert(toBefore.size() == toOther.size() && afterFromOther.size() == toOther.size());
    const int W = toOther.cols, H = toOther.rows;
    // w is the neighbour's flow where the pixel lands on the other drawing.
    cv::Mat after;
    cv::remap(afterFromOther, after, landingPoints(toOther), cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);

    const float towardBefore = float(0.5 * (t - 2 * t * t + t * t * t)), towardAfter = float(0.5 * (t * t * t - t * t));
    const float limit = float(0.5 * std::min(t, 1.0 - t)), straight = float(t);
    cv::Mat out(toOther.size(), CV_32FC2);
    for (int y = 0; y < H; ++y) {
        const cv::Vec2f *f = toOther.ptr<cv::Vec2f>(y), *b = toBefore.ptr<cv::Vec2f>(y), *w = after.ptr<cv::Vec2f>(y);
        cv::Vec2f *d = out.ptr<cv::Vec2f>(y);
        for (int x = 0; x < W; ++x) {
            const float fx = f[x][0], fy = f[x][1];
            float cx = towardBefore * (-b[x][0] - fx) + towardAfter * (w[x][0] - fx);
            float cy = towardBefore * (-b[x][1] - fy) + towardAfter * (w[x][1] - fy);
            const float n2 = cx * cx + cy * cy, most = limit * std::sqrt(fx * fx + fy * fy);
            if (n2 > most * most) {
                const float shrink = most / std::sqrt(n2);
                cx *= shrink;
                cy *= shrink;
            }
            d[x] = cv::Vec2f(straight * fx + cx, straight * fy + cy);
        }
    }
    return out;
}

cv::Mat MotionAligner::knownFlow(uint64_t from, uint64_t to) const
{
    for (const KnownFlow &known : m_lastArcFlows)
        if (known.from == from && known.to == to)
            return known.flow;
    return cv::Mat();
}

MotionAligner::ArcFlows MotionAligner::arcFlows(const cv::Mat &first, const cv::Mat &second, const DrawingsAround &around,
                                                bool needBackward)
{
    const uint64_t firstKey = drawingKey(first), secondKey = drawingKey(second);
    const uint64_t beforeKey = drawingKey(around.before), afterKey = drawingKey(around.after);
    struct Needed {
        const cv::Mat &from, &to;
        uint64_t fromKey, toKey;
        cv::Mat *out;
    };
    ArcFlows flows;
    std::vector<Needed> needed = {{first, second, firstKey, secondKey, &flows.forward},
                                  {first, around.before, firstKey, beforeKey, &flows.firstToBefore},
                                  {second, around.after, secondKey, afterKey, &flows.secondToAfter}};
    if (needBackward)
        needed.push_back({second, first, secondKey, firstKey, &flows.backward});
    std::vector<const Needed *> missing;
    for (const Needed &n : needed) {
        *n.out = knownFlow(n.fromKey, n.toKey);
        if (n.out->empty())
            missing.push_back(&n);
    }
    std::vector<const cv::Mat *> ends; // each missing flow's from and to
    for (const Needed *n : missing) {
        ends.push_back(&n->from);
        ends.push_back(&n->to);
    }
    const auto in = ends.empty() ? std::vector<std::shared_ptr<const FlowInputs>>{} : inputsOf(ends);
    for (size_t k = 0; k < missing.size(); k += 2) {
        const FlowInputs &aFrom = *in[2 * k], &aTo = *in[2 * k + 1];
        cv::Mat *aOut = missing[k]->out;
        if (k + 1 == missing.size()) {
            *aOut = flowWith(*m_dis, aFrom, aTo);
            break;
        }
        const FlowInputs &bFrom = *in[2 * k + 2], &bTo = *in[2 * k + 3];
        cv::Mat *bOut = missing[k + 1]->out;
        forwardAndBackward([&](cv::DISOpticalFlow &dis) { *aOut = flowWith(dis, aFrom, aTo); },
                           [&](cv::DISOpticalFlow &dis) { *bOut = flowWith(dis, bFrom, bTo); });
    }
    m_lastArcFlows.clear();
    for (const Needed &n : needed)
        m_lastArcFlows.push_back({n.fromKey, n.toKey, *n.out});
    return flows;
}

// Going back from the second drawing, time runs the other way: its
// drawing "before" is the one after the pair, and the first's "after" the
// one before.
cv::Mat MotionAligner::ArcFlows::firstMove(double fraction) const
{
    return arcDisplacement(forward, firstToBefore, secondToAfter, fraction);
}

cv::Mat MotionAligner::ArcFlows::secondMove(double fraction) const
{
    return arcDisplacement(backward, secondToAfter, firstToBefore, 1.0 - fraction);
}

std::vector<cv::Mat> MotionAligner::inbetweensAlongArcs(const cv::Mat &first, const cv::Mat &second,
                                                        const std::vector<double> &fractions, const DrawingsAround &around)
{
    const bool lineArt = m_mode == DrawingMode::Scan;
    const bool needBackward = !lineArt || std::any_of(fractions.begin(), fractions.end(), [](double t) { return t > 0.5; });
    const ArcFlows flows = arcFlows(first, second, around, needBackward);
    std::vector<cv::Mat> out(fractions.size());
    for (size_t k = 0; k < fractions.size(); ++k) {
        const double t = fractions[k];
        if (lineArt) {
            out[k] = t <= 0.5 ? moveLinesByFlow(first, flows.firstMove(t), 1.0) : moveLinesByFlow(second, flows.secondMove(t), 1.0);
            continue;
        }
        const AlignedPair pair = celsMoved(first, second, flows.firstMove(t), flows.secondMove(t), t);
        cv::addWeighted(pair.first, 1.0 - t, pair.second, t, 0.0, out[k]);
    }
    return out;
}

std::vector<cv::Mat> MotionAligner::inbetweensAt(const cv::Mat &first, const cv::Mat &second, const std::vector<double> &fractions,
                                                 const DrawingsAround &around)
{
    if (m_motion.arcs && m_motion.flow != MotionFlow::Hold && around.complete())
        return inbetweensAlongArcs(first, second, fractions, around);
    std::vector<cv::Mat> out(fractions.size());
    if (m_mode == DrawingMode::Scan) {
        // The first drawing's frames and the second's, each from its own
        // flow; the backward flow is measured only if some frame needs it.
        const auto in = inputsOf({&first, &second});
        auto firstFrames = [&](cv::DISOpticalFlow &dis) {
            const cv::Mat forward = flowWith(dis, *in[0], *in[1]);
            for (size_t k = 0; k < fractions.size(); ++k)
                if (fractions[k] <= 0.5)
                    out[k] = moveLinesByFlow(first, forward, fractions[k]);
        };
        auto secondFrames = [&](cv::DISOpticalFlow &dis) {
            const cv::Mat backward = flowWith(dis, *in[1], *in[0]);
            for (size_t k = 0; k < fractions.size(); ++k)
                if (fractions[k] > 0.5)
                    out[k] = moveLinesByFlow(second, backward, 1.0 - fractions[k]);
        };
        if (std::any_of(fractions.begin(), fractions.end(), [](double t) { return t > 0.5; }))
            forwardAndBackward(firstFrames, secondFrames);
        else
            firstFrames(*m_dis);
        return out;
    }
    cv::Mat forward, backward;
    bothFlows(first, second, &forward, &backward);
    for (size_t k = 0; k < fractions.size(); ++k) {
        const double t = fractions[k];
        const AlignedPair pair = celsToward(first, second, forward, backward, t);
        cv::addWeighted(pair.first, 1.0 - t, pair.second, t, 0.0, out[k]);
    }
    return out;
}

std::vector<MovedPair> MotionAligner::lineArtPairsAt(const cv::Mat &first, const cv::Mat &second,
                                                     const std::vector<double> &fractions, const DrawingsAround &around)
{
    CV_Assert(m_mode == DrawingMode::Scan);
    std::vector<MovedPair> out(fractions.size());
    auto place = [&](size_t k, cv::Mat fromFirst, cv::Mat fromSecond) {
        out[k] = fractions[k] <= 0.5 ? MovedPair{std::move(fromFirst), std::move(fromSecond)}
                                     : MovedPair{std::move(fromSecond), std::move(fromFirst)};
    };
    if (m_motion.arcs && m_motion.flow != MotionFlow::Hold && around.complete()) {
        const ArcFlows flows = arcFlows(first, second, around, true);
        for (size_t k = 0; k < fractions.size(); ++k)
            place(k, moveLinesByFlow(first, flows.firstMove(fractions[k]), 1.0),
                  moveLinesByFlow(second, flows.secondMove(fractions[k]), 1.0));
        return out;
    }
    cv::Mat forward, backward;
    bothFlows(first, second, &forward, &backward);
    for (size_t k = 0; k < fractions.size(); ++k)
        place(k, moveLinesByFlow(first, forward, fractions[k]), moveLinesByFlow(second, backward, 1.0 - fractions[k]));
    return out;
}

cv::Mat warpByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction)
{
    CV_Assert(flow.type() == CV_32FC2 && flow.size() == image.size());
    cv::Mat out;
    cv::remap(image, out, landingPoints(flow, -float(fraction)), cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar::all(1.0));
    return out;
}

namespace {
// How near its own motion must bring a hole's sampled source for the hole
// to keep that source's value (moveBy, step 2). Line art keeps 1 px: at 2
// a line that moved less than about twice its width left a copy of itself
// behind (shared line art 0.842 → 0.837 at ×2 and 0.827 → 0.824 at ×4 from
// the motion alone, our own sequences level; 0.5 and 1.5 px no better).
// Cels keep 2 px: at 1 the blink's cels lost 0.8 dB (docs/quality.md, "A
// closer hole fill for line art").
constexpr float kLineMaxMiss = 1.0f;
constexpr float kCelMaxMiss = 2.0f;

cv::Mat moveBy(const cv::Mat &image, const cv::Mat &flow, double fraction, cv::Mat *reached, float maxMiss);
} // namespace

cv::Mat moveLinesByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction)
{
    return moveBy(image, flow, fraction, nullptr, kLineMaxMiss);
}

cv::Mat moveByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction, cv::Mat *reached)
{
    return moveBy(image, flow, fraction, reached, kCelMaxMiss);
}

namespace {
cv::Mat moveBy(const cv::Mat &image, const cv::Mat &flow, double fraction, cv::Mat *reached, float maxMiss)
{
    CV_Assert(image.type() == CV_32FC3 && flow.type() == CV_32FC2 && flow.size() == image.size());
    const int W = image.cols, H = image.rows;
    const float k = float(fraction);
    cv::Mat out(image.size(), CV_32FC3, cv::Scalar::all(1.0));

    // 1. Where each pixel lands: every destination takes the source that
    //    reached it, the darkest where several did (ink covers paper). Its
    //    value is copied, never blended: lines keep their weight and
    //    darkness.
    constexpr float kNothingLanded = -1.f; // below any pixel's darkness
    cv::Mat darkness(image.size(), CV_32F, cv::Scalar::all(kNothingLanded));
    cv::Mat source(image.size(), CV_32FC2, cv::Scalar::all(0));
    for (int y = 0; y < H; ++y) {
        const cv::Vec3f *src = image.ptr<cv::Vec3f>(y);
        const cv::Vec2f *f = flow.ptr<cv::Vec2f>(y);
        for (int x = 0; x < W; ++x) {
            const int tx = int(std::floor(float(x) + k * f[x][0] + 0.5f));
            const int ty = int(std::floor(float(y) + k * f[x][1] + 0.5f));
            if (tx < 0 || tx >= W || ty < 0 || ty >= H)
                continue;
            const float dark = 1.f - (0.299f * src[x][0] + 0.587f * src[x][1] + 0.114f * src[x][2]);
            float &best = darkness.at<float>(ty, tx);
            if (dark > best) {
                best = dark;
                out.at<cv::Vec3f>(ty, tx) = src[x];
                source.at<cv::Vec2f>(ty, tx) = cv::Vec2f(float(x), float(y));
            }
        }
    }
    if (reached)
        cv::compare(darkness, kNothingLanded, *reached, cv::CMP_GT);

    // 2. Destinations nothing reached (where the flow stretches a line, or
    //    uncovers paper) take the Gaussian-weighted mean source of their
    //    landed neighbours, σ = 1 px, else 2, else 4: a normalised
    //    convolution, evaluated at the holes only. Gaps a stretch leaves are
    //    a pixel or two wide; what is left wider is uncovered paper and stays
    //    white (filling from further, up to 32 px, changed no score in
    //    tools/quality-lab). The value there is kept only where the sampled
    //    pixel's own motion brings it to within maxMiss of the destination:
    //    that keeps a stretched line continuous and drops the ghost a hole
    //    would otherwise copy from where a moving line was.
    struct Kernel {
        int radius;
        std::vector<double> weights; // (2r+1)², row by row
        double sum = 0;
    };
    std::vector<Kernel> kernels;
    for (int sigma : {1, 2, 4}) {
        Kernel kernel{3 * sigma, {}};
        for (int dy = -kernel.radius; dy <= kernel.radius; ++dy)
            for (int dx = -kernel.radius; dx <= kernel.radius; ++dx) {
                kernel.weights.push_back(std::exp(-double(dx * dx + dy * dy) / (2.0 * sigma * sigma)));
                kernel.sum += kernel.weights.back();
            }
        kernels.push_back(std::move(kernel));
    }
    auto flowAt = [&](float x, float y) { // bilinear, inside the drawing
        x = std::min(std::max(x, 0.f), float(W - 1));
        y = std::min(std::max(y, 0.f), float(H - 1));
        const int x0 = int(x), y0 = int(y);
        const int x1 = std::min(x0 + 1, W - 1), y1 = std::min(y0 + 1, H - 1);
        const float ax = x - float(x0), ay = y - float(y0);
        const cv::Vec2f top = flow.at<cv::Vec2f>(y0, x0) * (1 - ax) + flow.at<cv::Vec2f>(y0, x1) * ax;
        const cv::Vec2f bottom = flow.at<cv::Vec2f>(y1, x0) * (1 - ax) + flow.at<cv::Vec2f>(y1, x1) * ax;
        return top * (1 - ay) + bottom * ay;
    };
    for (int y = 0; y < H; ++y) {
        const float *landedRow = darkness.ptr<float>(y);
        for (int x = 0; x < W; ++x) {
            if (landedRow[x] > kNothingLanded)
                continue;
            for (const Kernel &kernel : kernels) {
                const int r = kernel.radius;
                double weight = 0, sx = 0, sy = 0;
                for (int dy = -r; dy <= r; ++dy) {
                    const int yy = y + dy;
                    if (yy < 0 || yy >= H)
                        continue;
                    const float *d = darkness.ptr<float>(yy);
                    const cv::Vec2f *s = source.ptr<cv::Vec2f>(yy);
                    const double *g = &kernel.weights[size_t((dy + r) * (2 * r + 1))];
                    for (int dx = -r; dx <= r; ++dx) {
                        const int xx = x + dx;
                        if (xx < 0 || xx >= W || d[xx] <= kNothingLanded)
                            continue;
                        weight += g[dx + r];
                        sx += g[dx + r] * s[xx][0];
                        sy += g[dx + r] * s[xx][1];
                    }
                }
                if (weight <= 1e-3 * kernel.sum)
                    continue; // nothing landed near enough: try wider
                const float px = float(sx / weight), py = float(sy / weight);
                const cv::Vec2f f = flowAt(px, py);
                const float mx = px + k * f[0] - float(x), my = py + k * f[1] - float(y);
                const int nx = int(std::floor(px + 0.5f)), ny = int(std::floor(py + 0.5f));
                if (mx * mx + my * my <= maxMiss * maxMiss && nx >= 0 && nx < W && ny >= 0 && ny < H) {
                    out.at<cv::Vec3f>(y, x) = image.at<cv::Vec3f>(ny, nx);
                    if (reached)
                        reached->at<uchar>(y, x) = 255;
                }
                break;
            }
        }
    }
    return out;
}
} // namespace

cv::Mat cleanLineArt(const cv::Mat &rgb, double paperLevel)
{
    cv::Mat out;
    // v' = min(1, v / paperLevel): paper and haze above paperLevel → 1.
    rgb.convertTo(out, CV_32F, 1.0 / paperLevel);
    cv::min(out, 1.0, out);
    return out;
}

} // namespace ib
