#include "farm/FarmEpisode.h"
#include "io/AtomicFile.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <algorithm>
#include <cmath>

namespace ib {

namespace {
struct FarmText {
    Q_DECLARE_TR_FUNCTIONS(Farm)
};

QString farmDir(const QString &root) { return QDir(root).filePath(QStringLiteral("farm")); }

// A single, ordinary path component: what a cut folder name must be.
bool isPlainName(const QString &name)
{
    return !name.isEmpty() && name != QLatin1String(".") && name != QLatin1String("..")
           && !name.contains(QLatin1Char('/')) && !name.contains(QLatin1Char('\\')) && !name.contains(QChar(0));
}
} // namespace

const FarmCut *FarmEpisode::cutForTask(int task) const
{
    for (const FarmCut &cut : cuts)
        if (cut.task == task)
            return &cut;
    return nullptr;
}

namespace farm {
QString manifestPath(const QString &root) { return QDir(farmDir(root)).filePath(QStringLiteral("episode.json")); }
QString scriptPath(const QString &root) { return QDir(farmDir(root)).filePath(QStringLiteral("episode.sbatch")); }
QString jobsPath(const QString &root) { return QDir(farmDir(root)).filePath(QStringLiteral("jobs.tsv")); }
QString slurmOutputFolder(const QString &root) { return QDir(farmDir(root)).filePath(QStringLiteral("slurm")); }
} // namespace farm

QString sanitizedCutName(const QString &name)
{
    constexpr int kMaxLength = 40; // 120 bytes of UTF-8 at most: far below NAME_MAX
    const QString normalized = name.normalized(QString::NormalizationForm_C);
    QString out;
    bool lastWasUnderscore = false;
    for (int i = 0; i < normalized.size() && out.size() < kMaxLength; ++i) {
        const QChar c = normalized.at(i);
        if (c.isHighSurrogate() && i + 1 < normalized.size()) {
            // Letters outside the BMP (rare CJK) come as pairs; keep or drop both.
            const char32_t ucs = QChar::surrogateToUcs4(c, normalized.at(i + 1));
            ++i;
            if (QChar::isLetterOrNumber(ucs) && out.size() + 2 <= kMaxLength) {
                out += c;
                out += normalized.at(i);
                lastWasUnderscore = false;
            } else if (!lastWasUnderscore) {
                out += QLatin1Char('_');
                lastWasUnderscore = true;
            }
            continue;
        }
        const bool keep = (c.isLetterOrNumber() && !c.isSurrogate()) || c == QLatin1Char('-') || c == QLatin1Char('.')
                          || c == QLatin1Char('_');
        if (keep) {
            out += c;
            lastWasUnderscore = c == QLatin1Char('_');
        } else if (!lastWasUnderscore) {
            out += QLatin1Char('_');
            lastWasUnderscore = true;
        }
    }
    // No leading '.' (hidden files) or '-' (read as an option by tools).
    while (!out.isEmpty() && (out.front() == QLatin1Char('_') || out.front() == QLatin1Char('.') || out.front() == QLatin1Char('-')))
        out.remove(0, 1);
    while (!out.isEmpty() && (out.back() == QLatin1Char('_') || out.back() == QLatin1Char('.')))
        out.chop(1);
    return out.isEmpty() ? QStringLiteral("cut") : out;
}

QString cutFolderName(int task, const QString &name, int cutCount)
{
    const int width = std::max(4, int(QString::number(std::max(cutCount, 1)).size()));
    return QStringLiteral("%1-%2").arg(task, width, 10, QLatin1Char('0')).arg(sanitizedCutName(name));
}

QJsonObject episodeToJson(const FarmEpisode &episode)
{
    QJsonObject settings;
    const FarmSettings &s = episode.settings;
    settings[QStringLiteral("preset")] = s.preset;
    settings[QStringLiteral("minutes")] = s.minutes;
    settings[QStringLiteral("iterations")] = double(s.iterations);
    settings[QStringLiteral("factor")] = s.factor;
    settings[QStringLiteral("threads")] = s.threads;
    settings[QStringLiteral("device")] = s.device;
    settings[QStringLiteral("checkpoint_minutes")] = s.checkpointMinutes;
    QJsonArray cuts;
    for (const FarmCut &cut : episode.cuts) {
        QJsonObject c;
        c[QStringLiteral("task")] = cut.task;
        c[QStringLiteral("name")] = cut.name;
        c[QStringLiteral("source")] = cut.source;
        c[QStringLiteral("folder")] = cut.folder;
        if (!cut.timesheet.isEmpty())
            c[QStringLiteral("timesheet")] = cut.timesheet;
        cuts.append(c);
    }
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("inbetween-farm-episode");
    root[QStringLiteral("version")] = FarmEpisode::kFormatVersion;
    root[QStringLiteral("settings")] = settings;
    root[QStringLiteral("cuts")] = cuts;
    return root;
}

Result<FarmEpisode> episodeFromJson(const QJsonObject &json, const QString &file)
{
    auto bad = [&](const QString &what) {
        return Status::badInput(toStd(FarmText::tr("%1 is not a valid farm manifest: %2").arg(file, what)));
    };
    if (json.value(QStringLiteral("format")).toString() != QLatin1String("inbetween-farm-episode"))
        return bad(FarmText::tr("unknown format"));
    const int version = json.value(QStringLiteral("version")).toInt(-1);
    if (version < 1 || version > FarmEpisode::kFormatVersion)
        return bad(FarmText::tr("version %1 is not supported (this build reads up to %2)")
                       .arg(version).arg(FarmEpisode::kFormatVersion));
    const QJsonObject s = json.value(QStringLiteral("settings")).toObject();
    FarmEpisode episode;
    FarmSettings &settings = episode.settings;
    settings.preset = s.value(QStringLiteral("preset")).toString(settings.preset);
    settings.minutes = s.value(QStringLiteral("minutes")).toDouble(0);
    settings.iterations = qint64(s.value(QStringLiteral("iterations")).toDouble(0));
    settings.factor = s.value(QStringLiteral("factor")).toInt(4);
    settings.threads = s.value(QStringLiteral("threads")).toInt(0);
    settings.device = s.value(QStringLiteral("device")).toString(settings.device);
    settings.checkpointMinutes = s.value(QStringLiteral("checkpoint_minutes")).toDouble(0);
    if (!std::isfinite(settings.minutes) || settings.minutes < 0 || settings.iterations < 0
        || (settings.factor != 2 && settings.factor != 4) || settings.threads < 0 || settings.threads > 4096
        || !std::isfinite(settings.checkpointMinutes) || settings.checkpointMinutes < 0)
        return bad(FarmText::tr("settings out of range"));

    const QJsonValue cutsValue = json.value(QStringLiteral("cuts"));
    if (!cutsValue.isArray() || cutsValue.toArray().isEmpty())
        return bad(FarmText::tr("no cuts"));
    QSet<int> tasks;
    QSet<QString> folders;
    for (const QJsonValue &v : cutsValue.toArray()) {
        if (!v.isObject())
            return bad(FarmText::tr("a cut entry is not an object"));
        const QJsonObject o = v.toObject();
        FarmCut cut;
        cut.task = o.value(QStringLiteral("task")).toInt(0);
        cut.name = o.value(QStringLiteral("name")).toString();
        cut.source = o.value(QStringLiteral("source")).toString();
        cut.folder = o.value(QStringLiteral("folder")).toString();
        const QJsonValue timesheet = o.value(QStringLiteral("timesheet"));
        if (!timesheet.isUndefined() && !timesheet.isString())
            return bad(FarmText::tr("the timesheet of task %1 is not a path").arg(cut.task));
        cut.timesheet = timesheet.toString();
        if (cut.task < 1 || tasks.contains(cut.task))
            return bad(FarmText::tr("task numbers must be positive and distinct"));
        if (!isPlainName(cut.folder) || folders.contains(cut.folder))
            return bad(FarmText::tr("cut folder '%1' is not a plain, distinct name").arg(cut.folder));
        if (cut.source.isEmpty() || !QDir::isAbsolutePath(cut.source))
            return bad(FarmText::tr("the source of task %1 is not an absolute path").arg(cut.task));
        if (!cut.timesheet.isEmpty() && !QDir::isAbsolutePath(cut.timesheet))
            return bad(FarmText::tr("the timesheet of task %1 is not an absolute path").arg(cut.task));
        tasks.insert(cut.task);
        folders.insert(cut.folder);
        episode.cuts.push_back(cut);
    }
    return episode;
}

Result<FarmEpisode> readEpisode(const QString &root)
{
    const QString file = farm::manifestPath(root);
    auto bytes = readFileBytes(file.toStdString());
    if (!bytes.ok())
        return Status::badInput(toStd(FarmText::tr("%1 holds no farm episode (%2 is missing or unreadable)")
                                          .arg(root, file)));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(
        QByteArray(reinterpret_cast<const char *>(bytes->data()), qsizetype(bytes->size())), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        return Status::badInput(toStd(FarmText::tr("%1 is damaged: %2").arg(file, error.errorString())));
    return episodeFromJson(doc.object(), file);
}

Status writeEpisode(const QString &root, const FarmEpisode &episode)
{
    if (!QDir().mkpath(farmDir(root)))
        return Status::failure(toStd(FarmText::tr("Cannot create %1").arg(farmDir(root))));
    return writeFileAtomic(farm::manifestPath(root).toStdString(),
                           QJsonDocument(episodeToJson(episode)).toJson().toStdString());
}

} // namespace ib
