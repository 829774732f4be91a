#pragma once
// A cut: the drawings of one shot, in the order a person reads their names.

#include "util/Status.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ib {

// Natural order: "A2" < "A10", digits compared as numbers, case-insensitive.
bool naturalLess(const std::string &a, const std::string &b);

// The file list of a cut folder, sorted naturally; only drawing extensions.
Result<std::vector<std::filesystem::path>> listCutFolder(const std::filesystem::path &folder);

// Scan (line drawings on paper) or cel (painted): picks the loss weights.
enum class DrawingMode { Scan, Cel };
const char *modeName(DrawingMode m);

// Loaded drawings of a cut, all of one size (checked on load).
struct Cut {
    std::filesystem::path folder;
    std::vector<std::filesystem::path> files;
    std::vector<cv::Mat> drawings; // CV_32FC3 RGB [0,1]
    std::vector<std::string> notes;  // remarks worth showing (pages ignored...)

    cv::Size size() const { return drawings.empty() ? cv::Size() : drawings.front().size(); }
    int count() const { return int(drawings.size()); }
};

// Loads every drawing of a folder. Fails with a message that names the file
// for unreadable drawings, and both files when sizes differ.
Result<Cut> loadCut(const std::filesystem::path &folder);

// Loads an explicit list of files as a cut (same checks as loadCut).
Result<Cut> loadCutFiles(const std::filesystem::path &folder, const std::vector<std::filesystem::path> &files);

// Line drawings are mostly near-white paper with few, dark, unsaturated
// pixels; painted cels have large saturated or mid-grey areas.
DrawingMode detectMode(const Cut &cut);

// Training needs triplets: at least three drawings.
Status checkTrainable(const Cut &cut);

} // namespace ib
