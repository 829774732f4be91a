#pragma once
// Synthetic line animation: figures made of strokes that move in closed
// form, so a drawing exists at every real time t and a triplet
// (t0, t0 + h/2, t0 + h) is rendered exactly, with no interpolation of our
// own. Used by the tests, by tools/make_sample_cut (the bundled sample cut)
// and to make pre-training data the project may ship.
//
// Geometry is in scene units: 1 = the shorter side of the frame, origin at
// the frame centre, x to the right, y down. A scene therefore renders at any
// size and aspect ratio (a wider frame shows more of the sides).
// Time is in frames of the sequence (t = 0, 1, 2 ... are consecutive
// drawings); any real t is allowed.
//
// Output drawings follow ImageIo.h: CV_32FC3, RGB, [0,1], paper = 1.
//
// Thread-safety: every function here is pure (no global state; randomness
// comes from the seed) and may run concurrently on the same const scene.

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace ib {

// A scalar that changes over time, in closed form:
//   v(t) = base + velocity·t + amplitude·w(2π(frequency·t + phase))
// with w = sin, or |sin| when `rectified` (a bounce: the value touches
// `base` twice per period and never crosses it).
struct Track {
    double base = 0;
    double velocity = 0;
    double amplitude = 0;
    double frequency = 0;  // cycles per frame
    double phase = 0;      // in cycles
    bool rectified = false;

    static Track constant(double v) { Track k; k.base = v; return k; }
    static Track linear(double v0, double perFrame) { Track k; k.base = v0; k.velocity = perFrame; return k; }
    static Track sine(double centre, double amplitude, double frequency, double phase = 0)
    {
        Track k; k.base = centre; k.amplitude = amplitude; k.frequency = frequency; k.phase = phase; return k;
    }
    double at(double t) const;
};

struct PointTrack {
    Track x, y;
    static PointTrack constant(double x, double y) { return {Track::constant(x), Track::constant(y)}; }
    cv::Point2d at(double t) const { return {x.at(t), y.at(t)}; }
};

enum class ShapeKind {
    Bezier,       // open cubic Bézier chain: points = 3k+1 control points
    OpenCurve,    // open Catmull-Rom curve through `points` (≥ 2)
    ClosedCurve,  // closed Catmull-Rom curve through `points` (≥ 3)
    Ellipse,      // centre points[0], radii radiusX/radiusY, rotated by `angle`
    Limb,         // articulated chain: root points[0], segmentLengths, jointAngles
};

// One drawn element of a figure, in the figure's local coordinates.
struct SyntheticShape {
    ShapeKind kind = ShapeKind::OpenCurve;
    std::vector<PointTrack> points;  // every control point may move: a morph

    // Ellipse.
    Track radiusX = Track::constant(0.05), radiusY = Track::constant(0.05), angle;

    // Limb: segment i has length segmentLengths[i] and angle jointAngles[i]
    // (radians) relative to segment i−1 (segment 0: relative to the x axis);
    // the joints are drawn rounded, as an animator draws an elbow.
    std::vector<double> segmentLengths;
    std::vector<Track> jointAngles;
    // > 0: the limb is drawn as a tube of this width (two outlines and a
    // round end, filled with paper or the fill colour) instead of one stroke.
    double tubeWidth = 0;

    double lineWidth = 0.005;  // ink width, scene units
    // Pen pressure: 0 = even width; 1 = open strokes taper to nothing at the
    // ends and closed ones vary by ±25 % around the outline.
    double taper = 0;
    double taperPhase = 0;     // where a closed outline is thickest (cycles)
    bool inked = true;         // draw the outline
    bool inkFilled = false;    // a solid ink shape (pupils, shadows): closed shapes only
    // Closed shapes (ClosedCurve, Ellipse, tube Limbs) are opaque when
    // filled: they hide whatever was drawn before them (partial occlusion).
    // In the line style the fill is paper white.
    bool filled = true;
    cv::Vec3f fillColour{1.f, 1.f, 1.f};  // RGB; used by the cel style only
};

// A figure: shapes under one transform,
//   scene = position + R(rotation) · S · local
// where S = diag(scale·e^(−squash), scale·e^(squash)) is squash and stretch
// that keeps the area (squash > 0 stretches along local y, < 0 flattens),
// about the local origin: put the origin where the figure should stay put
// (a ball's contact point).
struct SyntheticFigure {
    PointTrack position;     // where the local origin is, scene units
    Track rotation;          // radians, about the local origin
    Track scale = Track::constant(1.0);
    Track squash;            // log aspect; 0 = none
    std::vector<SyntheticShape> shapes;  // drawn in order, later on top
};

enum class SyntheticStyle {
    Line,  // black ink on white paper (douga); fills are paper white
    Cel,   // flat colour fills inside closed shapes plus ink outlines
};

// What a scanned sheet adds. Off by default: clean drawings.
struct ScanLook {
    bool enabled = false;
    double grain = 0.015;      // std. dev. of per-pixel noise
    double paperTone = 0.02;   // how much darker than 1 the paper is, at most
    double inkValue = 0.08;    // brightness of the ink (0 = pure black)
    double blurSigma = 0.6;    // pixels; the scanner's softness
    // Each sheet is scanned on its own: the noise differs between frames but
    // is the same every time a given (seed, t) is rendered.
    std::uint64_t seed = 1;
};

struct SyntheticScene {
    std::vector<SyntheticFigure> figures;  // drawn in order, later in front
    SyntheticStyle style = SyntheticStyle::Line;
    cv::Vec3f inkColour{0.f, 0.f, 0.f};    // RGB
    ScanLook scan;
};

struct SceneOptions {
    int figureCount = 3;        // besides the occluder
    bool rigidMotion = true;    // translation and rotation
    bool nonRigidMotion = true; // bending limbs, morphing curves, squash and stretch
    bool occlusion = true;      // an opaque shape passing in front of the others
    // Largest distance a point travels between consecutive frames, scene
    // units (0.02 ≈ 10 px on a 512 px frame).
    double maxMotionPerFrame = 0.02;
    double minLineWidth = 0.003;  // scene units (1.5 px at 512)
    double maxLineWidth = 0.008;  // (4 px at 512)
    double figureSize = 1.0;      // figures' size relative to the defaults (line widths unchanged)
    SyntheticStyle style = SyntheticStyle::Line;
    bool scanLook = false;        // paper tone, grain, softness and grey ink, randomised
};

// A random scene of characters (head, body, bending arms and legs), closed
// blobs, Bézier strokes and bouncing balls with squash and stretch; the same
// seed and options give the same scene on every platform (own PRNG, no
// std:: distributions).
SyntheticScene randomScene(std::uint64_t seed, const SceneOptions &options = {});

// The drawing at time t. About 4 ms of CPU for a 512×512 line drawing,
// 8 ms in the cel style with the scan look.
cv::Mat renderFrame(const SyntheticScene &scene, double t, cv::Size size);

// One drawing per entry of `times`.
std::vector<cv::Mat> renderSequence(const SyntheticScene &scene, const std::vector<double> &times, cv::Size size);

// Frames t = 0, 1, ..., count−1.
std::vector<cv::Mat> renderFrames(const SyntheticScene &scene, int count, cv::Size size);

// The training triplet (t0, t0 + h/2, t0 + h): inputs first and last, exact
// target in the middle.
std::vector<cv::Mat> renderTriplet(const SyntheticScene &scene, double t0, double h, cv::Size size);

} // namespace ib
