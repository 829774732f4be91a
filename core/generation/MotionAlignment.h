#pragma once
// Motion-aligned inputs: both drawings moved halfway toward each other
// along dense optical flow, so a network only has to learn the correction
// (what flow gets wrong: occlusion, line weight, topology) instead of the
// whole motion. An improvement over the paper measured in docs/quality.md;
// the paper's presets feed the raw drawings.
//
// How a drawing is moved depends on what it is:
// - Line art (scan mode) is warped forward: every pixel travels along the
//   flow measured at that pixel. Backward warping samples the flow at the
//   destination, which for a limb that moves further than its own width
//   is the flow of the paper beside it, and smears or doubles the line.
//   Moving each pixel by its own flow keeps lines at their weight, and
//   paper stays exactly white where no line lands.
// - Painted cels (cel mode) are moved forward the same way, both toward
//   each other; where one cel's pixels reach nothing (what a moving limb
//   uncovers), the other's stand in, and the inbetween is the two moved
//   cels' mean (blended with the cross-fade by the cut's warp share).
//   Backward warping (the optical-flow baseline) tore and ghosted moving
//   parts the same way it smears lines. Moving them forward measured
//   0.12 dB better on average over the shared colour sequences at ×2, and
//   0.87 dB on `synfig_eye_open` (docs/quality.md, "Cels moved forward").
//
// Not thread-safe: owns up to two cv::DISOpticalFlow objects (one per
// direction, which it runs side by side) and the inputs of the drawings
// it last measured; use one instance per thread (instances on several
// threads may share one FlowMemo).

#include "generation/Interpolator.h"
#include "io/Cut.h"

#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ib {

// What the flow is measured on, chosen per cut by calibrateMotion().
enum class MotionFlow {
    Blur,          // the drawings' gray blurred by σ = blur × shorter side
    DistanceField, // line art: distance to the nearest line (follows strokes far)
    Hold,          // no motion: the drawings are not moved
    // Line art: the flows on the drawings blurred by 1 % and 2 % and on the
    // distance field, fused region by region (fuseLineFlows) by where each
    // carries the lines: one flow is rarely right for a whole drawing (a
    // wide blur finds a limb's large move and misses an eyelid's small one).
    Fused,
};
const char *motionFlowName(MotionFlow f);
bool parseMotionFlow(const std::string &name, MotionFlow *out);

struct MotionSettings {
    MotionFlow flow = MotionFlow::Blur;
    double blur = 0; // fraction of the shorter side; 0: the mode's default
    // Cels only: each aligned drawing is warpShare × its move plus
    // (1 − warpShare) × the drawing itself, so the mean of the pair is that
    // blend of the optical-flow inbetween and the cross-fade. Where the flow
    // is unsure, the blend's errors partly cancel (PSNR), and a per-cut
    // share measured better than either end on ../shared/data
    // (docs/quality.md). Line art is always moved whole (moveLinesByFlow).
    double warpShare = 1.0;
    // Each pixel moves along the curve through the drawings before and
    // after the pair (uniform Catmull-Rom: the paths' arcs and their ease in
    // and out) instead of the straight line between the two, where the cut
    // has both neighbours (DrawingsAround). Calibration sets it unless the
    // cut's own drawings say otherwise; false here, so a value built by
    // hand, or read from a model made before arcs, moves straight.
    // Measured in docs/quality.md, "Arcs through the drawings around".
    bool arcs = false;
};

// Where a pixel of drawing a (time 0) lies at time t of its way to drawing
// b (time 1) on the uniform Catmull-Rom curve through a's neighbours:
// tF + c(t), with F = flow(a → b) and c(t) the curve's departure from the
// straight line,
//   c(t) = ½[(t − 2t² + t³)(u − F) + (t³ − t²)(w − F)],
// u = p_a − p_before = −flow(a → before), w = p_after − p_b =
// flow(b → after) taken where the pixel lands on b. c is limited to
// ½·min(t, 1 − t)·|F| (a quarter of the move at ½): a flow that fails on a
// neighbour, which drawings that change shape make likely, cannot throw a
// line further than that. With constant speed (u = w = F) c is 0.
// All fields CV_32FC2 of one size; returns the displacement for
// moveByFlow(image, d, 1.0).
cv::Mat arcDisplacement(const cv::Mat &toOther, const cv::Mat &toBefore, const cv::Mat &afterFromOther, double t);

// Line-art flows from `from` to `to` fused into one. Each candidate is
// scored at every line edge of `from` (ink, gray < 0.99, next to paper) by
// the distance from where it carries that edge to the nearest line edge of
// `to`, averaged over the edges within σ = 0.5 % of the shorter side. The
// candidates are weighed by exp(−(score − best score) / 1 px), the weights
// smoothed over the same σ so that neighbouring pixels of a line move
// alike (a hard switch between flows tears lines apart), and the flows
// averaged by them. Away from the lines (no edge within about 4σ)
// candidates[fallback] alone. Candidates: CV_32FC2 of the drawings' size;
// drawings CV_32FC3 RGB [0,1]. Measured in docs/quality.md, "Flows fused
// region by region".
cv::Mat fuseLineFlows(const std::vector<cv::Mat> &candidates, const cv::Mat &from, const cv::Mat &to, size_t fallback = 0);

// The motion in words, for the person who trained or generated: "flow on
// drawings blurred by 1 % of their size", "none (drawings held)"...
std::string describeMotion(const MotionSettings &motion, DrawingMode mode);

struct AlignedPair {
    cv::Mat first;   // first drawing moved halfway toward the second
    cv::Mat second;  // second drawing moved halfway toward the first
};

// A line-art pair's two drawings moved to one place between them: `nearer`
// is the one the motion alone takes that frame from (the first drawing up
// to ½, the second beyond), `farther` the other.
struct MovedPair {
    cv::Mat nearer;
    cv::Mat farther;
};

// A drawing known by its contents: a 64-bit hash of its size, type and
// bytes (a multiply-xorshift over 8-byte words; about 2 ms for a 1280×800
// RGB float drawing, against 0.1 s for one flow). Drawings that hash alike
// are taken for the same; for drawings that differ that happens once in
// about 2^64.
uint64_t drawingKey(const cv::Mat &m);

// Flows already measured, known by their two drawings' contents
// (drawingKey) and what they were measured on, for aligners that work on
// the same drawings with different settings (calibration's candidates):
// the fused flow's three are the single-flow candidates' flows. It keeps
// every flow measured, or only those of the kinds it is told to keep.
// Thread-safe: aligners on several threads may share one; two that need
// the same flow at once may both measure it.
class FlowMemo {
public:
    struct Kind {
        MotionFlow flow = MotionFlow::Blur;
        double blur = 0; // Blur only
        bool operator<(const Kind &o) const;
        bool operator==(const Kind &o) const;
    };
    struct Key {
        uint64_t from = 0, to = 0;
        Kind kind;
        bool operator<(const Key &o) const;
    };
    static Kind kindOf(const MotionSettings &motion);

    cv::Mat find(const Key &key) const; // empty if not kept
    void keep(const Key &key, const cv::Mat &flow);
    // From now on only flows of `kind` are kept; the others are dropped.
    void keepOnly(const Kind &kind);

private:
    mutable std::mutex m_mutex;
    std::map<Key, cv::Mat> m_flows;
    bool m_onlyOneKind = false;
    Kind m_kind;
};

class MotionAligner {
public:
    // With a memo, each flow is looked up there before it is measured, and
    // kept there after (a fused flow's three too).
    explicit MotionAligner(DrawingMode mode = DrawingMode::Cel, MotionSettings motion = {}, std::shared_ptr<FlowMemo> memo = nullptr);

    // Flow from `from` to `to` (CV_32FC2): from(p) ≈ to(p + flow(p)).
    // Line art has texture only on its lines; the drawings are blurred first
    // so the flow is defined around lines too and follows strokes that move
    // more than their own width. Line art gets a wider blur (σ = 1 % of the
    // shorter side) than cels (0.5 %): measured on ../shared/data, the wider
    // blur finds the large limb motions of run cycles (docs/quality.md).
    cv::Mat flow(const cv::Mat &from, const cv::Mat &to);

    AlignedPair alignTowardMiddle(const cv::Mat &first, const cv::Mat &second);
    // alignTowardMiddle(first, second).first alone; for line art one flow
    // instead of two (a cel's holes are filled from the other cel).
    cv::Mat firstTowardMiddle(const cv::Mat &first, const cv::Mat &second);

    // Inbetweens of one pair at `fractions` of the way from first to second,
    // each made from the two drawings themselves, with the flows measured
    // once for all of them. Line art: up to ½ the first drawing's lines
    // moved fraction × flow, beyond ½ the second's moved back (1 − fraction)
    // × its flow: the nearer drawing has the lines the inbetween shows (a
    // lid that closes, a hand that turns) and the shorter, surer move. Cels:
    // (1 − fraction) × the first moved forward plus fraction × the second
    // moved back, each blended with itself by the warp share. At ½ this is
    // firstTowardMiddle (line art) and the mean of alignTowardMiddle (cels),
    // pixel for pixel.
    // With MotionSettings::arcs and both neighbours in `around`, each
    // drawing moves along arcDisplacement() instead (two flows more per
    // pair); else `around` is not looked at.
    std::vector<cv::Mat> inbetweensAt(const cv::Mat &first, const cv::Mat &second, const std::vector<double> &fractions,
                                      const DrawingsAround &around = {});
    // Line art only: at each of `fractions` both drawings moved there as
    // inbetweensAt moves them (along arcs where it would), so that each
    // pair's `nearer` is inbetweensAt's frame pixel for pixel. What an
    // erase-only correction looks at (NetworkInterpolator).
    std::vector<MovedPair> lineArtPairsAt(const cv::Mat &first, const cv::Mat &second, const std::vector<double> &fractions,
                                          const DrawingsAround &around = {});

    DrawingMode mode() const { return m_mode; }

    // Default blur per mode: line art 1 % of the shorter side, cels 0.5 %.
    static double defaultBlur(DrawingMode mode);

private:
    // The two cels moved `fraction` of the way toward each other along
    // their flows (moveByFlow), each with the other's moved pixels where
    // its own reached nothing and the cross-fade where neither did, then
    // blended with itself by warpShare. (1 − fraction) × first + fraction ×
    // second is the inbetween.
    AlignedPair celsToward(const cv::Mat &first, const cv::Mat &second, const cv::Mat &forward, const cv::Mat &backward,
                           double fraction) const;
    // The same with each cel's own displacement to the inbetween
    // (arcDisplacement) instead of a fraction of its flow.
    AlignedPair celsMoved(const cv::Mat &first, const cv::Mat &second, const cv::Mat &firstMove, const cv::Mat &secondMove,
                          double fraction) const;
    // Both: `move(0 or 1, reached)` moves the first or the second cel.
    AlignedPair celsAlong(const cv::Mat &first, const cv::Mat &second, double fraction,
                          const std::function<cv::Mat(size_t, cv::Mat *)> &move) const;
    // Arcs: the four flows of a pair and its neighbours, two at a time.
    // Pairs taken in order share two: this pair's second → after and
    // second → first are the next pair's first → second and first →
    // before, so the last pair's flows are remembered (m_lastArcFlows).
    struct ArcFlows {
        cv::Mat forward, backward; // first → second, second → first
        cv::Mat firstToBefore, secondToAfter;
        // Each drawing's displacement to the inbetween at `fraction` of the
        // way from the first to the second (arcDisplacement).
        cv::Mat firstMove(double fraction) const;
        cv::Mat secondMove(double fraction) const; // needs `backward`
    };
    ArcFlows arcFlows(const cv::Mat &first, const cv::Mat &second, const DrawingsAround &around, bool needBackward);
    std::vector<cv::Mat> inbetweensAlongArcs(const cv::Mat &first, const cv::Mat &second, const std::vector<double> &fractions,
                                             const DrawingsAround &around);
    void bothFlows(const cv::Mat &first, const cv::Mat &second, cv::Mat *forward, cv::Mat *backward);

    // What a drawing's flows are measured on for these settings (its
    // blurred gray, distance field, line edges), made once per drawing:
    // each drawing of a cut takes part in up to four flows, and at
    // 3200×2000 making its inputs took about as long as measuring a flow.
    struct FlowInputs;
    FlowInputs makeInputs(const cv::Mat &drawing, uint64_t key) const;
    // The inputs of each of `drawings` (in their order), made side by side
    // where they are not kept from the call before; afterwards only these
    // are kept, so pairs taken in order make each drawing's once and no
    // more than four drawings' are held. Known by drawingKey, as the flows.
    std::vector<std::shared_ptr<const FlowInputs>> inputsOf(const std::vector<const cv::Mat *> &drawings);
    // Reads only `from` and `to` and writes only `dis`: safe to run beside
    // another call with another DIS object.
    cv::Mat flowWith(cv::DISOpticalFlow &dis, const FlowInputs &from, const FlowInputs &to) const;
    // Runs the two side by side (runSideBySide) within the compute-thread
    // budget, the first with m_dis, the second with m_disBackward; on one
    // thread both in turn with m_dis.
    void forwardAndBackward(const std::function<void(cv::DISOpticalFlow &)> &forwardWork,
                            const std::function<void(cv::DISOpticalFlow &)> &backwardWork);

    // A flow between two drawings known by their contents (drawingKey), so
    // that a drawing freed and another made at its address is never taken
    // for it.
    struct KnownFlow {
        uint64_t from = 0, to = 0;
        cv::Mat flow;
    };
    cv::Mat knownFlow(uint64_t from, uint64_t to) const;

    DrawingMode m_mode;
    MotionSettings m_motion;
    std::vector<KnownFlow> m_lastArcFlows; // the last arcFlows' (the settings never change)
    std::vector<std::shared_ptr<const FlowInputs>> m_keptInputs; // the last inputsOf's
    std::shared_ptr<FlowMemo> m_memo;                               // may be null
    cv::Ptr<cv::DISOpticalFlow> m_dis;         // forward flows (and flow())
    cv::Ptr<cv::DISOpticalFlow> m_disBackward; // backward flows beside the forward ones; made when first needed
};

// Picks the motion settings for one cut from its own drawings: every
// candidate moves the outer drawings of the cut's triplets (f_i, f_i+1,
// f_i+2; holds skipped, at most six spread over the cut) to the middle, and
// the one closest to the real middle drawing wins — chamfer distance for
// line art, squared error of the two warps' mean for cels. The default
// (the first candidate) is kept unless another is more than 5 % better, so
// a cut whose triplets do not tell them apart keeps the default.
// Candidates: line art the three flows fused (the default), blur 1 %,
// blur 2 %, distance field, hold; cels blur 0.5 % (the default), 1 %, each
// with a warp share of 1, ¾, ½ or ¼, and hold.
// A moving pick then moves along arcs through the drawings around each
// pair, unless moving straight is more than 5 % better on the cut's
// triplets that have a drawing on each side (f_i−2 and f_i+4 around f_i,
// f_i+2); a cut without such triplets keeps the arcs.
// With fewer than three distinct drawings the default is returned.
// Drawings whose shorter side is above kCalibrationShorterSide are compared
// on copies scaled down to it (area averaging).
constexpr int kCalibrationShorterSide = 640;
MotionSettings calibrateMotion(const std::vector<cv::Mat> &drawings, DrawingMode mode);

// `image` sampled at x − fraction·flow(x); white outside (backward warp).
cv::Mat warpByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction);

// Line art moved forward along fraction·flow(p) from each pixel p: each
// destination takes the pixel that lands on it (the darkest, where several
// do). Destinations that nothing reaches, because the flow stretches a
// line or uncovers paper, take the mean source of their nearest landed
// neighbours, and keep that source's value only if its own motion brings
// it to within 1 px of them: stretched lines stay continuous (splatting
// the ink pixels alone left them dotted), and no ghost is left where a
// line moved away. Values are copied, never blended, so lines keep their
// darkness and weight; what nothing reaches is white.
cv::Mat moveLinesByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction);

// moveLinesByFlow for cels, and in `reached` (CV_8U, 255 or 0) the
// destinations that took a value: where a pixel landed, or a hole's sample
// passed the check, here within 2 px (a cel's fills are wider than lines).
// What is white elsewhere is not the drawing's paper but nothing at all,
// which cels fill from the other cel.
cv::Mat moveByFlow(const cv::Mat &image, const cv::Mat &flow, double fraction, cv::Mat *reached);

// Returns near-white paper to white and keeps lines as dark as the inputs:
// grey values above `paperLevel` become 1, darker ones are stretched so that
// `paperLevel` maps to white. For line drawings (scan mode).
cv::Mat cleanLineArt(const cv::Mat &rgb, double paperLevel = 0.8);

} // namespace ib
