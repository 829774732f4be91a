#pragma once
// Helpers shared by the tests: temporary folders, tiny synthetic drawings,
// the CLI's path.

#include "timing/Timesheet.h"

#include <opencv2/core.hpp>

#include <QString>
#include <QStringList>

class QProcess;

#include <filesystem>
#include <string>
#include <vector>

namespace ib::test {

// A white RGB drawing (CV_32FC3) with a black disc of `radius` at (cx, cy).
cv::Mat discDrawing(cv::Size size, double cx, double cy, double radius);

// n drawings of a disc moving `step` pixels to the right per drawing.
std::vector<cv::Mat> movingDisc(cv::Size size, int n, double step, double radius = 6);

// Writes drawings as 0001.png ... into `folder` (created); with
// `numberStep` 2, as key drawings 0001.png, 0003.png, 0005.png ...
void writeCut(const std::filesystem::path &folder, const std::vector<cv::Mat> &drawings, int numberStep = 1);

// A sheet of one column showing these drawings, one frame each.
Timesheet sheetShowing(const std::vector<std::string> &drawings);

// The `inbetween` binary built with the tests.
QString cliPath();

struct ProcessResult {
    int exitCode = -1;
    QString out;
    QString err;
};
// Starts the CLI with arguments and one compute thread (tests run in
// parallel), without waiting.
void startCli(QProcess &process, const QStringList &arguments);
// Runs the CLI with arguments and waits (timeout in seconds).
ProcessResult runCli(const QStringList &arguments, int timeoutSeconds = 300);

// Thread count for tests (1: they run in parallel).
void useTestThreads();

} // namespace ib::test
