#include "generation/Generation.h"
#include "io/AtomicFile.h"
#include "io/ImageIo.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

namespace ib {

namespace {
struct GenerationText {
    Q_DECLARE_TR_FUNCTIONS(Generation)
};
} // namespace

std::vector<PlannedFrame> planFrames(int n, int factor)
{
    std::vector<PlannedFrame> plan;
    for (int i = 0; i < n; ++i) {
        plan.push_back({i, 0.0});
        if (i + 1 == n)
            break;
        for (int k = 1; k < factor; ++k)
            plan.push_back({i, double(k) / factor});
    }
    return plan;
}

std::string frameFileName(int index, const std::string &extension)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%04d", index + 1);
    return std::string(buffer) + extension;
}

bool isHold(const cv::Mat &a, const cv::Mat &b)
{
    if (a.size() != b.size())
        return false;
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    double maxDiff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &maxDiff);
    return maxDiff < 2.0 / 255.0;
}

std::vector<cv::Mat> inbetweensForPair(Interpolator &interpolator, const cv::Mat &a, const cv::Mat &b, int factor)
{
    if (isHold(a, b))
        return std::vector<cv::Mat>(size_t(factor - 1), a.clone());
    const cv::Mat half = interpolator.interpolate(a, b);
    if (factor == 2)
        return {half};
    return {interpolator.interpolate(a, half), half, interpolator.interpolate(half, b)};
}

Status generateSequence(const Cut &cut, Interpolator &interpolator, const GenerationRequest &request,
                        const CancelToken *cancel, const GenerationCallbacks &callbacks)
{
    if (request.factor != 2 && request.factor != 4)
        return Status::usage(toStd(GenerationText::tr("The factor must be 2 or 4, not %1").arg(request.factor)));
    if (cut.count() < 2)
        return Status::badInput(toStd(GenerationText::tr("%1 has %n drawing(s); generating inbetweens needs at least 2", "", cut.count())
                                          .arg(displayPath(cut.folder))));
    std::error_code ec;
    std::filesystem::create_directories(request.outputFolder, ec);
    if (ec)
        return Status::failure(toStd(GenerationText::tr("Cannot create the output folder %1: %2")
                                         .arg(displayPath(request.outputFolder), QString::fromStdString(ec.message()))));
    // frames.json marks a complete sequence; remove it until this one is.
    std::filesystem::remove(request.outputFolder / "frames.json", ec);

    const std::vector<PlannedFrame> plan = planFrames(cut.count(), request.factor);
    GenerationProgress progress{0, int(plan.size())};
    QJsonArray frames;
    int index = 0;
    auto emitFrame = [&](const cv::Mat &image, const PlannedFrame &f) -> Status {
        const std::string file = frameFileName(index, request.extension);
        Status s = saveDrawing(request.outputFolder / file, image);
        if (!s.ok())
            return s;
        QJsonObject entry;
        entry[QStringLiteral("file")] = QString::fromStdString(file);
        entry[QStringLiteral("source")] = f.source;
        entry[QStringLiteral("sourceFile")] = QString::fromStdString(cut.files[size_t(f.source)].filename().string());
        entry[QStringLiteral("fraction")] = f.fraction;
        frames.append(entry);
        if (callbacks.onFrame)
            callbacks.onFrame(index, image);
        ++index;
        progress.framesDone = index;
        if (callbacks.onProgress)
            callbacks.onProgress(progress);
        return Status::success();
    };

    for (int i = 0; i < cut.count(); ++i) {
        if (cancel && cancel->cancelled())
            return Status::cancelled(toStd(GenerationText::tr("Generation cancelled after %1 of %2 frames").arg(index).arg(plan.size())));
        Status s = emitFrame(cut.drawings[size_t(i)], plan[size_t(index)]);
        if (!s.ok())
            return s;
        if (i + 1 == cut.count())
            break;
        std::vector<cv::Mat> between;
        try {
            between = inbetweensForPair(interpolator, cut.drawings[size_t(i)], cut.drawings[size_t(i + 1)], request.factor);
        } catch (const std::bad_alloc &) {
            return Status::failure(toStd(GenerationText::tr("Out of memory while generating between %1 and %2; use smaller tiles")
                                             .arg(displayPath(cut.files[size_t(i)].filename()), displayPath(cut.files[size_t(i + 1)].filename()))));
        } catch (const std::exception &e) {
            return Status::failure(toStd(GenerationText::tr("Generation failed between %1 and %2: %3")
                                             .arg(displayPath(cut.files[size_t(i)].filename()), displayPath(cut.files[size_t(i + 1)].filename()),
                                                  QString::fromLocal8Bit(e.what()))));
        }
        for (const cv::Mat &m : between) {
            Status st = emitFrame(m, plan[size_t(index)]);
            if (!st.ok())
                return st;
        }
    }

    QJsonObject root;
    root[QStringLiteral("factor")] = request.factor;
    root[QStringLiteral("drawings")] = cut.count();
    root[QStringLiteral("width")] = cut.size().width;
    root[QStringLiteral("height")] = cut.size().height;
    root[QStringLiteral("frames")] = frames;
    return writeFileAtomic(request.outputFolder / "frames.json", QJsonDocument(root).toJson().toStdString());
}

} // namespace ib
