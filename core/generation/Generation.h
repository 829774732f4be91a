#pragma once
// The ×2 / ×4 generation of SPEC.md §5 and the files it writes.
//   f_{i+1/2} = CNN(f_i, f_{i+1})
//   f_{i+1/4} = CNN(f_i, f_{i+1/2}),  f_{i+3/4} = CNN(f_{i+1/2}, f_{i+1})
// That order is Interpolator::inbetweens()'s default; the motion alone
// places each inbetween from the pair itself (MotionInterpolator.h).
// Between identical drawings (a hold) nothing is generated: the drawing is
// repeated, never blended.

#include "generation/Interpolator.h"
#include "io/Cut.h"
#include "util/CancelToken.h"
#include "util/Status.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ib {

// One frame of the result, in playback order.
struct PlannedFrame {
    int source = 0;        // index of the drawing it follows (0-based)
    double fraction = 0;   // 0 for the drawing itself, else 0.25 / 0.5 / 0.75
    bool generated() const { return fraction > 0; }
};

// factor 2: 2(n−1)+1 frames; factor 4: 4(n−1)+1 frames.
std::vector<PlannedFrame> planFrames(int drawingCount, int factor);

// Names of the output files: 0001.png, 0002.png, ...
std::string frameFileName(int index, const std::string &extension = ".png");

// Two drawings are a hold when they are practically identical.
bool isHold(const cv::Mat &a, const cv::Mat &b);

// The neighbours of the pair (first, second) of `sequence` (0-based), at
// the pair's own spacing: `first − step` and `second + step`, step =
// second − first. A neighbour that holds the drawing beside it (isHold) is
// left out: its flow says nothing about how the pair moves.
DrawingsAround drawingsAround(const std::vector<cv::Mat> &sequence, int first, int second);

// The inbetweens of one pair, in order (1 for factor 2, 3 for factor 4).
// `around`: the drawings before a and after b (Interpolator::inbetweens).
std::vector<cv::Mat> inbetweensForPair(Interpolator &interpolator, const cv::Mat &a, const cv::Mat &b, int factor,
                                       const DrawingsAround &around = {});

// The same for drawings `from` and `to` of a cut (0-based), with failures
// as messages naming both files: out of memory, an error in the network,
// an index outside the cut. A pair of consecutive drawings (to = from + 1)
// comes with the drawings around it in the cut's order; any other pair a
// sheet asks for (a cycle's return, a skipped drawing) with none.
Result<std::vector<cv::Mat>> inbetweensOfDrawings(const Cut &cut, Interpolator &interpolator, int from, int to, int factor);

struct GenerationProgress {
    int framesDone = 0;
    int framesTotal = 0;
};

struct GenerationCallbacks {
    std::function<void(const GenerationProgress &)> onProgress;
    // Each frame as it is written (index into the plan), for live previews.
    std::function<void(int frameIndex, const cv::Mat &)> onFrame;
};

struct GenerationRequest {
    int factor = 4;
    std::filesystem::path outputFolder;
    std::string extension = ".png";
};

// Writes every frame of the result and frames.json (written last, atomically,
// so its presence means the sequence is complete).
Status generateSequence(const Cut &cut, Interpolator &interpolator, const GenerationRequest &request,
                        const CancelToken *cancel, const GenerationCallbacks &callbacks);

// One frame listed in a generated folder's frames.json.
struct GeneratedFrame {
    std::filesystem::path file;  // in the folder
    PlannedFrame planned;
    std::string sourceFile;      // file name of the drawing it follows
    bool hold = false;           // a copy of that drawing: the pair is a hold
};

// What generateSequence() wrote, read back from <folder>/frames.json.
struct GeneratedSequence {
    std::filesystem::path folder;
    int factor = 4;
    int drawingCount = 0;
    int width = 0;
    int height = 0;
    std::vector<GeneratedFrame> frames;  // playback order
};

// Reads and checks frames.json: a missing file means the sequence is not
// complete; a damaged or hostile one (wrong types, file names leaving the
// folder, sources out of range, listed frames missing) is refused with a
// message naming the file and the problem.
Result<GeneratedSequence> readGeneratedSequence(const std::filesystem::path &folder);

} // namespace ib
