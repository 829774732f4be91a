#pragma once
// Generating what a timesheet asks for on the drawings of one cut: the
// inbetweens between the drawings its columns change between (nothing
// across a hold), or, on a sheet with ○ marks, exactly those its marks ask
// for (resultTimesheet(), core/timing/Timesheet.h, decides which).
//
// The window (gui/CutSession, gui/GenerationWorker) and `inbetween generate
// --timesheet` both go through these functions, so a sheet asks the same
// inbetweens of both.
//
// Thread safety: reentrant functions on values; makeSheetInbetweens() runs
// its callback on the calling thread.

#include "generation/Generation.h"
#include "timing/DrawingIds.h"
#include "timing/Timesheet.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ib {

// The inbetweens one pair of the cut's drawings must give.
struct SheetInbetween {
    int from = 0;               // drawing indices in the cut
    int to = 0;
    int factor = 2;             // inbetweensForPair() factor: 4 when a quarter is wanted
    std::vector<int> quarters;  // 1, 2, 3 = 1/4, 1/2, 3/4, ascending
};

struct SheetNeeds {
    std::vector<SheetInbetween> inbetweens;  // each pair once, in order of first appearance
    std::vector<std::string> unknownDrawings; // ids the sheet changes between that the cut lacks
};

// Whether generating a sheet writes the whole ×factor sequence (with the
// inbetweens it lacks beside it): not for a sheet with ○ marks, which needs
// only the inbetweens its marks ask for.
bool sheetGeneratesWholeSequence(const Timesheet &sheet);

// The frame of the ×factor sequence (an index into planFrames()) that is
// the inbetween from → to at quarter/4, or −1 when the sequence has none.
int sequenceFrameFor(int factor, int from, int to, int quarter);

// Where a project's result folder keeps the inbetween from → to at
// quarter/4: its frame of the ×factor sequence (0001.png …) when the
// sequence has one, else extra/<from+1>_<to+1>_<quarter>.png. The window
// and `inbetween generate --with-timesheet` (which the farm runs) both keep
// results this way, so the window opens a farm's result with its timing.
std::filesystem::path resultFileFor(const std::filesystem::path &folder, int factor, int from, int to, int quarter,
                                    const std::string &extension = ".png");

// What `sheet` at `factor` needs from the cut's drawings. With
// `beyondSequence`, what the ×factor sequence already holds is left out.
// Fails where resultTimesheet() does.
Result<SheetNeeds> sheetInbetweens(const Timesheet &sheet, int factor, const DrawingIds &ids, bool beyondSequence);

// Makes the inbetweens pair by pair and hands each to `take` (index into
// `needs`, index into its quarters, the image), which saves or shows it.
// Stops at a cancel (Cancelled) or at the first failure `take` returns.
Status makeSheetInbetweens(const Cut &cut, Interpolator &interpolator, const std::vector<SheetInbetween> &needs,
                           const CancelToken *cancel,
                           const std::function<Status(size_t item, size_t quarter, const cv::Mat &image)> &take);

} // namespace ib
