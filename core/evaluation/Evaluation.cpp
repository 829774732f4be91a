#include "evaluation/Evaluation.h"
#include "generation/Generation.h"
#include "net/CpuMemory.h"
#include "util/Text.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cmath>
#include <map>

namespace ib {

namespace {
struct EvaluationText {
    Q_DECLARE_TR_FUNCTIONS(Evaluation)
};

FrameScores meanWhere(const std::vector<FrameEvaluation> &frames, bool (*keep)(double fraction))
{
    std::vector<FrameScores> chosen;
    for (const FrameEvaluation &f : frames)
        if (keep(f.target.fraction))
            chosen.push_back(f.scores);
    return meanScores(chosen);
}

bool isHalf(double fraction) { return std::abs(fraction - 0.5) < 1e-9; }
bool isQuarter(double fraction) { return !isHalf(fraction); }
bool any(double) { return true; }
} // namespace

HoldOutSplit holdOutSplit(int frameCount, int factor)
{
    HoldOutSplit split;
    split.factor = factor;
    if (factor != 2 && factor != 4)
        return split;
    for (int i = 0; i < frameCount; i += factor)
        split.cutFrames.push_back(i);
    for (size_t k = 0; k + 1 < split.cutFrames.size(); ++k) {
        const int before = split.cutFrames[k], after = split.cutFrames[k + 1];
        for (int f = before + 1; f < after; ++f)
            split.targets.push_back({f, before, after, double(f - before) / double(after - before)});
    }
    return split;
}

SequenceInfo readSequenceInfo(const std::filesystem::path &folder, const Cut &cut, std::string *warning)
{
    SequenceInfo info;
    info.name = folder.filename().string();
    if (info.name.empty()) // "folder/" has an empty file name
        info.name = folder.parent_path().filename().string();

    const std::filesystem::path infoPath = folder / "info.json";
    QFile file(QString::fromStdString(infoPath.string()));
    if (file.exists()) {
        if (file.open(QIODevice::ReadOnly)) {
            QJsonParseError error;
            const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
            const QJsonValue style = doc.isObject() ? doc.object().value(QStringLiteral("style")) : QJsonValue();
            if (style.isString()) {
                info.style = style.toString().toStdString();
                info.lineArt = style.toString().trimmed().startsWith(QLatin1String("lineart"), Qt::CaseInsensitive);
                info.fromInfoFile = true;
                return info;
            }
            if (warning)
                *warning = toStd(EvaluationText::tr("%1 has no \"style\" text (%2); judging the drawings instead")
                                     .arg(displayPath(infoPath),
                                          error.error != QJsonParseError::NoError ? error.errorString()
                                                                                  : EvaluationText::tr("no such field")));
        } else if (warning) {
            *warning = toStd(EvaluationText::tr("Cannot read %1 (%2); judging the drawings instead")
                                 .arg(displayPath(infoPath), file.errorString()));
        }
    }
    const DrawingMode mode = detectMode(cut);
    info.lineArt = mode == DrawingMode::Scan;
    info.style = std::string("detected: ") + modeName(mode);
    return info;
}

Result<std::vector<MethodEvaluation>> evaluateMethods(const std::vector<cv::Mat> &frames, const HoldOutSplit &split,
                                                      const std::vector<Interpolator *> &methods,
                                                      const CancelToken *cancel,
                                                      const std::function<void(const EvaluationProgress &)> &onProgress)
{
    const CpuMemoryJobScope memoryScope;
    if (split.targets.empty())
        return Status::badInput(toStd(EvaluationText::tr("%n frame(s) leave no frame to hold out at factor %1; "
                                                         "the sequence needs at least %2 frames", "", int(frames.size()))
                                          .arg(split.factor).arg(split.factor + 1)));
    for (const cv::Mat &f : frames)
        if (f.size() != frames.front().size() || f.type() != CV_32FC3)
            return Status::badInput(toStd(EvaluationText::tr("The frames of a sequence must all be RGB drawings of one size")));
    for (const HoldOutTarget &t : split.targets)
        if (t.frame < 0 || t.before < 0 || t.after >= int(frames.size()))
            return Status::usage(toStd(EvaluationText::tr("The hold-out split does not fit a sequence of %1 frames").arg(frames.size())));

    // Targets grouped by the pair of cut drawings they lie between.
    std::map<std::pair<int, int>, std::vector<HoldOutTarget>> pairs;
    for (const HoldOutTarget &t : split.targets)
        pairs[{t.before, t.after}].push_back(t);

    EvaluationProgress progress;
    progress.stepsTotal = int(methods.size() * pairs.size());
    std::vector<MethodEvaluation> results;
    for (Interpolator *method : methods) {
        MethodEvaluation eval;
        eval.method = method->name();
        progress.method = eval.method;
        for (const auto &[pair, targets] : pairs) {
            if (cancel && cancel->cancelled())
                return Status::cancelled(toStd(EvaluationText::tr("Evaluation cancelled")));
            const auto started = std::chrono::steady_clock::now();
            const std::vector<cv::Mat> predicted =
                inbetweensForPair(*method, frames[size_t(pair.first)], frames[size_t(pair.second)], split.factor,
                                  drawingsAround(frames, pair.first, pair.second));
            eval.predictionSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            if (predicted.size() != targets.size())
                return Status::failure(toStd(EvaluationText::tr("%1 made %2 inbetweens between frames %3 and %4; %5 were expected")
                                                 .arg(QString::fromStdString(eval.method)).arg(predicted.size())
                                                 .arg(pair.first + 1).arg(pair.second + 1).arg(targets.size())));
            for (size_t k = 0; k < targets.size(); ++k) {
                const cv::Mat &truth = frames[size_t(targets[k].frame)];
                if (predicted[k].size() != truth.size() || predicted[k].type() != CV_32FC3)
                    return Status::failure(toStd(EvaluationText::tr("%1 returned an image of the wrong size or type")
                                                     .arg(QString::fromStdString(eval.method))));
                eval.frames.push_back({targets[k], scoreFrame(predicted[k], truth)});
            }
            ++progress.stepsDone;
            if (onProgress)
                onProgress(progress);
        }
        eval.mean = meanWhere(eval.frames, any);
        eval.meanHalf = meanWhere(eval.frames, isHalf);
        eval.meanQuarters = meanWhere(eval.frames, isQuarter);
        results.push_back(std::move(eval));
    }
    return results;
}

} // namespace ib
