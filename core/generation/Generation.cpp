#include "generation/Generation.h"
#include "io/AtomicFile.h"
#include "io/ImageIo.h"
#include "io/JsonText.h"
#include "net/CpuMemory.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QFile>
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

DrawingsAround drawingsAround(const std::vector<cv::Mat> &sequence, int first, int second)
{
    DrawingsAround around;
    const int step = second - first, before = first - step, after = second + step;
    if (step <= 0 || first < 0 || size_t(second) >= sequence.size())
        return around;
    if (before >= 0 && !isHold(sequence[size_t(before)], sequence[size_t(first)]))
        around.before = sequence[size_t(before)];
    if (size_t(after) < sequence.size() && !isHold(sequence[size_t(after)], sequence[size_t(second)]))
        around.after = sequence[size_t(after)];
    return around;
}

std::vector<cv::Mat> inbetweensForPair(Interpolator &interpolator, const cv::Mat &a, const cv::Mat &b, int factor,
                                       const DrawingsAround &around)
{
    if (isHold(a, b))
        return std::vector<cv::Mat>(size_t(factor - 1), a.clone());
    return interpolator.inbetweens(a, b, factor, around);
}

Result<std::vector<cv::Mat>> inbetweensOfDrawings(const Cut &cut, Interpolator &interpolator, int from, int to, int factor)
{
    if (from < 0 || to < 0 || from >= cut.count() || to >= cut.count())
        return Status::badInput(toStd(GenerationText::tr("Drawings %1 → %2 asked of a cut of %n drawing(s)", "", cut.count())
                                          .arg(from + 1).arg(to + 1)));
    const QString a = displayPath(cut.files[size_t(from)].filename());
    const QString b = displayPath(cut.files[size_t(to)].filename());
    try {
        const DrawingsAround around = to == from + 1 ? drawingsAround(cut.drawings, from, to) : DrawingsAround{};
        return inbetweensForPair(interpolator, cut.drawings[size_t(from)], cut.drawings[size_t(to)], factor, around);
    } catch (const std::bad_alloc &) {
        return Status::failure(toStd(GenerationText::tr("Out of memory while generating between %1 and %2; use smaller tiles").arg(a, b)));
    } catch (const std::exception &e) {
        return Status::failure(toStd(GenerationText::tr("Generation failed between %1 and %2: %3").arg(a, b, QString::fromLocal8Bit(e.what()))));
    }
}

Status generateSequence(const Cut &cut, Interpolator &interpolator, const GenerationRequest &request,
                        const CancelToken *cancel, const GenerationCallbacks &callbacks)
{
    const CpuMemoryJobScope memoryScope;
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
    auto emitFrame = [&](const cv::Mat &image, const PlannedFrame &f, bool hold) -> Status {
        const std::string file = frameFileName(index, request.extension);
        Status s = saveDrawing(request.outputFolder / file, image);
        if (!s.ok())
            return s;
        QJsonObject entry;
        entry[QStringLiteral("file")] = QString::fromStdString(file);
        entry[QStringLiteral("source")] = f.source;
        entry[QStringLiteral("sourceFile")] = QString::fromStdString(cut.files[size_t(f.source)].filename().string());
        entry[QStringLiteral("fraction")] = f.fraction;
        if (hold)
            entry[QStringLiteral("hold")] = true;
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
        Status s = emitFrame(cut.drawings[size_t(i)], plan[size_t(index)], false);
        if (!s.ok())
            return s;
        if (i + 1 == cut.count())
            break;
        const bool hold = isHold(cut.drawings[size_t(i)], cut.drawings[size_t(i + 1)]);
        auto between = inbetweensOfDrawings(cut, interpolator, i, i + 1, request.factor);
        if (!between.ok())
            return between.status();
        for (const cv::Mat &m : *between) {
            Status st = emitFrame(m, plan[size_t(index)], hold);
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

Result<GeneratedSequence> readGeneratedSequence(const std::filesystem::path &folder)
{
    const std::filesystem::path jsonPath = folder / "frames.json";
    std::error_code ec;
    if (!std::filesystem::exists(jsonPath, ec))
        return Status::badInput(toStd(GenerationText::tr("%1 holds no complete generated sequence (frames.json is missing); "
                                                         "run 'inbetween generate' into it first")
                                          .arg(displayPath(folder))));
    QFile file(QString::fromStdString(jsonPath.string()));
    if (!file.open(QIODevice::ReadOnly))
        return Status::badInput(toStd(GenerationText::tr("Cannot read %1: %2").arg(displayPath(jsonPath), file.errorString())));
    // frames.json lists one entry per frame; 100 MB is far beyond any cut.
    if (file.size() > 100 * 1024 * 1024)
        return Status::badInput(toStd(GenerationText::tr("%1 is too large to be a list of frames").arg(displayPath(jsonPath))));
    QJsonParseError parseError{};
    const QJsonDocument doc = parseUserJson(file.readAll(), &parseError);
    auto damaged = [&](const QString &why) {
        return Status::badInput(toStd(GenerationText::tr("%1 is damaged: %2").arg(displayPath(jsonPath), why)));
    };
    if (parseError.error != QJsonParseError::NoError)
        return damaged(GenerationText::tr("%1 at byte %2").arg(parseError.errorString()).arg(parseError.offset));
    if (!doc.isObject())
        return damaged(GenerationText::tr("it is not a JSON object"));
    const QJsonObject root = doc.object();
    auto wholeNumber = [](const QJsonValue &v, int low, int high, int *out) {
        if (!v.isDouble())
            return false;
        const double d = v.toDouble();
        if (!(d >= low && d <= high) || d != double(int(d)))
            return false;
        *out = int(d);
        return true;
    };
    GeneratedSequence sequence;
    sequence.folder = folder;
    constexpr int kMaxDrawings = 100000;
    constexpr int kMaxSide = 1 << 16;
    if (!wholeNumber(root.value(QStringLiteral("factor")), 2, 4, &sequence.factor) || sequence.factor == 3)
        return damaged(GenerationText::tr("\"factor\" must be 2 or 4"));
    if (!wholeNumber(root.value(QStringLiteral("drawings")), 2, kMaxDrawings, &sequence.drawingCount))
        return damaged(GenerationText::tr("\"drawings\" must be a whole number from 2 to %1").arg(kMaxDrawings));
    if (!wholeNumber(root.value(QStringLiteral("width")), 1, kMaxSide, &sequence.width)
        || !wholeNumber(root.value(QStringLiteral("height")), 1, kMaxSide, &sequence.height))
        return damaged(GenerationText::tr("\"width\" and \"height\" must be whole numbers from 1 to %1").arg(kMaxSide));
    const QJsonValue framesValue = root.value(QStringLiteral("frames"));
    if (!framesValue.isArray())
        return damaged(GenerationText::tr("\"frames\" must be a list"));
    const QJsonArray frames = framesValue.toArray();
    const std::vector<PlannedFrame> plan = planFrames(sequence.drawingCount, sequence.factor);
    if (size_t(frames.size()) != plan.size())
        return damaged(GenerationText::tr("it lists %1 frames; %2 drawings at ×%3 make %4")
                           .arg(frames.size()).arg(sequence.drawingCount).arg(sequence.factor).arg(plan.size()));
    for (qsizetype i = 0; i < frames.size(); ++i) {
        const QJsonObject entry = frames.at(i).toObject();
        const QString name = entry.value(QStringLiteral("file")).toString();
        // A plain file name in the folder, never a path out of it.
        if (name.isEmpty() || name.contains(QLatin1Char('/')) || name.contains(QLatin1Char('\\'))
            || name == QLatin1String(".") || name == QLatin1String(".."))
            return damaged(GenerationText::tr("frame %1 has no plain file name").arg(i + 1));
        GeneratedFrame frame;
        frame.file = folder / name.toStdString();
        if (!wholeNumber(entry.value(QStringLiteral("source")), 0, sequence.drawingCount - 1, &frame.planned.source))
            return damaged(GenerationText::tr("frame %1 follows no drawing of the cut").arg(i + 1));
        const QJsonValue fraction = entry.value(QStringLiteral("fraction"));
        frame.planned.fraction = fraction.toDouble(-1);
        // generateSequence() writes the frames in the order of planFrames().
        const PlannedFrame &where = plan[size_t(i)];
        if (!fraction.isDouble() || frame.planned.source != where.source || frame.planned.fraction != where.fraction)
            return damaged(GenerationText::tr("frame %1 is not the frame ×%2 puts there").arg(i + 1).arg(sequence.factor));
        frame.sourceFile = entry.value(QStringLiteral("sourceFile")).toString().toStdString();
        frame.hold = frame.planned.generated() && entry.value(QStringLiteral("hold")).toBool(false);
        if (!std::filesystem::is_regular_file(frame.file, ec))
            return Status::badInput(toStd(GenerationText::tr("%1 lists %2, which is missing")
                                              .arg(displayPath(jsonPath), displayPath(frame.file.filename()))));
        sequence.frames.push_back(std::move(frame));
    }
    return sequence;
}

} // namespace ib
