#include "project/Project.h"
#include "io/AtomicFile.h"
#include "io/Cut.h"
#include "io/JsonText.h"
#include "timing/Xdts.h"
#include "training/TrainingSettings.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>

namespace ib {

namespace {
struct ProjectText {
    Q_DECLARE_TR_FUNCTIONS(Project)
};

const QLatin1String kFormatName("inbetween-studio-project");
constexpr qint64 kMaxProjectBytes = 64ll * 1024 * 1024;
constexpr qsizetype kMaxPathBytes = 4096;
constexpr int kMaxFps = 1000;

// Normal form without a trailing separator, so "/a/b/." and "/a/b" compare equal.
std::filesystem::path clean(const std::filesystem::path &path)
{
    std::filesystem::path normal = path.lexically_normal();
    if (!normal.has_filename() && normal.has_relative_path())
        normal = normal.parent_path();
    return normal;
}

std::filesystem::path projectFolder(const std::filesystem::path &projectFile)
{
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::absolute(projectFile, ec);
    if (ec)
        absolute = projectFile;
    return clean(absolute).parent_path();
}

// Relative when under the project's folder, so a project moved together
// with its cut keeps working; absolute otherwise, so moving the project
// alone does not break a cut kept elsewhere.
QString storedPath(const std::filesystem::path &path, const std::filesystem::path &base)
{
    if (path.empty())
        return {};
    const std::filesystem::path absolute = clean(path.is_absolute() ? path : base / path);
    const std::filesystem::path relative = absolute.lexically_relative(base);
    const bool under = !relative.empty() && *relative.begin() != std::filesystem::path("..");
    return QString::fromStdString((under ? relative : absolute).generic_u8string());
}

std::filesystem::path loadedPath(const QString &stored, const std::filesystem::path &base)
{
    if (stored.isEmpty())
        return {};
    const std::filesystem::path path = std::filesystem::u8path(stored.toStdString());
    return clean(path.is_absolute() ? path : base / path);
}

class Reader {
public:
    explicit Reader(const std::filesystem::path &file) : m_file(file) {}

    Status fail(const QString &problem) const
    {
        return Status::badInput(toStd(ProjectText::tr("Cannot open the project %1: %2.").arg(displayPath(m_file), problem)));
    }
    Status wrongType(const QString &key, const QString &expected) const
    {
        return fail(ProjectText::tr("“%1” should be %2").arg(key, expected));
    }

    Status object(const QJsonObject &o, const char *key, const QString &location, QJsonObject *out) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            return Status::success();
        if (!v.isObject())
            return wrongType(location, ProjectText::tr("an object"));
        *out = v.toObject();
        return Status::success();
    }

    Status path(const QJsonObject &o, const char *key, const QString &location, const std::filesystem::path &base,
                std::filesystem::path *out) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            return Status::success();
        if (!v.isString())
            return wrongType(location, ProjectText::tr("a path (text)"));
        const QString text = v.toString();
        if (text.toUtf8().size() > kMaxPathBytes)
            return fail(ProjectText::tr("the path “%1” is longer than %2 bytes").arg(location).arg(kMaxPathBytes));
        if (text.contains(QChar(0)))
            return fail(ProjectText::tr("the path “%1” contains a NUL character").arg(location));
        *out = loadedPath(text, base);
        return Status::success();
    }

    Status integer(const QJsonObject &o, const char *key, const QString &location, int lo, int hi, int *out) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return Status::success();
        if (!v.isDouble())
            return wrongType(location, ProjectText::tr("a whole number"));
        const double d = v.toDouble();
        if (!std::isfinite(d) || d != std::floor(d) || d < lo || d > hi)
            return fail(ProjectText::tr("“%1” is %2; it should be a whole number from %3 to %4")
                            .arg(location, QString::number(d, 'g', 15)).arg(lo).arg(hi));
        *out = int(d);
        return Status::success();
    }

private:
    std::filesystem::path m_file;
};

#define IB_TRY(expr)                  \
    do {                              \
        Status ibStatus_ = (expr);    \
        if (!ibStatus_.ok())          \
            return ibStatus_;         \
    } while (false)

} // namespace

void Project::setTrainingSettings(const TrainingSettings &settings) { training = settings.toJson(); }

std::optional<TrainingSettings> Project::trainingSettings(std::string *error) const
{
    if (training.isEmpty()) {
        if (error)
            *error = toStd(ProjectText::tr("no training settings were saved"));
        return std::nullopt;
    }
    return TrainingSettings::fromJson(training, error);
}

namespace {

// Sheets saved before a cut's drawings kept their files' numbers on the
// sheet named them 1..n by position. Where such a sheet names a drawing
// the cut lacks (key drawings 0001, 0003, 0005 saved as 1, 2, 3), every
// cell is read as that position, marks kept. A sheet whose every drawing
// the cut has is left as it is.
void renumberPositionalSheet(Timesheet &sheet, const std::filesystem::path &cutFolder)
{
    auto files = listCutFolder(cutFolder);
    if (!files.ok())
        return; // the cut's own loading reports it
    const DrawingIds ids(*files);
    bool lacking = false;
    for (const Column &column : sheet.columns)
        for (const Cell &cell : column.cells) {
            if (cell.isEmpty())
                continue;
            const int position = drawingIndexForId(cell.drawing);
            if (cell.isGenerated() || position < 0 || position >= ids.count())
                return; // not a sheet of positions
            lacking = lacking || ids.indexFor(cell.drawing) < 0;
        }
    if (!lacking)
        return;
    for (Column &column : sheet.columns)
        for (Cell &cell : column.cells)
            if (!cell.isEmpty())
                cell.drawing = ids.idFor(drawingIndexForId(cell.drawing));
}

} // namespace

OpeningTiming openingTiming(const Project *project, const std::filesystem::path &cutFolder)
{
    OpeningTiming timing;
    std::filesystem::path xdts;
    if (project && !project->timesheetFile.empty())
        xdts = project->timesheetFile;
    else if (!(project && project->timesheet))
        xdts = findTimesheet(cutFolder);
    if (!xdts.empty()) {
        auto sheet = readXdts(xdts);
        if (sheet.ok()) {
            timing.sheet = std::move(*sheet);
            timing.xdts = xdts;
            return timing;
        }
        timing.notes.push_back(sheet.status().message);
    }
    if (project && project->timesheet) {
        timing.sheet = *project->timesheet;
        renumberPositionalSheet(*timing.sheet, cutFolder);
    }
    return timing;
}

std::filesystem::path projectBackupPath(const std::filesystem::path &projectFile)
{
    std::filesystem::path backup = projectFile;
    backup += ".bak";
    return backup;
}

Result<QByteArray> projectToJson(const Project &project, const std::filesystem::path &projectFile)
{
    const std::filesystem::path base = projectFolder(projectFile);
    QJsonObject root;
    root[QStringLiteral("format")] = kFormatName;
    root[QStringLiteral("formatVersion")] = Project::kFormatVersion;
    root[QStringLiteral("cutFolder")] = storedPath(project.cutFolder, base);

    QJsonObject timing;
    if (!project.timesheetFile.empty())
        timing[QStringLiteral("file")] = storedPath(project.timesheetFile, base);
    if (project.timesheet) {
        auto sheet = timesheetToXdtsJson(*project.timesheet);
        if (!sheet.ok())
            return Status::usage(toStd(ProjectText::tr("Cannot save the project %1: its timesheet is invalid: %2")
                                           .arg(displayPath(projectFile), QString::fromStdString(sheet.status().message))));
        timing[QStringLiteral("fps")] = project.timesheet->fps;
        timing[QStringLiteral("sheet")] = *sheet;
    }
    root[QStringLiteral("timing")] = timing;
    if (!project.training.isEmpty())
        root[QStringLiteral("training")] = project.training;
    root[QStringLiteral("checkpoint")] = storedPath(project.checkpoint, base);
    if (project.generatedFactor != 2 && project.generatedFactor != 4)
        return Status::usage(toStd(ProjectText::tr("Cannot save the project %1: the factor must be 2 or 4, not %2")
                                       .arg(displayPath(projectFile)).arg(project.generatedFactor)));
    QJsonObject generated;
    generated[QStringLiteral("folder")] = storedPath(project.generatedFolder, base);
    generated[QStringLiteral("factor")] = project.generatedFactor;
    root[QStringLiteral("generated")] = generated;
    root[QStringLiteral("view")] = project.view;
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<Project> parseProject(const QByteArray &bytes, const std::filesystem::path &projectFile)
{
    const Reader r(projectFile);
    if (bytes.size() > kMaxProjectBytes)
        return r.fail(ProjectText::tr("it is larger than %1 MB").arg(kMaxProjectBytes / (1024 * 1024)));
    if (bytes.trimmed().isEmpty())
        return r.fail(ProjectText::tr("the file is empty"));
    QJsonParseError error;
    const QJsonDocument document = parseUserJson(bytes, &error);
    if (error.error != QJsonParseError::NoError)
        return r.fail(ProjectText::tr("the file is damaged or truncated (%1 at byte %2)").arg(error.errorString()).arg(error.offset));
    if (!document.isObject() || document.object().value(QStringLiteral("format")).toString() != kFormatName)
        return r.fail(ProjectText::tr("it is not an Inbetween Studio project"));
    const QJsonObject root = document.object();

    int version = 0;
    if (!root.contains(QStringLiteral("formatVersion")))
        return r.fail(ProjectText::tr("it does not say its format version"));
    IB_TRY(r.integer(root, "formatVersion", QStringLiteral("formatVersion"), 1, 1000000, &version));
    if (version > Project::kFormatVersion)
        return r.fail(ProjectText::tr("it was saved by a newer Inbetween Studio (format %1; this version reads up to %2)")
                          .arg(version).arg(Project::kFormatVersion));

    const std::filesystem::path base = projectFolder(projectFile);
    Project project;
    IB_TRY(r.path(root, "cutFolder", QStringLiteral("cutFolder"), base, &project.cutFolder));

    QJsonObject timing;
    IB_TRY(r.object(root, "timing", QStringLiteral("timing"), &timing));
    IB_TRY(r.path(timing, "file", QStringLiteral("timing.file"), base, &project.timesheetFile));
    if (timing.contains(QStringLiteral("sheet"))) {
        QJsonObject sheetJson;
        IB_TRY(r.object(timing, "sheet", QStringLiteral("timing.sheet"), &sheetJson));
        auto sheet = timesheetFromXdtsJson(sheetJson, projectFile, "timing.sheet");
        if (!sheet.ok())
            return sheet.status();
        int fps = 24;
        IB_TRY(r.integer(timing, "fps", QStringLiteral("timing.fps"), 1, kMaxFps, &fps));
        sheet->fps = fps;
        project.timesheet = std::move(*sheet);
    }

    IB_TRY(r.object(root, "training", QStringLiteral("training"), &project.training));
    if (!project.training.isEmpty()) {
        std::string why;
        if (!TrainingSettings::fromJson(project.training, &why))
            return r.fail(ProjectText::tr("its training settings are invalid (%1)").arg(QString::fromStdString(why)));
    }
    IB_TRY(r.path(root, "checkpoint", QStringLiteral("checkpoint"), base, &project.checkpoint));

    QJsonObject generated;
    IB_TRY(r.object(root, "generated", QStringLiteral("generated"), &generated));
    IB_TRY(r.path(generated, "folder", QStringLiteral("generated.folder"), base, &project.generatedFolder));
    IB_TRY(r.integer(generated, "factor", QStringLiteral("generated.factor"), 2, 4, &project.generatedFactor));
    if (project.generatedFactor == 3)
        return r.fail(ProjectText::tr("“generated.factor” is 3; it should be 2 or 4"));

    IB_TRY(r.object(root, "view", QStringLiteral("view"), &project.view));
    return project;
}

Result<Project> loadProject(const std::filesystem::path &projectFile)
{
    std::error_code ec;
    const auto size = std::filesystem::file_size(projectFile, ec);
    if (!ec && size > std::uintmax_t(kMaxProjectBytes))
        return Reader(projectFile).fail(ProjectText::tr("it is larger than %1 MB").arg(kMaxProjectBytes / (1024 * 1024)));
    auto bytes = readFileBytes(projectFile);
    if (!bytes.ok())
        return bytes.status();
    return parseProject(QByteArray(reinterpret_cast<const char *>(bytes->data()), qsizetype(bytes->size())), projectFile);
}

Result<LoadedProject> loadWithFallback(const std::filesystem::path &projectFile)
{
    auto main = loadProject(projectFile);
    if (main.ok())
        return LoadedProject{std::move(*main), false, {}};
    const std::filesystem::path backup = projectBackupPath(projectFile);
    std::error_code ec;
    if (!std::filesystem::exists(backup, ec))
        return main.status();
    // The backup sits beside the main file, so its relative paths resolve
    // the same way.
    auto fallback = loadProject(backup);
    if (!fallback.ok())
        return Status::badInput(main.status().message + " "
                                + toStd(ProjectText::tr("The backup could not be opened either: %1")
                                            .arg(QString::fromStdString(fallback.status().message))));
    LoadedProject loaded{std::move(*fallback), true, {}};
    loaded.notice = main.status().message + " "
        + toStd(ProjectText::tr("Opened the backup %1 instead, as it was before the last save. "
                                "Saving will replace the damaged file.")
                    .arg(displayPath(backup)));
    return loaded;
}

Status saveProject(const Project &project, const std::filesystem::path &projectFile)
{
    auto bytes = projectToJson(project, projectFile);
    if (!bytes.ok())
        return bytes.status();
    std::error_code ec;
    if (std::filesystem::exists(projectFile, ec)) {
        // Back up the current file only if it still loads: a damaged main
        // file must never replace the last good backup.
        auto current = readFileBytes(projectFile);
        if (current.ok()) {
            const QByteArray old(reinterpret_cast<const char *>(current->data()), qsizetype(current->size()));
            if (parseProject(old, projectFile).ok()) {
                Status backedUp = writeFileAtomic(projectBackupPath(projectFile), *current);
                if (!backedUp.ok())
                    return Status::failure(toStd(ProjectText::tr("The project %1 was not saved, because its backup could not be written: %2")
                                                     .arg(displayPath(projectFile), QString::fromStdString(backedUp.message))));
            }
        }
    }
    return writeFileAtomic(projectFile, bytes->toStdString());
}

} // namespace ib
