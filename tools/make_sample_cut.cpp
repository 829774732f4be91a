// Renders the bundled sample cut (resources/sample_cut/): a simple character
// turning its head toward the viewer while raising its arm, drawn in black
// line on white paper like a scanned douga, plus an XDTS timesheet that
// shows the drawings on twos.
//
//   make-sample-cut OUTDIR [--frames N] [--width W] [--height H]
//
// The pose is a function of continuous time, so --frames 17 renders the
// exact inbetweens of the default 9 drawings (every other file is then one
// of the sample drawings): ground truth for checking generated frames.

#include "synthetic/SyntheticAnimation.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLine = 0.0035; // ink width: 2.8 px on an 800 px sheet

double ease(double u) // slow in, slow out
{
    u = std::clamp(u, 0.0, 1.0);
    return 0.5 - 0.5 * std::cos(kPi * u);
}

double mixd(double a, double b, double u) { return a + (b - a) * u; }

ib::PointTrack pt(double x, double y) { return ib::PointTrack::constant(x, y); }

ib::SyntheticShape stroke(std::vector<ib::PointTrack> points, double width = kLine, double taper = 0.7)
{
    ib::SyntheticShape s;
    s.kind = ib::ShapeKind::OpenCurve;
    s.points = std::move(points);
    s.lineWidth = width;
    s.taper = taper;
    return s;
}

ib::SyntheticShape tube(double x, double y, std::vector<double> lengths, std::vector<double> angles, double width)
{
    ib::SyntheticShape s;
    s.kind = ib::ShapeKind::Limb;
    s.points = {pt(x, y)};
    s.segmentLengths = std::move(lengths);
    for (double a : angles)
        s.jointAngles.push_back(ib::Track::constant(a));
    s.tubeWidth = width;
    s.lineWidth = kLine;
    return s;
}

ib::SyntheticShape ellipse(double x, double y, double rx, double ry, double angle = 0)
{
    ib::SyntheticShape s;
    s.kind = ib::ShapeKind::Ellipse;
    s.points = {pt(x, y)};
    s.radiusX = ib::Track::constant(rx);
    s.radiusY = ib::Track::constant(ry);
    s.angle = ib::Track::constant(angle);
    s.lineWidth = kLine;
    s.taper = 0.3;
    return s;
}

ib::SyntheticShape closedCurve(std::vector<ib::PointTrack> points)
{
    ib::SyntheticShape s;
    s.kind = ib::ShapeKind::ClosedCurve;
    s.points = std::move(points);
    s.lineWidth = kLine;
    s.taper = 0.3;
    return s;
}

// The character at u ∈ [0, 1] (first drawing to last).
ib::SyntheticScene pose(double u)
{
    const double raise = ease(u);                  // the arm
    const double turn = ease(std::min(1.0, u * 1.25)); // the head leads a little
    const double late = ease((u - 0.5) * 2.0);     // the smile, at the end

    ib::SyntheticScene scene;
    scene.style = ib::SyntheticStyle::Line;
    // Ink a little lighter than black and a scanner's softness; no grain,
    // so the PNGs stay small and the paper stays exactly white.
    scene.scan.enabled = true;
    scene.scan.grain = 0;
    scene.scan.paperTone = 0;
    scene.scan.inkValue = 0.06;
    scene.scan.blurSigma = 0.45;

    const double bodyX = -0.03, hipY = 0.1;

    // --- Body (origin at the hips) -------------------------------------
    ib::SyntheticFigure body;
    body.position = pt(bodyX, hipY);
    // The arm that stays down, behind the body, swinging back a little as
    // the weight shifts.
    body.shapes.push_back(tube(-0.08, -0.25, {0.12, 0.11}, {kPi / 2 + 0.18 + 0.08 * raise, -0.15 - 0.1 * raise}, 0.038));
    {
        // Its hand.
        const double a1 = kPi / 2 + 0.18 + 0.08 * raise, a2 = a1 - 0.15 - 0.1 * raise;
        const double hx = -0.08 + 0.12 * std::cos(a1) + 0.115 * std::cos(a2);
        const double hy = -0.25 + 0.12 * std::sin(a1) + 0.115 * std::sin(a2);
        body.shapes.push_back(ellipse(hx, hy, 0.026, 0.022, a2));
    }
    // Legs and feet.
    for (double side : {-1.0, 1.0}) {
        const double a = kPi / 2 - side * 0.06;
        body.shapes.push_back(tube(side * 0.045, -0.02, {0.14, 0.13}, {a, side * 0.02}, 0.05));
        const double fx = side * 0.045 + 0.27 * std::cos(a) + side * 0.022, fy = -0.02 + 0.27 * std::sin(a) + 0.01;
        auto foot = ellipse(fx, fy, 0.04, 0.02);
        body.shapes.push_back(foot);
    }
    // Torso: a shirt.
    body.shapes.push_back(closedCurve({pt(-0.09, -0.275), pt(0, -0.29), pt(0.09, -0.275), pt(0.1, -0.15),
                                       pt(0.078, -0.01), pt(0, 0.012), pt(-0.078, -0.01), pt(-0.1, -0.15)}));
    body.shapes.push_back(stroke({pt(-0.035, -0.285), pt(0, -0.245), pt(0.035, -0.285)}, kLine, 0.3)); // collar
    body.shapes.push_back(stroke({pt(-0.08, -0.045), pt(0, -0.035), pt(0.08, -0.045)}, kLine, 0.4));   // hem
    // Neck, under the head.
    body.shapes.push_back(tube(0, -0.27, {0.05}, {-kPi / 2}, 0.04));
    scene.figures.push_back(body);

    // --- Head (origin at the top of the neck) --------------------------
    ib::SyntheticFigure head;
    head.position = pt(bodyX, hipY - 0.31);
    head.rotation = ib::Track::constant(mixd(0.07, -0.06, turn)); // tilts as it turns
    const double hr = 0.085, cy = -0.08;
    const double fx = -0.42 * hr * (1.0 - turn); // the face slides to the middle
    head.shapes.push_back(ellipse(0, cy, hr * 0.93, hr));
    // Ears, behind the head (the filled head hides their inner half): the
    // far one shows in the 3/4 view, the near one comes out as the face
    // reaches the front.
    {
        const double farX = hr * (0.9 + 0.03 * turn), nearX = -hr * (0.6 + 0.33 * turn);
        head.shapes.insert(head.shapes.begin(), ellipse(farX, cy + 0.1 * hr, 0.02, 0.028));
        head.shapes.insert(head.shapes.begin(), ellipse(nearX, cy + 0.1 * hr, 0.02, 0.028));
    }
    // Eyes: the far one foreshortened in the 3/4 view.
    for (double side : {-1.0, 1.0}) {
        const double spread = 0.34 * hr * (0.72 + 0.28 * turn);
        const double squeeze = side < 0 ? 0.65 + 0.35 * turn : 1.0;
        auto eye = ellipse(fx + side * spread, cy - 0.08 * hr, 0.11 * hr * squeeze, 0.19 * hr);
        eye.inkFilled = true;
        eye.inked = false;
        head.shapes.push_back(eye);
        const double bx = fx + side * spread;
        head.shapes.push_back(stroke({pt(bx - 0.16 * hr * squeeze, cy - 0.36 * hr),
                                      pt(bx, cy - 0.42 * hr - 0.04 * hr * late),
                                      pt(bx + 0.16 * hr * squeeze, cy - 0.37 * hr)},
                                     kLine * 0.9, 0.8)); // brows lift as it smiles
    }
    // Nose: points the way the face looks.
    const double noseSide = 0.16 * hr * (1.0 - turn);
    head.shapes.push_back(stroke({pt(fx - 0.02 * hr, cy + 0.05 * hr), pt(fx - noseSide - 0.06 * hr, cy + 0.28 * hr),
                                  pt(fx + 0.06 * hr, cy + 0.32 * hr)},
                                 kLine * 0.85, 0.8));
    // Mouth: a smile that widens.
    {
        const double w = 0.24 * hr * (0.8 + 0.2 * turn) * (1.0 + 0.25 * late);
        const double my = cy + 0.55 * hr;
        head.shapes.push_back(stroke({pt(fx - w, my - 0.04 * hr), pt(fx, my + (0.06 + 0.1 * late) * hr), pt(fx + w, my - 0.04 * hr)},
                                     kLine, 0.8));
    }
    // Hair: a fringe whose parting follows the face, and a tuft that lags
    // behind the turn (follow-through).
    {
        const double part = fx * 0.7;
        for (int k = -3; k <= 3; ++k) {
            const double x0 = part + k * 0.12 * hr, x1 = part + k * 0.2 * hr + 0.05 * hr;
            const double y1 = cy - (0.45 + 0.05 * std::abs(k)) * hr;
            ib::SyntheticShape strand;
            strand.kind = ib::ShapeKind::Bezier;
            strand.points = {pt(x0 * 0.5, cy - 1.0 * hr), pt(x0, cy - 0.95 * hr), pt(x1 - 0.1 * hr, y1 - 0.15 * hr), pt(x1, y1)};
            strand.lineWidth = kLine;
            strand.taper = 0.9;
            head.shapes.push_back(strand);
        }
        const double lag = ease(std::max(0.0, u * 1.25 - 0.2));
        const double sway = 0.35 * hr * (1.0 - lag) - 0.12 * hr * std::sin(kPi * lag);
        ib::SyntheticShape tuft;
        tuft.kind = ib::ShapeKind::Bezier;
        tuft.points = {pt(-0.1 * hr, cy - 0.99 * hr), pt(-0.05 * hr, cy - 1.35 * hr), pt(0.2 * hr + sway, cy - 1.45 * hr),
                       pt(0.35 * hr + sway, cy - 1.3 * hr)};
        tuft.lineWidth = kLine;
        tuft.taper = 0.9;
        head.shapes.push_back(tuft);
    }
    scene.figures.push_back(head);

    // --- The arm that rises (in front) ---------------------------------
    ib::SyntheticFigure arm;
    arm.position = pt(bodyX, hipY);
    const double a1 = mixd(kPi / 2 - 0.2, -0.62, raise); // from hanging to up and out
    const double a2 = mixd(-0.12, -1.05, raise);         // the elbow bends the hand up
    arm.shapes.push_back(tube(0.08, -0.25, {0.12, 0.11}, {a1, a2}, 0.038));
    {
        const double b = a1 + a2;
        const double hx = 0.08 + 0.12 * std::cos(a1) + 0.115 * std::cos(b);
        const double hy = -0.25 + 0.12 * std::sin(a1) + 0.115 * std::sin(b);
        // A mitten hand; the thumb (behind it, so only its tip shows)
        // opens away from the fingers as the hand comes up.
        const double tb = b - mixd(0.9, 1.4, raise);
        arm.shapes.push_back(ellipse(hx + 0.022 * std::cos(tb), hy + 0.022 * std::sin(tb), 0.016, 0.01, tb));
        arm.shapes.push_back(ellipse(hx, hy, 0.027, 0.023, b));
    }
    scene.figures.push_back(arm);
    return scene;
}

std::string xdtsOnTwos(int drawings)
{
    std::string frames;
    for (int i = 0; i < drawings; ++i) {
        if (i)
            frames += ",";
        frames += "{\"frame\":" + std::to_string(2 * i) + ",\"data\":[{\"id\":0,\"values\":[\"" + std::to_string(i + 1)
            + "\"]}]}";
    }
    return "exchangeDigitalTimeSheet Save Data\n"
           "{\"header\":{\"cut\":\"1\",\"scene\":\"1\"},\"timeTables\":[{\"name\":\"sample\",\"duration\":"
        + std::to_string(2 * drawings)
        + ",\"fields\":[{\"fieldId\":0,\"tracks\":[{\"trackNo\":0,\"frames\":[" + frames
        + "]}]}],\"timeTableHeaders\":[{\"fieldId\":0,\"names\":[\"A\"]}]}],\"version\":5}\n";
}

int usage(int code = 2)
{
    std::fprintf(code ? stderr : stdout, "usage: make-sample-cut OUTDIR [--frames N] [--width W] [--height H]\n");
    return code;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage();
    if (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
        return usage(0);
    std::filesystem::path out = argv[1];
    int frames = 9, width = 1280, height = 800;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc)
            return usage();
        const int v = std::atoi(argv[++i]);
        if (a == "--frames" && v >= 2)
            frames = v;
        else if (a == "--width" && v >= 16)
            width = v;
        else if (a == "--height" && v >= 16)
            height = v;
        else
            return usage();
    }
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    for (int i = 0; i < frames; ++i) {
        const cv::Mat rgb = ib::renderFrame(pose(double(i) / (frames - 1)), 0.0, cv::Size(width, height));
        cv::Mat gray, gray8;
        cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
        gray.convertTo(gray8, CV_8U, 255.0);
        char name[32];
        std::snprintf(name, sizeof name, "A%04d.png", i + 1);
        if (!cv::imwrite((out / name).string(), gray8, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
            std::fprintf(stderr, "cannot write %s\n", (out / name).string().c_str());
            return 1;
        }
    }
    std::ofstream xdts(out / "sample.xdts", std::ios::binary);
    xdts << xdtsOnTwos(frames);
    if (!xdts) {
        std::fprintf(stderr, "cannot write %s\n", (out / "sample.xdts").string().c_str());
        return 1;
    }
    std::printf("wrote %d drawings (%dx%d) and sample.xdts to %s\n", frames, width, height, out.string().c_str());
    return 0;
}
