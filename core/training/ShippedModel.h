#pragma once
// The start model shipped with the app for line art (resources/models/):
// the aligned preset's erase-only network trained beforehand on synthetic
// drawings of our own, never on the evaluation sequences
// (tools/quality-lab/pretrain_line_model.sh rebuilds it). A new line-art
// model on a cut too short to check a correction learned from it starts
// from it (TrainingRequest::shippedStart), and is checked on the cut.

#include <filesystem>

namespace ib {

constexpr const char *kShippedLineArtModelName = "synthetic-line.ibm";

// Where the file is: installed, in <prefix>/share/inbetween-studio/models
// next to <prefix>/bin; else in the source tree the program was built
// from. Empty when neither has it (the run then starts from random weights).
std::filesystem::path shippedLineArtModel();

} // namespace ib
