#include "TestSupport.h"

#include "io/ImageIo.h"
#include "net/Device.h"

#include <QProcess>
#include <QProcessEnvironment>

#include <opencv2/imgproc.hpp>

namespace ib::test {

cv::Mat discDrawing(cv::Size size, double cx, double cy, double radius)
{
    cv::Mat m(size, CV_32FC3, cv::Scalar::all(1.0));
    cv::circle(m, cv::Point2d(cx, cy), int(radius), cv::Scalar::all(0.0), cv::FILLED, cv::LINE_AA);
    return m;
}

std::vector<cv::Mat> movingDisc(cv::Size size, int n, double step, double radius)
{
    std::vector<cv::Mat> out;
    for (int i = 0; i < n; ++i)
        out.push_back(discDrawing(size, size.width * 0.3 + i * step, size.height * 0.5, radius));
    return out;
}

void writeCut(const std::filesystem::path &folder, const std::vector<cv::Mat> &drawings, int numberStep)
{
    std::filesystem::create_directories(folder);
    for (size_t i = 0; i < drawings.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "%04zu.png", i * size_t(numberStep) + 1);
        saveDrawing(folder / name, drawings[i]);
    }
}

Timesheet sheetShowing(const std::vector<std::string> &drawings)
{
    Timesheet sheet;
    sheet.duration = int(drawings.size());
    Column &column = sheet.addColumn();
    for (size_t i = 0; i < drawings.size(); ++i)
        column.cells[i] = Cell::ofDrawing(drawings[i]);
    return sheet;
}

QString cliPath()
{
    return QProcessEnvironment::systemEnvironment().value(QStringLiteral("IB_CLI"), QStringLiteral("inbetween"));
}

void startCli(QProcess &p, const QStringList &arguments)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("OMP_NUM_THREADS"), QStringLiteral("1"));
    p.setProcessEnvironment(env);
    p.start(cliPath(), QStringList(arguments) << QStringLiteral("--threads") << QStringLiteral("1"));
}

ProcessResult runCli(const QStringList &arguments, int timeoutSeconds)
{
    QProcess p;
    startCli(p, arguments);
    ProcessResult r;
    if (!p.waitForFinished(timeoutSeconds * 1000)) {
        p.kill();
        p.waitForFinished();
        r.err = QStringLiteral("timed out");
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    return r;
}

void useTestThreads() { configureThreads(1); }

} // namespace ib::test
