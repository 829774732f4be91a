// Renders one synthetic evaluation sequence: consecutive frames of a
// random scene from core/synthetic (characters with bending limbs, blobs,
// strokes, bouncing balls, an occluder), so `inbetween evaluate` can score
// methods on animation whose every inbetween is exact and which anyone can
// rebuild from the command line written into its info.json.
//
//   make-synthetic-sequence OUTDIR [--seed N] [--style line|cel] [--scan]
//                           [--frames N] [--size PX] [--motion M]
//
// --motion is the largest distance a point travels per frame, in scene
// units (0.02 ≈ 10 px on a 512 px frame); --scan adds the look of a scanned
// sheet (paper tone, grain, softness, grey ink).

#include "io/AtomicFile.h"
#include "synthetic/SyntheticAnimation.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

int usage(int code)
{
    std::fprintf(code ? stderr : stdout,
                 "usage: make-synthetic-sequence OUTDIR [--seed N] [--style line|cel] [--scan] [--frames N] [--size PX] [--motion M]\n");
    return code;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage(2);
    const std::string first = argv[1];
    if (first == "--help" || first == "-h")
        return usage(0);
    const std::filesystem::path out = first;
    std::uint64_t seed = 1;
    int frames = 17, size = 512;
    ib::SceneOptions options;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--scan") {
            options.scanLook = true;
            continue;
        }
        if (i + 1 >= argc)
            return usage(2);
        const std::string v = argv[++i];
        if (a == "--seed")
            seed = std::strtoull(v.c_str(), nullptr, 10);
        else if (a == "--style" && (v == "line" || v == "cel"))
            options.style = v == "line" ? ib::SyntheticStyle::Line : ib::SyntheticStyle::Cel;
        else if (a == "--frames" && std::atoi(v.c_str()) >= 3)
            frames = std::atoi(v.c_str());
        else if (a == "--size" && std::atoi(v.c_str()) >= 64)
            size = std::atoi(v.c_str());
        else if (a == "--motion" && std::atof(v.c_str()) > 0)
            options.maxMotionPerFrame = std::atof(v.c_str());
        else
            return usage(2);
    }
    const bool line = options.style == ib::SyntheticStyle::Line;
    const ib::SyntheticScene scene = ib::randomScene(seed, options);

    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    const std::vector<cv::Mat> rendered = ib::renderFrames(scene, frames, cv::Size(size, size));
    for (int i = 0; i < frames; ++i) {
        cv::Mat image, image8;
        if (line)
            cv::cvtColor(rendered[size_t(i)], image, cv::COLOR_RGB2GRAY);
        else
            cv::cvtColor(rendered[size_t(i)], image, cv::COLOR_RGB2BGR);
        image.convertTo(image8, CV_8U, 255.0);
        char name[32];
        std::snprintf(name, sizeof name, "%04d.png", i + 1);
        if (!cv::imwrite((out / name).string(), image8, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
            std::fprintf(stderr, "cannot write %s\n", (out / name).string().c_str());
            return 1;
        }
    }

    // `inbetween evaluate` reads "style" (line art when it starts with
    // "lineart"); the rest records how the sequence was made.
    char motion[32];
    std::snprintf(motion, sizeof motion, "%g", options.maxMotionPerFrame);
    const std::string command = "make-synthetic-sequence OUTDIR --seed " + std::to_string(seed) + " --style " + (line ? "line" : "cel")
                                + (options.scanLook ? " --scan" : "") + " --frames " + std::to_string(frames) + " --size "
                                + std::to_string(size) + " --motion " + motion;
    const std::string info = std::string("{\n") + "  \"name\": \"" + out.filename().string() + "\",\n" + "  \"style\": \""
                             + (line ? "lineart" : "cel") + ", synthetic (core/synthetic randomScene)\",\n" + "  \"seed\": "
                             + std::to_string(seed) + ",\n" + "  \"scan_look\": " + (options.scanLook ? "true" : "false") + ",\n"
                             + "  \"frames\": " + std::to_string(frames) + ",\n" + "  \"size\": [" + std::to_string(size) + ", "
                             + std::to_string(size) + "],\n" + "  \"max_motion_per_frame\": " + motion + ",\n"
                             + "  \"method\": \"" + command + "\"\n}\n";
    const ib::Status written = ib::writeFileAtomic(out / "info.json", info);
    if (!written.ok()) {
        std::fprintf(stderr, "%s\n", written.message.c_str());
        return 1;
    }
    std::printf("wrote %d frames (%dx%d) and info.json to %s\n", frames, size, size, out.string().c_str());
    return 0;
}
