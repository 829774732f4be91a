// How far a line-art cut's lines move between consecutive cut drawings,
// measured with the motion alone's fused line-art flow (fuseLineFlows):
// the flow's length at every ink pixel (gray < 0.99) of the first drawing
// of each pair, per pair and over the cut (docs/quality.md, "Shifts set
// from the cut's motion, not kept").
//
//   cut_motion SEQ [STEP]   the cut is every STEP-th frame (2: like evaluate)
//
// Built against a configured build tree (tools/build.sh), from its build
// folder, with the link line of any of its tools:
//   cd build && c++ -std=gnu++17 -O2 -D_GLIBCXX_USE_CXX11_ABI=1 -I../core -isystem /usr/include/opencv4 \
//     -isystem /usr/include/torch/csrc/api/include -isystem /usr/include/x86_64-linux-gnu/qt6 \
//     -isystem /usr/include/x86_64-linux-gnu/qt6/QtCore -fPIC ../tools/quality-lab/cut_motion.cpp -o /tmp/cut_motion \
//     $(sed -n '/^build tools\/make-synthetic-sequence:/,/LINK_LIBRARIES/s/^ *LINK_LIBRARIES = //p' build.ninja | sed 's/"//g')
#include "generation/MotionAlignment.h"
#include "io/ImageIo.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

using namespace ib;

static double percentile(std::vector<float> values, double p)
{
    if (values.empty())
        return 0;
    const size_t k = size_t(p * double(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + long(k), values.end());
    return values[k];
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: cut_motion SEQ [STEP]\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    const int step = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto &entry : std::filesystem::directory_iterator(dir, ec))
        if (entry.path().extension() == ".png")
            files.push_back(entry.path());
    if (ec || files.size() < size_t(step) + 1) {
        std::fprintf(stderr, "%s: no cut of two or more PNG drawings\n", dir.c_str());
        return 1;
    }
    std::sort(files.begin(), files.end());
    std::vector<cv::Mat> cut;
    for (size_t i = 0; i < files.size(); i += size_t(step)) {
        auto drawing = loadDrawing(files[i]);
        if (!drawing.ok()) {
            std::fprintf(stderr, "%s\n", drawing.status().message.c_str());
            return 1;
        }
        cut.push_back(*drawing);
    }
    MotionSettings motion;
    motion.flow = MotionFlow::Fused;
    MotionAligner aligner(DrawingMode::Scan, motion);
    std::vector<float> all, pairMedians;
    for (size_t i = 0; i + 1 < cut.size(); ++i) {
        const cv::Mat flow = aligner.flow(cut[i], cut[i + 1]);
        cv::Mat gray;
        cv::cvtColor(cut[i], gray, cv::COLOR_RGB2GRAY);
        std::vector<float> lengths;
        for (int y = 0; y < gray.rows; ++y)
            for (int x = 0; x < gray.cols; ++x)
                if (gray.at<float>(y, x) < 0.99f) {
                    const cv::Vec2f v = flow.at<cv::Vec2f>(y, x);
                    lengths.push_back(std::hypot(v[0], v[1]));
                }
        all.insert(all.end(), lengths.begin(), lengths.end());
        pairMedians.push_back(float(percentile(lengths, 0.5)));
        std::printf("pair %zu: median %.1f p75 %.1f p90 %.1f px (%zu ink px)\n", i + 1, percentile(lengths, 0.5),
                    percentile(lengths, 0.75), percentile(lengths, 0.9), lengths.size());
    }
    std::printf("cut %s: median %.1f p75 %.1f p90 %.1f px; median of the pairs' medians %.1f px\n",
                dir.filename().c_str(), percentile(all, 0.5), percentile(all, 0.75), percentile(all, 0.9),
                percentile(pairMedians, 0.5));
}
