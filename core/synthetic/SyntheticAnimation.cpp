#include "synthetic/SyntheticAnimation.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ib {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Shapes are filled without anti-aliasing on a canvas kSuper times larger
// and box-filtered down: the coverage is exact, strokes built from many
// pieces have no seams (OpenCV's LINE_AA blends each piece on its own and
// leaves grey joints), and line widths vary continuously rather than in
// whole pixels.
constexpr int kSuper = 4;
// Fractional bits of the coordinates handed to OpenCV, so positions move
// smoothly between supersampled pixels (the tests measure sub-pixel motion).
constexpr int kShift = 4;
constexpr double kShiftScale = double(1 << kShift);

// Distance between curve samples, in output pixels: fine enough that a
// polygon reads as a curve at the sizes we render.
constexpr double kSampleStep = 1.5;

// ---------------------------------------------------------------------------
// Randomness: SplitMix64 and our own mapping to doubles, because the
// std:: distributions differ between standard libraries and the same seed
// must give the same scene everywhere.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : m_state(seed ^ 0x5DEECE66DULL) {}
    std::uint64_t next()
    {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    int integer(int lo, int hi) { return std::min(hi, lo + int(uniform() * double(hi - lo + 1))); }
    bool chance(double p) { return uniform() < p; }
    double sign() { return chance(0.5) ? 1.0 : -1.0; }

private:
    std::uint64_t m_state;
};

std::uint64_t mix(std::uint64_t a, std::uint64_t b)
{
    Rng r(a * 0x9E3779B97F4A7C15ULL + b);
    return r.next();
}

// ---------------------------------------------------------------------------
// Geometry.
struct Sample {
    cv::Point2d p;   // supersampled canvas pixels
    double width;    // ink width, same units
};

struct Affine {
    double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;
    cv::Point2d apply(cv::Point2d p) const { return {a * p.x + b * p.y + tx, c * p.x + d * p.y + ty}; }
};

// local → canvas for one figure at time t.
Affine figureToCanvas(const SyntheticFigure &f, double t, cv::Size size)
{
    const double unit = std::min(size.width, size.height) * double(kSuper);
    const double rot = f.rotation.at(t);
    const double sc = f.scale.at(t);
    const double sq = f.squash.at(t);
    const double sx = sc * std::exp(-sq), sy = sc * std::exp(sq);
    const double cr = std::cos(rot), sr = std::sin(rot);
    const cv::Point2d pos = f.position.at(t);
    // Scene origin at the frame's centre; a supersampled pixel's centre is
    // where its output pixel's area starts plus half a small pixel, so the
    // box filter maps positions back without a shift.
    const double cx = size.width * 0.5 * kSuper - 0.5, cy = size.height * 0.5 * kSuper - 0.5;
    Affine m;
    m.a = unit * cr * sx;
    m.b = -unit * sr * sy;
    m.c = unit * sr * sx;
    m.d = unit * cr * sy;
    m.tx = cx + unit * pos.x;
    m.ty = cy + unit * pos.y;
    return m;
}

int samplesFor(double lengthCanvas)
{
    const double step = kSampleStep * kSuper;
    return std::clamp(int(std::ceil(lengthCanvas / step)), 2, 400);
}

cv::Point2d catmullRom(const cv::Point2d &p0, const cv::Point2d &p1, const cv::Point2d &p2, const cv::Point2d &p3,
                       double s)
{
    const double s2 = s * s, s3 = s2 * s;
    return 0.5 * ((2.0 * p1) + (-p0 + p2) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s2
                  + (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * s3);
}

cv::Point2d bezier(const cv::Point2d &p0, const cv::Point2d &p1, const cv::Point2d &p2, const cv::Point2d &p3, double s)
{
    const double u = 1.0 - s;
    return u * u * u * p0 + 3.0 * u * u * s * p1 + 3.0 * u * s * s * p2 + s * s * s * p3;
}

// Control points are transformed before the curve is evaluated: the curves
// used are affine-invariant, and sampling in canvas pixels keeps the
// density right whatever the figure's scale.
std::vector<cv::Point2d> curvePoints(const SyntheticShape &shape, double t, const Affine &m, bool &closed)
{
    std::vector<cv::Point2d> cp;
    cp.reserve(shape.points.size());
    for (const PointTrack &pt : shape.points)
        cp.push_back(m.apply(pt.at(t)));
    std::vector<cv::Point2d> out;
    closed = false;
    switch (shape.kind) {
    case ShapeKind::Bezier: {
        for (size_t i = 0; i + 3 < cp.size(); i += 3) {
            const double len = cv::norm(cp[i + 1] - cp[i]) + cv::norm(cp[i + 2] - cp[i + 1]) + cv::norm(cp[i + 3] - cp[i + 2]);
            const int n = samplesFor(len);
            for (int k = (i == 0 ? 0 : 1); k <= n; ++k)
                out.push_back(bezier(cp[i], cp[i + 1], cp[i + 2], cp[i + 3], double(k) / n));
        }
        break;
    }
    case ShapeKind::OpenCurve:
    case ShapeKind::ClosedCurve: {
        closed = shape.kind == ShapeKind::ClosedCurve;
        const int count = int(cp.size());
        if (count < 2 || (closed && count < 3))
            break;
        auto at = [&](int i) {
            if (closed)
                return cp[size_t((i % count + count) % count)];
            // Open ends: reflect, so the curve leaves the end point heading
            // toward its neighbour instead of stopping dead.
            if (i < 0)
                return 2.0 * cp[0] - cp[1];
            if (i >= count)
                return 2.0 * cp[size_t(count - 1)] - cp[size_t(count - 2)];
            return cp[size_t(i)];
        };
        const int segments = closed ? count : count - 1;
        for (int i = 0; i < segments; ++i) {
            const int n = samplesFor(cv::norm(at(i + 1) - at(i)) * 1.2);
            for (int k = (i == 0 ? 0 : 1); k <= n; ++k) {
                if (closed && i == segments - 1 && k == n)
                    break; // the first point closes the loop
                out.push_back(catmullRom(at(i - 1), at(i), at(i + 1), at(i + 2), double(k) / n));
            }
        }
        break;
    }
    case ShapeKind::Ellipse: {
        closed = true;
        const cv::Point2d c = shape.points.empty() ? cv::Point2d() : shape.points[0].at(t);
        const double rx = shape.radiusX.at(t), ry = shape.radiusY.at(t), an = shape.angle.at(t);
        const double ca = std::cos(an), sa = std::sin(an);
        // Perimeter estimate on the canvas for the sample count.
        const double scale = std::sqrt(std::abs(m.a * m.d - m.b * m.c));
        const double perimeter = 2.0 * kPi * std::sqrt(0.5 * (rx * rx + ry * ry)) * scale;
        const int n = std::clamp(samplesFor(perimeter), 16, 1440);
        for (int k = 0; k < n; ++k) {
            const double a = 2.0 * kPi * k / n;
            const double lx = rx * std::cos(a), ly = ry * std::sin(a);
            out.push_back(m.apply({c.x + ca * lx - sa * ly, c.y + sa * lx + ca * ly}));
        }
        break;
    }
    case ShapeKind::Limb: {
        // Joint positions, then corner cutting (Chaikin) so elbows and knees
        // are round as drawn, with the segments straight between them.
        std::vector<cv::Point2d> joints;
        cv::Point2d p = shape.points.empty() ? cv::Point2d() : shape.points[0].at(t);
        joints.push_back(p);
        double angle = 0;
        for (size_t i = 0; i < shape.segmentLengths.size(); ++i) {
            angle += i < shape.jointAngles.size() ? shape.jointAngles[i].at(t) : 0.0;
            p += shape.segmentLengths[i] * cv::Point2d(std::cos(angle), std::sin(angle));
            joints.push_back(p);
        }
        for (auto &j : joints)
            j = m.apply(j);
        for (int iter = 0; iter < 3 && joints.size() > 2; ++iter) {
            std::vector<cv::Point2d> cut;
            cut.push_back(joints.front());
            for (size_t i = 0; i + 1 < joints.size(); ++i) {
                const cv::Point2d a = joints[i], b = joints[i + 1];
                if (i > 0)
                    cut.push_back(0.75 * a + 0.25 * b);
                if (i + 2 < joints.size())
                    cut.push_back(0.25 * a + 0.75 * b);
            }
            cut.push_back(joints.back());
            joints.swap(cut);
        }
        // Subdivide long straight parts so the width profile is sampled.
        for (size_t i = 0; i + 1 < joints.size(); ++i) {
            const int n = samplesFor(cv::norm(joints[i + 1] - joints[i]));
            for (int k = 0; k < n; ++k)
                out.push_back(joints[i] + (joints[i + 1] - joints[i]) * (double(k) / n));
        }
        if (!joints.empty())
            out.push_back(joints.back());
        break;
    }
    }
    return out;
}

// Ink width along a curve (pen pressure).
std::vector<Sample> withWidths(const std::vector<cv::Point2d> &pts, bool closed, const SyntheticShape &shape,
                               double widthCanvas)
{
    std::vector<Sample> out;
    out.reserve(pts.size());
    const size_t n = pts.size();
    for (size_t i = 0; i < n; ++i) {
        const double s = n > 1 ? double(i) / double(closed ? n : n - 1) : 0.0;
        double w = widthCanvas;
        if (shape.taper > 0) {
            if (closed)
                w *= 1.0 + 0.25 * shape.taper * std::sin(2.0 * kPi * (s + shape.taperPhase));
            else
                w *= (1.0 - shape.taper) + shape.taper * std::sqrt(std::sin(kPi * s));
        }
        out.push_back({pts[i], w});
    }
    return out;
}

cv::Point fixedPoint(const cv::Point2d &p)
{
    // Keep far-away points (a figure leaving the frame) inside int range.
    const double lim = 1 << 26;
    return {int(std::lround(std::clamp(p.x * kShiftScale, -lim, lim))),
            int(std::lround(std::clamp(p.y * kShiftScale, -lim, lim)))};
}

// Paints a stroke as the union of one quad per segment, filled wedges at
// the joints between them and round caps. A round dab at every sample would
// do the same, but costs most of the frame time for wide strokes.
void paintStroke(cv::Mat &canvas, const std::vector<Sample> &samples, bool closed, const cv::Scalar &colour)
{
    const size_t n = samples.size();
    if (n == 0)
        return;
    auto dab = [&](const Sample &s) {
        const int r = int(std::lround(0.5 * s.width * kShiftScale));
        if (r > 0)
            cv::circle(canvas, fixedPoint(s.p), r, colour, cv::FILLED, cv::LINE_8, kShift);
    };
    if (n == 1) {
        dab(samples[0]);
        return;
    }
    const size_t segments = closed ? n : n - 1;
    // Unit normals of the segments (zero for degenerate ones).
    std::vector<cv::Point2d> normals(segments);
    for (size_t i = 0; i < segments; ++i) {
        const cv::Point2d d = samples[(i + 1) % n].p - samples[i].p;
        const double len = cv::norm(d);
        normals[i] = len > 1e-9 ? cv::Point2d(-d.y / len, d.x / len) : cv::Point2d();
    }
    for (size_t i = 0; i < segments; ++i) {
        if (normals[i] == cv::Point2d())
            continue;
        const Sample &a = samples[i];
        const Sample &b = samples[(i + 1) % n];
        const cv::Point2d &nrm = normals[i];
        const cv::Point quad[4] = {fixedPoint(a.p + nrm * (0.5 * a.width)), fixedPoint(b.p + nrm * (0.5 * b.width)),
                                   fixedPoint(b.p - nrm * (0.5 * b.width)), fixedPoint(a.p - nrm * (0.5 * a.width))};
        cv::fillConvexPoly(canvas, quad, 4, colour, cv::LINE_8, kShift);
    }
    // Joints: the gap between two quads is a wedge on the outside of the
    // turn. Filled as two triangles (one per side; the inner one is already
    // covered) while the turn is gentle; as a disc when the chord would
    // visibly flatten the round joint.
    for (size_t v = closed ? 0 : 1; v < (closed ? n : n - 1); ++v) {
        size_t prev = (v + segments - 1) % segments, next = v % segments;
        // Skip degenerate neighbours.
        while (normals[prev] == cv::Point2d() && prev != next)
            prev = (prev + segments - 1) % segments;
        if (normals[prev] == cv::Point2d() || normals[next] == cv::Point2d())
            continue;
        const Sample &s = samples[v];
        const double turn = std::acos(std::clamp(normals[prev].dot(normals[next]), -1.0, 1.0));
        if (turn > 0.3) {
            dab(s);
            continue;
        }
        if (turn < 1e-6)
            continue;
        const double h = 0.5 * s.width;
        for (double side : {1.0, -1.0}) {
            const cv::Point tri[3] = {fixedPoint(s.p), fixedPoint(s.p + normals[prev] * (side * h)),
                                      fixedPoint(s.p + normals[next] * (side * h))};
            cv::fillConvexPoly(canvas, tri, 3, colour, cv::LINE_8, kShift);
        }
    }
    if (!closed) {
        dab(samples.front());
        dab(samples.back());
    }
}

void fillPolygon(cv::Mat &canvas, const std::vector<cv::Point2d> &pts, const cv::Scalar &colour)
{
    if (pts.size() < 3)
        return;
    std::vector<cv::Point> poly;
    poly.reserve(pts.size());
    for (const auto &p : pts)
        poly.push_back(fixedPoint(p));
    const cv::Point *ptr = poly.data();
    const int count = int(poly.size());
    cv::fillPoly(canvas, &ptr, &count, 1, colour, cv::LINE_8, kShift);
}

cv::Scalar canvasColour(const SyntheticScene &scene, const cv::Vec3f &rgb, bool isInk)
{
    if (scene.style == SyntheticStyle::Line)
        return cv::Scalar::all(isInk ? 0.0 : 255.0); // coverage canvas; ink colour applied later
    return cv::Scalar(rgb[0] * 255.0, rgb[1] * 255.0, rgb[2] * 255.0);
}

void paintShape(cv::Mat &canvas, const SyntheticScene &scene, const SyntheticShape &shape, double t, const Affine &m,
                double unitCanvas, double figureScale)
{
    bool closed = false;
    const std::vector<cv::Point2d> pts = curvePoints(shape, t, m, closed);
    if (pts.empty())
        return;
    const cv::Scalar ink = canvasColour(scene, scene.inkColour, true);
    const cv::Scalar fill = canvasColour(scene, shape.fillColour, false);
    const double lineWidth = std::max(0.0, shape.lineWidth * unitCanvas * figureScale);

    if (shape.kind == ShapeKind::Limb && shape.tubeWidth > 0) {
        // A drawn tube: a wide ink stroke with a narrower fill stroke on top
        // leaves an outline of exactly lineWidth, round at the joints and the
        // end, and never loops at a tight bend as offset curves would.
        const double tube = shape.tubeWidth * unitCanvas * figureScale;
        std::vector<Sample> outer, inner;
        for (const auto &p : pts) {
            outer.push_back({p, tube + 2.0 * lineWidth});
            inner.push_back({p, tube});
        }
        if (shape.inked)
            paintStroke(canvas, outer, false, ink);
        if (shape.filled || !shape.inked)
            paintStroke(canvas, inner, false, shape.inkFilled ? ink : fill);
        return;
    }
    if (closed && (shape.filled || shape.inkFilled))
        fillPolygon(canvas, pts, shape.inkFilled ? ink : fill);
    if (shape.inked && lineWidth > 0)
        paintStroke(canvas, withWidths(pts, closed, shape, lineWidth), closed, ink);
}

// Paper tone, ink lift, blur and grain of a scan.
void applyScanLook(cv::Mat &rgb, const ScanLook &look, double t)
{
    const std::uint64_t bits = [&] {
        std::uint64_t b = 0;
        std::memcpy(&b, &t, sizeof b);
        return b;
    }();
    cv::RNG rng(mix(look.seed, bits));
    // Uneven paper: a coarse random field, smoothly enlarged.
    cv::Mat coarse(6, 8, CV_32F);
    rng.fill(coarse, cv::RNG::UNIFORM, 0.0, 1.0);
    cv::Mat field;
    cv::resize(coarse, field, rgb.size(), 0, 0, cv::INTER_CUBIC);
    field = 1.0 - look.paperTone * cv::min(cv::max(field, 0.0), 1.0);
    const float ink = float(look.inkValue);
    for (int y = 0; y < rgb.rows; ++y) {
        cv::Vec3f *row = rgb.ptr<cv::Vec3f>(y);
        const float *paper = field.ptr<float>(y);
        for (int x = 0; x < rgb.cols; ++x)
            for (int c = 0; c < 3; ++c)
                row[x][c] = (ink + (1.f - ink) * row[x][c]) * paper[x];
    }
    if (look.blurSigma > 0)
        cv::GaussianBlur(rgb, rgb, cv::Size(), look.blurSigma);
    if (look.grain > 0) {
        cv::Mat noise(rgb.size(), CV_32F);
        rng.fill(noise, cv::RNG::NORMAL, 0.0, look.grain);
        for (int y = 0; y < rgb.rows; ++y) {
            cv::Vec3f *row = rgb.ptr<cv::Vec3f>(y);
            const float *n = noise.ptr<float>(y);
            for (int x = 0; x < rgb.cols; ++x)
                for (int c = 0; c < 3; ++c)
                    row[x][c] += n[x];
        }
    }
    cv::min(cv::max(rgb, 0.0), 1.0, rgb);
}

// ---------------------------------------------------------------------------
// Random scenes.

struct Budget {
    double motion;   // largest displacement per frame, scene units
    bool rigid;
    bool nonRigid;
};

// A sine wobble whose peak speed (2π·A·f) is at most `speed`.
Track wobble(Rng &rng, double centre, double maxAmplitude, double speed)
{
    Track k = Track::constant(centre);
    if (speed <= 0 || maxAmplitude <= 0)
        return k;
    const double f = rng.uniform(0.01, 0.08);
    const double a = std::min(maxAmplitude, speed / (2.0 * kPi * f)) * rng.uniform(0.4, 1.0);
    k.amplitude = a;
    k.frequency = f;
    k.phase = rng.uniform();
    return k;
}

cv::Vec3f pastel(Rng &rng)
{
    const double h = rng.uniform(0, 6);
    const int i = int(h) % 6;
    const double f = h - std::floor(h);
    const double lo = 0.55, hi = 0.95;
    const double up = lo + (hi - lo) * f, down = hi - (hi - lo) * f;
    double r = hi, g = hi, b = hi;
    switch (i) {
    case 0: r = hi; g = up; b = lo; break;
    case 1: r = down; g = hi; b = lo; break;
    case 2: r = lo; g = hi; b = up; break;
    case 3: r = lo; g = down; b = hi; break;
    case 4: r = up; g = lo; b = hi; break;
    default: r = hi; g = lo; b = down; break;
    }
    return cv::Vec3f(float(r), float(g), float(b));
}

void placeFigure(Rng &rng, SyntheticFigure &fig, const Budget &b, double reach)
{
    const double x = rng.uniform(-0.3, 0.3), y = rng.uniform(-0.25, 0.25);
    if (b.rigid) {
        // Half the budget for translation, a third for rotation (a point at
        // `reach` from the origin moves reach·ω per frame).
        fig.position.x = wobble(rng, x, 0.25, 0.5 * b.motion);
        fig.position.y = wobble(rng, y, 0.15, 0.3 * b.motion);
        if (rng.chance(0.3)) {
            // A steady drift instead of a back-and-forth.
            fig.position.x = Track::linear(x, rng.sign() * rng.uniform(0.1, 0.4) * b.motion);
        }
        fig.rotation = wobble(rng, rng.uniform(-0.2, 0.2), 0.5, 0.3 * b.motion / std::max(reach, 0.02));
    } else {
        fig.position = PointTrack::constant(x, y);
        fig.rotation = Track::constant(rng.uniform(-0.2, 0.2));
    }
}

SyntheticFigure character(Rng &rng, const Budget &b, const SceneOptions &o)
{
    SyntheticFigure fig;
    const double size = rng.uniform(0.7, 1.2);
    fig.scale = Track::constant(size);
    const double lw = rng.uniform(o.minLineWidth, o.maxLineWidth) / size;
    const bool tubes = rng.chance(0.6);
    const double nr = b.nonRigid ? 1.0 : 0.0;
    // Angular speed budget for limbs of length ~0.17.
    const double limbSpeed = 0.4 * b.motion / 0.17 * nr;
    const double taper = rng.uniform(0.0, 0.6);
    const cv::Vec3f body = pastel(rng), skin = pastel(rng);

    auto limb = [&](double rootX, double rootY, double dirCentre, double l1, double l2, double bendCentre,
                    double bendRange) {
        SyntheticShape s;
        s.kind = ShapeKind::Limb;
        s.points = {PointTrack::constant(rootX, rootY)};
        s.segmentLengths = {l1, l2};
        s.jointAngles = {wobble(rng, dirCentre, 0.9, limbSpeed), wobble(rng, bendCentre, bendRange, limbSpeed)};
        s.lineWidth = lw;
        s.tubeWidth = tubes ? rng.uniform(0.018, 0.03) : 0.0;
        s.taper = tubes ? 0.0 : taper;
        s.fillColour = body;
        return s;
    };
    const double shoulderY = -0.17, hipY = 0.0;
    SyntheticShape backArm = limb(0.03, shoulderY, kPi / 2 - 0.4, 0.085, 0.08, 0.5, 0.7);
    SyntheticShape legL = limb(-0.02, hipY, kPi / 2 + 0.15, 0.1, 0.1, -0.2, 0.4);
    SyntheticShape legR = limb(0.02, hipY, kPi / 2 - 0.15, 0.1, 0.1, 0.2, 0.4);

    SyntheticShape torso;
    torso.kind = ShapeKind::ClosedCurve;
    const double tw = rng.uniform(0.035, 0.05), th = 0.1;
    const double pts[6][2] = {{0, -0.19}, {tw, -0.16}, {tw * 0.8, -0.04}, {0, 0.01}, {-tw * 0.8, -0.04}, {-tw, -0.16}};
    for (const auto &p : pts)
        torso.points.push_back({wobble(rng, p[0], 0.006, 0.05 * b.motion * nr), wobble(rng, p[1], 0.006, 0.05 * b.motion * nr)});
    (void)th;
    torso.lineWidth = lw;
    torso.taper = taper;
    torso.taperPhase = rng.uniform();
    torso.fillColour = body;

    SyntheticShape head;
    head.kind = ShapeKind::Ellipse;
    const double hr = rng.uniform(0.045, 0.065);
    const double headY = shoulderY - 0.02 - hr;
    head.points = {PointTrack::constant(0, headY)};
    head.radiusX = Track::constant(hr * rng.uniform(0.85, 1.0));
    head.radiusY = Track::constant(hr);
    head.lineWidth = lw;
    head.taper = taper;
    head.fillColour = skin;

    // The head turns: the face slides across it (a drawn turn, not a 3D one).
    const Track turn = wobble(rng, 0.0, hr * 0.45, 0.25 * b.motion * nr);
    auto eye = [&](double dx) {
        SyntheticShape e;
        e.kind = ShapeKind::Ellipse;
        Track x = turn;
        x.base += dx * hr;
        e.points = {{x, Track::constant(headY - 0.15 * hr)}};
        e.radiusX = Track::constant(0.1 * hr);
        e.radiusY = Track::constant(0.16 * hr);
        e.inkFilled = true;
        e.inked = false;
        return e;
    };
    SyntheticShape nose;
    nose.kind = ShapeKind::OpenCurve;
    {
        Track x0 = turn, x1 = turn;
        x1.base += 0.12 * hr;
        nose.points = {{x0, Track::constant(headY + 0.05 * hr)}, {x1, Track::constant(headY + 0.3 * hr)},
                       {x0, Track::constant(headY + 0.35 * hr)}};
        nose.lineWidth = lw * 0.8;
        nose.taper = 0.8;
    }
    SyntheticShape frontArm = limb(-0.03, shoulderY, kPi / 2 + 0.4, 0.085, 0.08, -0.5, 0.7);

    fig.shapes = {backArm, legL, legR, torso, head, eye(-0.35), eye(0.35), nose, frontArm};
    placeFigure(rng, fig, b, 0.3 * size);
    if (b.rigid)
        fig.position.y = wobble(rng, rng.uniform(0.05, 0.2), 0.08, 0.3 * b.motion);
    return fig;
}

SyntheticFigure blob(Rng &rng, const Budget &b, const SceneOptions &o, bool cel)
{
    SyntheticFigure fig;
    SyntheticShape s;
    s.kind = ShapeKind::ClosedCurve;
    const int n = rng.integer(5, 9);
    const double r = rng.uniform(0.05, 0.14);
    const double morphSpeed = b.nonRigid ? 0.3 * b.motion : 0.0;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * kPi * (i + rng.uniform(-0.25, 0.25)) / n;
        const double ri = r * rng.uniform(0.7, 1.25);
        s.points.push_back({wobble(rng, ri * std::cos(a), 0.3 * r, morphSpeed), wobble(rng, ri * std::sin(a), 0.3 * r, morphSpeed)});
    }
    s.lineWidth = rng.uniform(o.minLineWidth, o.maxLineWidth);
    s.taper = rng.uniform(0.0, 1.0);
    s.taperPhase = rng.uniform();
    s.fillColour = pastel(rng);
    s.filled = cel || rng.chance(0.7);
    fig.shapes.push_back(s);
    // A detail line inside (a fold, a mark) that moves with the body.
    if (rng.chance(0.6)) {
        SyntheticShape d;
        d.kind = ShapeKind::OpenCurve;
        for (int i = 0; i < 3; ++i)
            d.points.push_back({wobble(rng, rng.uniform(-0.4, 0.4) * r, 0.1 * r, morphSpeed), wobble(rng, rng.uniform(-0.4, 0.4) * r, 0.1 * r, morphSpeed)});
        d.lineWidth = s.lineWidth * 0.8;
        d.taper = 1.0;
        fig.shapes.push_back(d);
    }
    placeFigure(rng, fig, b, 1.25 * r);
    if (b.rigid && rng.chance(0.4))
        fig.rotation = Track::linear(rng.uniform(0, 2 * kPi), rng.sign() * rng.uniform(0.2, 0.6) * b.motion / (1.25 * r));
    return fig;
}

SyntheticFigure strokes(Rng &rng, const Budget &b, const SceneOptions &o)
{
    SyntheticFigure fig;
    const int count = rng.integer(1, 4);
    const double morphSpeed = b.nonRigid ? 0.3 * b.motion : 0.0;
    const cv::Point2d base(rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08));
    for (int k = 0; k < count; ++k) {
        SyntheticShape s;
        s.kind = ShapeKind::Bezier;
        const int segs = rng.integer(1, 2);
        cv::Point2d p = base + cv::Point2d(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03));
        for (int i = 0; i < 3 * segs + 1; ++i) {
            s.points.push_back({wobble(rng, p.x, 0.03, morphSpeed), wobble(rng, p.y, 0.03, morphSpeed)});
            p += cv::Point2d(rng.uniform(-0.07, 0.07), rng.uniform(-0.07, 0.07));
        }
        s.lineWidth = rng.uniform(o.minLineWidth, o.maxLineWidth);
        s.taper = rng.uniform(0.3, 1.0);
        fig.shapes.push_back(s);
    }
    placeFigure(rng, fig, b, 0.2);
    return fig;
}

SyntheticFigure ball(Rng &rng, const Budget &b, const SceneOptions &o)
{
    SyntheticFigure fig;
    const double r = rng.uniform(0.035, 0.07);
    SyntheticShape s;
    s.kind = ShapeKind::Ellipse;
    s.points = {PointTrack::constant(0, -r)}; // the origin is the contact point
    s.radiusX = s.radiusY = Track::constant(r);
    s.lineWidth = rng.uniform(o.minLineWidth, o.maxLineWidth);
    s.taper = rng.uniform(0, 0.5);
    s.fillColour = pastel(rng);
    SyntheticShape band; // a stripe, so the spin shows
    band.kind = ShapeKind::OpenCurve;
    band.points = {PointTrack::constant(-0.9 * r, -r), PointTrack::constant(0, -1.25 * r), PointTrack::constant(0.9 * r, -r)};
    band.lineWidth = s.lineWidth * 0.8;
    band.taper = 0.6;
    fig.shapes = {s, band};

    const double floorY = rng.uniform(0.15, 0.35);
    const double x = rng.uniform(-0.3, 0.3);
    if (b.rigid) {
        // |sin| bounce: height H, frequency f (two bounces per sine period);
        // peak speed 2π·H·f within budget.
        const double f = rng.uniform(0.02, 0.05);
        const double h = std::min(0.3, 0.8 * b.motion / (2 * kPi * f));
        fig.position.x = wobble(rng, x, 0.2, 0.3 * b.motion);
        fig.position.y.base = floorY;
        fig.position.y.amplitude = -h;
        fig.position.y.frequency = f;
        fig.position.y.phase = rng.uniform();
        fig.position.y.rectified = true;
        fig.rotation = Track::linear(0, rng.sign() * 0.2 * b.motion / r);
        if (b.nonRigid) {
            // Flattened at the contact, stretched on the way up and down.
            fig.squash = fig.position.y;
            fig.squash.base = -0.25;
            fig.squash.amplitude = 0.35;
        }
    } else {
        fig.position = PointTrack::constant(x, floorY);
        if (b.nonRigid)
            fig.squash = wobble(rng, 0, 0.25, 0.3 * b.motion / r);
    }
    return fig;
}

SyntheticFigure occluder(Rng &rng, const Budget &b, const SceneOptions &o, bool cel)
{
    SyntheticFigure fig;
    SyntheticShape s;
    s.kind = ShapeKind::ClosedCurve;
    const double w = rng.uniform(0.06, 0.12), h = rng.uniform(0.25, 0.6);
    s.points = {PointTrack::constant(-w, -h), PointTrack::constant(w, -h), PointTrack::constant(w * 1.1, 0),
                PointTrack::constant(w, h), PointTrack::constant(-w, h), PointTrack::constant(-w * 1.1, 0)};
    s.lineWidth = rng.uniform(o.minLineWidth, o.maxLineWidth);
    s.filled = true;
    s.fillColour = cel ? pastel(rng) : cv::Vec3f(1, 1, 1);
    fig.shapes = {s};
    // It sweeps across the middle of the frame, over what is there.
    const double speed = (b.rigid ? 0.6 : 0.3) * b.motion;
    fig.position.x = Track::sine(0, 0.35, speed / (2 * kPi * 0.35), rng.uniform());
    fig.position.y = Track::constant(rng.uniform(-0.1, 0.1));
    fig.rotation = Track::constant(rng.uniform(-0.3, 0.3));
    return fig;
}

} // namespace

double Track::at(double t) const
{
    double v = base + velocity * t;
    if (amplitude != 0) {
        const double s = std::sin(2.0 * kPi * (frequency * t + phase));
        v += amplitude * (rectified ? std::abs(s) : s);
    }
    return v;
}

SyntheticScene randomScene(std::uint64_t seed, const SceneOptions &options)
{
    Rng rng(seed);
    SyntheticScene scene;
    scene.style = options.style;
    const bool cel = options.style == SyntheticStyle::Cel;
    const Budget b{std::max(0.0, options.maxMotionPerFrame), options.rigidMotion, options.nonRigidMotion};
    for (int i = 0; i < std::max(0, options.figureCount); ++i) {
        const double pick = rng.uniform();
        if (pick < 0.35)
            scene.figures.push_back(character(rng, b, options));
        else if (pick < 0.6)
            scene.figures.push_back(blob(rng, b, options, cel));
        else if (pick < 0.8)
            scene.figures.push_back(strokes(rng, b, options));
        else
            scene.figures.push_back(ball(rng, b, options));
    }
    if (options.occlusion)
        scene.figures.push_back(occluder(rng, b, options, cel));
    if (options.figureSize > 0 && options.figureSize != 1.0) {
        // Scale the figures, not the pen: ink widths are divided back.
        const double k = options.figureSize;
        for (SyntheticFigure &f : scene.figures) {
            f.scale.base *= k;
            f.scale.velocity *= k;
            f.scale.amplitude *= k;
            for (SyntheticShape &shape : f.shapes)
                shape.lineWidth /= k;
        }
    }
    if (options.scanLook) {
        scene.scan.enabled = true;
        scene.scan.grain = rng.uniform(0.005, 0.025);
        scene.scan.paperTone = rng.uniform(0.0, 0.04);
        scene.scan.inkValue = rng.uniform(0.0, 0.15);
        scene.scan.blurSigma = rng.uniform(0.3, 0.9);
        scene.scan.seed = rng.next();
    }
    return scene;
}

cv::Mat renderFrame(const SyntheticScene &scene, double t, cv::Size size)
{
    CV_Assert(size.width > 0 && size.height > 0);
    const bool line = scene.style == SyntheticStyle::Line;
    const cv::Size big(size.width * kSuper, size.height * kSuper);
    // The supersampled canvas is reused per thread: allocating it afresh
    // for every frame costs more in page faults than the drawing itself.
    // Very large ones (full scans in colour) are not kept.
    thread_local cv::Mat reusable;
    cv::Mat canvas;
    const int type = line ? CV_8UC1 : CV_8UC3;
    const double bytes = double(big.area()) * (line ? 1 : 3);
    if (bytes <= 64.0 * 1024 * 1024) {
        reusable.create(big, type);
        canvas = reusable;
    } else {
        reusable.release();
        canvas.create(big, type);
    }
    canvas.setTo(cv::Scalar::all(255));
    const double unitCanvas = std::min(size.width, size.height) * double(kSuper);
    for (const SyntheticFigure &fig : scene.figures) {
        const Affine m = figureToCanvas(fig, t, size);
        const double figureScale = std::abs(fig.scale.at(t));
        for (const SyntheticShape &shape : fig.shapes)
            paintShape(canvas, scene, shape, t, m, unitCanvas, figureScale);
    }
    cv::Mat small;
    cv::resize(canvas, small, size, 0, 0, cv::INTER_AREA);
    cv::Mat rgb;
    if (line) {
        // Coverage → colour: paper where 1, ink where 0.
        cv::Mat cover;
        small.convertTo(cover, CV_32F, 1.0 / 255.0);
        rgb.create(size, CV_32FC3);
        const cv::Vec3f ink = scene.inkColour;
        for (int y = 0; y < size.height; ++y) {
            const float *c = cover.ptr<float>(y);
            cv::Vec3f *o = rgb.ptr<cv::Vec3f>(y);
            for (int x = 0; x < size.width; ++x)
                for (int k = 0; k < 3; ++k)
                    o[x][k] = ink[k] + (1.f - ink[k]) * c[x];
        }
    } else {
        small.convertTo(rgb, CV_32FC3, 1.0 / 255.0);
    }
    if (scene.scan.enabled)
        applyScanLook(rgb, scene.scan, t);
    return rgb;
}

std::vector<cv::Mat> renderSequence(const SyntheticScene &scene, const std::vector<double> &times, cv::Size size)
{
    std::vector<cv::Mat> out;
    out.reserve(times.size());
    for (double t : times)
        out.push_back(renderFrame(scene, t, size));
    return out;
}

std::vector<cv::Mat> renderFrames(const SyntheticScene &scene, int count, cv::Size size)
{
    std::vector<double> times;
    for (int i = 0; i < count; ++i)
        times.push_back(double(i));
    return renderSequence(scene, times, size);
}

std::vector<cv::Mat> renderTriplet(const SyntheticScene &scene, double t0, double h, cv::Size size)
{
    return renderSequence(scene, {t0, t0 + 0.5 * h, t0 + h}, size);
}

} // namespace ib
