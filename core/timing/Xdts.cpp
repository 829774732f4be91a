#include "timing/Xdts.h"
#include "io/AtomicFile.h"
#include "io/Cut.h"
#include "io/JsonText.h"
#include "util/Text.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace ib {

const char *const kXdtsHeaderLine = "exchangeDigitalTimeSheet Save Data";

namespace {
struct XdtsText {
    Q_DECLARE_TR_FUNCTIONS(Xdts)
};

constexpr int kXdtsVersion = 5;
constexpr qsizetype kMaxValueBytes = 256;

const QLatin1String kNullCell("SYMBOL_NULL_CELL");
const QLatin1String kHyphen("SYMBOL_HYPHEN");
const QLatin1String kTick1("SYMBOL_TICK_1");
const QLatin1String kTick2("SYMBOL_TICK_2");
const QLatin1String kSymbolPrefix("SYMBOL_");
const QLatin1String kOptionKeyframe("OPTION_KEYFRAME");
const QLatin1String kOptionReference("OPTION_REFERENCEFRAME");

// Keys of the extras object (see Timesheet::xdtsExtras).
const QLatin1String kExtraDocument("document");
const QLatin1String kExtraTimeTable("timeTable");
const QLatin1String kExtraFields("fields");
const QLatin1String kExtraHeaders("headers");
const QLatin1String kExtraOtherTables("otherTimeTables");

QString numberText(double d)
{
    return QString::number(d, 'g', 15); // 15 digits: whole numbers print in full, 1e300 stays short
}

// Walks the JSON with a path for messages ("timeTables[0].duration") and
// turns every surprise into a message naming the file.
class Reader {
public:
    Reader(const std::filesystem::path &path, const std::string &where)
        : m_path(path), m_where(QString::fromStdString(where)) {}

    Status fail(const QString &location, const QString &problem) const
    {
        return failWhole(place(location) + QLatin1Char(' ') + problem);
    }
    Status failWhole(const QString &problem) const
    {
        // A sheet embedded in another file (a project) is named by that file.
        const QString message = m_where.isEmpty() ? XdtsText::tr("Cannot read the timesheet %1: %2.")
                                                  : XdtsText::tr("Cannot read the timesheet in %1: %2.");
        return Status::badInput(toStd(message.arg(displayPath(m_path), problem)));
    }

    QString place(const QString &location) const
    {
        return m_where.isEmpty() ? location : m_where + QLatin1Char('.') + location;
    }

    // A whole number in [lo, hi].
    Status integer(const QJsonValue &v, const QString &location, long long lo, long long hi, long long *out) const
    {
        if (!v.isDouble())
            return fail(location, XdtsText::tr("should be a whole number"));
        const double d = v.toDouble();
        if (!std::isfinite(d) || d != std::floor(d))
            return fail(location, XdtsText::tr("is %1, not a whole number").arg(numberText(d)));
        if (d < double(lo) || d > double(hi))
            return fail(location, XdtsText::tr("is %1, outside the supported range %2 to %3").arg(numberText(d)).arg(lo).arg(hi));
        *out = (long long)d;
        return Status::success();
    }

    Status array(const QJsonValue &v, const QString &location, QJsonArray *out) const
    {
        if (!v.isArray())
            return fail(location, XdtsText::tr("should be a list"));
        *out = v.toArray();
        return Status::success();
    }

    Status object(const QJsonValue &v, const QString &location, QJsonObject *out) const
    {
        if (!v.isObject())
            return fail(location, XdtsText::tr("should be an object"));
        *out = v.toObject();
        return Status::success();
    }

    Status text(const QJsonValue &v, const QString &location, QString *out) const
    {
        if (!v.isString())
            return fail(location, XdtsText::tr("should be text"));
        *out = v.toString();
        if (out->toUtf8().size() > kMaxValueBytes)
            return fail(location, XdtsText::tr("is longer than %1 characters").arg(kMaxValueBytes));
        return Status::success();
    }

private:
    std::filesystem::path m_path;
    QString m_where;
};

#define IB_TRY(expr)                  \
    do {                              \
        Status ibStatus_ = (expr);    \
        if (!ibStatus_.ok())          \
            return ibStatus_;         \
    } while (false)

QString at(const QString &base, qsizetype index) { return base + QLatin1Char('[') + QString::number(index) + QLatin1Char(']'); }
QString dot(const QString &base, const char *key) { return base + QLatin1Char('.') + QLatin1String(key); }

// One entry of a cell track, as read.
struct Entry {
    long long frame = 0;
    QStringList values;
    QStringList options;
};

Status readCellField(const Reader &r, const QJsonObject &field, const QString &location,
                     std::vector<std::vector<Entry>> *tracks, long long *maxTrack)
{
    if (!field.contains(QStringLiteral("tracks")))
        return Status::success();
    QJsonArray trackArray;
    IB_TRY(r.array(field.value(QStringLiteral("tracks")), dot(location, "tracks"), &trackArray));
    for (qsizetype t = 0; t < trackArray.size(); ++t) {
        const QString trackLocation = at(dot(location, "tracks"), t);
        QJsonObject track;
        IB_TRY(r.object(trackArray[t], trackLocation, &track));
        long long trackNo = 0;
        IB_TRY(r.integer(track.value(QStringLiteral("trackNo")), dot(trackLocation, "trackNo"), 0, kMaxTimesheetColumns - 1, &trackNo));
        *maxTrack = std::max(*maxTrack, trackNo);
        if (size_t(trackNo) >= tracks->size())
            tracks->resize(size_t(trackNo) + 1);
        if (!track.contains(QStringLiteral("frames")))
            continue;
        QJsonArray frames;
        IB_TRY(r.array(track.value(QStringLiteral("frames")), dot(trackLocation, "frames"), &frames));
        for (qsizetype f = 0; f < frames.size(); ++f) {
            const QString frameLocation = at(dot(trackLocation, "frames"), f);
            QJsonObject frame;
            IB_TRY(r.object(frames[f], frameLocation, &frame));
            Entry entry;
            IB_TRY(r.integer(frame.value(QStringLiteral("frame")), dot(frameLocation, "frame"), -kMaxTimesheetFrames,
                             kMaxTimesheetFrames, &entry.frame));
            QJsonArray data;
            IB_TRY(r.array(frame.value(QStringLiteral("data")), dot(frameLocation, "data"), &data));
            for (qsizetype d = 0; d < data.size(); ++d) {
                const QString dataLocation = at(dot(frameLocation, "data"), d);
                QJsonObject item;
                IB_TRY(r.object(data[d], dataLocation, &item));
                if (item.contains(QStringLiteral("id"))) {
                    long long id = 0;
                    IB_TRY(r.integer(item.value(QStringLiteral("id")), dot(dataLocation, "id"), 0, 1000000, &id));
                    if (id != 0)
                        continue; // not cell data; nothing else is defined
                }
                QJsonArray values;
                IB_TRY(r.array(item.value(QStringLiteral("values")), dot(dataLocation, "values"), &values));
                for (qsizetype v = 0; v < values.size(); ++v) {
                    QString value;
                    IB_TRY(r.text(values[v], at(dot(dataLocation, "values"), v), &value));
                    entry.values.append(value);
                }
                if (values.isEmpty())
                    entry.values.append(kNullCell); // as OpenToonz reads it
                if (item.contains(QStringLiteral("options"))) {
                    QJsonArray options;
                    IB_TRY(r.array(item.value(QStringLiteral("options")), dot(dataLocation, "options"), &options));
                    for (qsizetype o = 0; o < options.size(); ++o) {
                        QString option;
                        IB_TRY(r.text(options[o], at(dot(dataLocation, "options"), o), &option));
                        entry.options.append(option);
                    }
                }
            }
            (*tracks)[size_t(trackNo)].push_back(std::move(entry));
        }
    }
    return Status::success();
}

// Each entry holds until the next; marks and options belong to their frame.
std::vector<Cell> cellsOfTrack(std::vector<Entry> entries, int duration)
{
    std::stable_sort(entries.begin(), entries.end(), [](const Entry &a, const Entry &b) { return a.frame < b.frame; });
    std::vector<Cell> cells(static_cast<size_t>(duration));
    Cell current;
    size_t next = 0;
    auto apply = [](Cell &cell, const Entry &entry, bool marks) {
        for (const QString &value : entry.values) {
            if (value == kNullCell || value.isEmpty()) {
                cell.drawing.clear();
            } else if (value == kTick1) {
                if (marks)
                    cell.mark = CellMark::Tick1;
            } else if (value == kTick2) {
                if (marks)
                    cell.mark = CellMark::Tick2;
            } else if (value.startsWith(kSymbolPrefix)) {
                // SYMBOL_HYPHEN and symbols of later versions: the cell continues.
            } else {
                cell.drawing = value.toStdString();
            }
        }
        if (marks) {
            for (const QString &option : entry.options) {
                if (option == kOptionKeyframe)
                    cell.keyframe = true;
                else if (option == kOptionReference)
                    cell.referenceFrame = true;
            }
        }
    };
    // Negative frames (CLIP STUDIO) only set the initial cell.
    while (next < entries.size() && entries[next].frame < 0)
        apply(current, entries[next++], false);
    for (int f = 0; f < duration; ++f) {
        Cell cell = current.held();
        while (next < entries.size() && entries[next].frame == f)
            apply(cell, entries[next++], true);
        cells[size_t(f)] = cell;
        current = cell;
    }
    return cells;
}

QJsonObject without(QJsonObject o, std::initializer_list<const char *> keys)
{
    for (const char *key : keys)
        o.remove(QLatin1String(key));
    return o;
}

} // namespace

Result<Timesheet> timesheetFromXdtsJson(const QJsonObject &root, const std::filesystem::path &path, const std::string &where)
{
    const Reader r(path, where);
    if (root.contains(QStringLiteral("version"))) {
        long long version = 0;
        IB_TRY(r.integer(root.value(QStringLiteral("version")), QStringLiteral("version"), 0, 1000000, &version));
        if (version > kXdtsVersion)
            return r.failWhole(XdtsText::tr("it was written in XDTS version %1, and this program reads versions up to %2")
                                   .arg(version).arg(kXdtsVersion));
    }
    QJsonArray tables;
    IB_TRY(r.array(root.value(QStringLiteral("timeTables")), QStringLiteral("timeTables"), &tables));
    if (tables.isEmpty())
        return r.failWhole(XdtsText::tr("it holds no time table"));
    const QString tableLocation = QStringLiteral("timeTables[0]");
    QJsonObject table;
    IB_TRY(r.object(tables[0], tableLocation, &table));

    Timesheet sheet;
    long long duration = 0;
    const QJsonValue durationValue = table.value(QStringLiteral("duration"));
    if (durationValue.isDouble() && durationValue.toDouble() < 0)
        return r.fail(dot(tableLocation, "duration"), XdtsText::tr("is %1; a duration cannot be negative").arg(numberText(durationValue.toDouble())));
    if (durationValue.isDouble() && durationValue.toDouble() > kMaxTimesheetFrames)
        return r.fail(dot(tableLocation, "duration"), XdtsText::tr("is %1 frames, more than the %2 frames supported")
                                                          .arg(numberText(durationValue.toDouble())).arg(kMaxTimesheetFrames));
    IB_TRY(r.integer(durationValue, dot(tableLocation, "duration"), 0, kMaxTimesheetFrames, &duration));
    sheet.duration = int(duration);
    if (table.contains(QStringLiteral("name"))) {
        QString name;
        IB_TRY(r.text(table.value(QStringLiteral("name")), dot(tableLocation, "name"), &name));
        sheet.name = name.toStdString();
    }

    // Column names, and the headers of other fields, kept as they are.
    QStringList names;
    QJsonArray otherHeaders;
    if (table.contains(QStringLiteral("timeTableHeaders"))) {
        const QString headersLocation = dot(tableLocation, "timeTableHeaders");
        QJsonArray headers;
        IB_TRY(r.array(table.value(QStringLiteral("timeTableHeaders")), headersLocation, &headers));
        for (qsizetype h = 0; h < headers.size(); ++h) {
            const QString location = at(headersLocation, h);
            QJsonObject header;
            IB_TRY(r.object(headers[h], location, &header));
            long long fieldId = 0;
            IB_TRY(r.integer(header.value(QStringLiteral("fieldId")), dot(location, "fieldId"), 0, 1000000, &fieldId));
            if (fieldId != 0) {
                otherHeaders.append(header);
                continue;
            }
            QJsonArray nameArray;
            IB_TRY(r.array(header.value(QStringLiteral("names")), dot(location, "names"), &nameArray));
            if (nameArray.size() > kMaxTimesheetColumns)
                return r.fail(dot(location, "names"), XdtsText::tr("lists %1 columns; at most %2 are supported").arg(nameArray.size()).arg(kMaxTimesheetColumns));
            names.clear();
            for (qsizetype n = 0; n < nameArray.size(); ++n) {
                QString name;
                IB_TRY(r.text(nameArray[n], at(dot(location, "names"), n), &name));
                names.append(name);
            }
        }
    }

    std::vector<std::vector<Entry>> tracks;
    long long maxTrack = -1;
    QJsonArray otherFields;
    if (table.contains(QStringLiteral("fields"))) {
        const QString fieldsLocation = dot(tableLocation, "fields");
        QJsonArray fields;
        IB_TRY(r.array(table.value(QStringLiteral("fields")), fieldsLocation, &fields));
        for (qsizetype i = 0; i < fields.size(); ++i) {
            const QString location = at(fieldsLocation, i);
            QJsonObject field;
            IB_TRY(r.object(fields[i], location, &field));
            long long fieldId = 0;
            IB_TRY(r.integer(field.value(QStringLiteral("fieldId")), dot(location, "fieldId"), 0, 1000000, &fieldId));
            if (fieldId != 0) {
                otherFields.append(field); // dialogue (3), camera (5), ...
                continue;
            }
            IB_TRY(readCellField(r, field, location, &tracks, &maxTrack));
        }
    }

    const long long columnCount = std::max<long long>(names.size(), maxTrack + 1);
    if (columnCount * duration > kMaxTimesheetCells)
        return r.failWhole(XdtsText::tr("it has %1 columns of %2 frames, more than the %3 cells supported")
                               .arg(columnCount).arg(duration).arg(kMaxTimesheetCells));
    tracks.resize(size_t(columnCount));
    for (long long c = 0; c < columnCount; ++c) {
        Column column;
        column.name = c < names.size() ? names[qsizetype(c)].toStdString() : columnName(int(c));
        column.cells = cellsOfTrack(std::move(tracks[size_t(c)]), sheet.duration);
        sheet.columns.push_back(std::move(column));
    }

    QJsonObject extras;
    const QJsonObject document = without(root, {"timeTables", "version"});
    if (!document.isEmpty())
        extras[kExtraDocument] = document;
    const QJsonObject tableRest = without(table, {"name", "duration", "fields", "timeTableHeaders"});
    if (!tableRest.isEmpty())
        extras[kExtraTimeTable] = tableRest;
    if (!otherFields.isEmpty())
        extras[kExtraFields] = otherFields;
    if (!otherHeaders.isEmpty())
        extras[kExtraHeaders] = otherHeaders;
    if (tables.size() > 1) {
        QJsonArray others = tables;
        others.removeFirst();
        extras[kExtraOtherTables] = others;
    }
    sheet.xdtsExtras = extras;
    return sheet;
}

Result<Timesheet> parseXdts(const QByteArray &input, const std::filesystem::path &path)
{
    const Reader r(path, {});
    if (input.size() > kMaxXdtsFileBytes)
        return r.failWhole(XdtsText::tr("it is larger than %1 MB").arg(kMaxXdtsFileBytes / (1024 * 1024)));
    if (input.isEmpty())
        return r.failWhole(XdtsText::tr("the file is empty"));
    QByteArray bytes = input;
    if (bytes.startsWith("\xEF\xBB\xBF"))
        bytes.remove(0, 3); // a byte order mark from a Windows editor
    const qsizetype newline = bytes.indexOf('\n');
    QByteArray firstLine = newline < 0 ? bytes : bytes.left(newline);
    if (firstLine.endsWith('\r'))
        firstLine.chop(1);
    if (firstLine != kXdtsHeaderLine)
        return r.failWhole(XdtsText::tr("it is not an XDTS timesheet: its first line should be “%1”").arg(QLatin1String(kXdtsHeaderLine)));
    if (newline < 0)
        return r.failWhole(XdtsText::tr("the file ends after its first line"));
    const QByteArray json = bytes.mid(newline + 1);
    QJsonParseError error;
    const QJsonDocument document = parseUserJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        return r.failWhole(XdtsText::tr("the data is damaged or truncated (%1 at byte %2)")
                               .arg(error.errorString()).arg(error.offset + newline + 1));
    if (!document.isObject())
        return r.failWhole(XdtsText::tr("the data after the first line is not a JSON object"));
    return timesheetFromXdtsJson(document.object(), path);
}

std::filesystem::path findTimesheet(const std::filesystem::path &folder)
{
    std::vector<std::string> names;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::string extension = it->path().extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        std::error_code typeError;
        // Hidden files are left out, as the window's file listing leaves them out.
        if (extension == ".xdts" && name.front() != '.' && it->is_regular_file(typeError))
            names.push_back(name);
    }
    if (names.empty())
        return {};
    return folder / *std::min_element(names.begin(), names.end(), naturalLess);
}

Result<Timesheet> readXdts(const std::filesystem::path &path)
{
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > std::uintmax_t(kMaxXdtsFileBytes))
        return Status::badInput(toStd(XdtsText::tr("Cannot read the timesheet %1: it is larger than %2 MB.")
                                          .arg(displayPath(path)).arg(kMaxXdtsFileBytes / (1024 * 1024))));
    auto bytes = readFileBytes(path);
    if (!bytes.ok())
        return bytes.status();
    return parseXdts(QByteArray(reinterpret_cast<const char *>(bytes->data()), qsizetype(bytes->size())), path);
}

Result<QJsonObject> timesheetToXdtsJson(const Timesheet &sheet)
{
    Status valid = sheet.validate();
    if (!valid.ok())
        return valid;
    bool hasOptions = false;
    QJsonArray tracks;
    QJsonArray names;
    for (size_t c = 0; c < sheet.columns.size(); ++c) {
        const Column &column = sheet.columns[c];
        names.append(QString::fromStdString(column.name));
        bool hasDrawing = false;
        for (const Cell &cell : column.cells) {
            if (cell.isEmpty())
                continue;
            hasDrawing = true;
            const QString id = QString::fromStdString(cell.drawing);
            if (id.startsWith(kSymbolPrefix))
                return Status::badInput(toStd(XdtsText::tr("Column %1 names a drawing “%2”, which XDTS would read as a symbol")
                                                  .arg(QString::fromStdString(column.name), id)));
        }
        QJsonArray frames;
        auto add = [&](int frame, const QJsonArray &values, const Cell *options) {
            QJsonObject item;
            item[QStringLiteral("id")] = 0;
            item[QStringLiteral("values")] = values;
            if (options && (options->keyframe || options->referenceFrame)) {
                QJsonArray list;
                if (options->keyframe)
                    list.append(kOptionKeyframe);
                if (options->referenceFrame)
                    list.append(kOptionReference);
                item[QStringLiteral("options")] = list;
                hasOptions = true;
            }
            QJsonObject entry;
            entry[QStringLiteral("frame")] = frame;
            entry[QStringLiteral("data")] = QJsonArray{item};
            frames.append(entry);
        };
        for (int f = 0; f < sheet.duration; ++f) {
            const Cell &cell = column.cells[size_t(f)];
            QJsonArray values;
            // A column starting empty says so, as OpenToonz writes it.
            const bool changed = f == 0 ? (!cell.isEmpty() || hasDrawing) : column.changesAt(f);
            if (changed)
                values.append(cell.isEmpty() ? QString(kNullCell) : QString::fromStdString(cell.drawing));
            if (cell.mark == CellMark::Tick1)
                values.append(kTick1);
            else if (cell.mark == CellMark::Tick2)
                values.append(kTick2);
            if (values.isEmpty() && (cell.keyframe || cell.referenceFrame)) // restate the drawing to carry the option
                values.append(cell.isEmpty() ? QString(kNullCell) : QString::fromStdString(cell.drawing));
            if (!values.isEmpty())
                add(f, values, &cell);
        }
        // The end of the last drawing, as OpenToonz writes it.
        if (sheet.duration > 0 && !column.cells.back().isEmpty())
            add(sheet.duration, QJsonArray{QString(kNullCell)}, nullptr);
        if (!frames.isEmpty()) {
            QJsonObject track;
            track[QStringLiteral("trackNo")] = int(c);
            track[QStringLiteral("frames")] = frames;
            tracks.append(track);
        }
    }

    const QJsonObject &extras = sheet.xdtsExtras;
    QJsonArray fields;
    QJsonObject cellField;
    cellField[QStringLiteral("fieldId")] = 0;
    cellField[QStringLiteral("tracks")] = tracks;
    fields.append(cellField);
    for (const QJsonValue &field : extras.value(kExtraFields).toArray())
        fields.append(field);
    QJsonArray headers;
    QJsonObject cellHeader;
    cellHeader[QStringLiteral("fieldId")] = 0;
    cellHeader[QStringLiteral("names")] = names;
    headers.append(cellHeader);
    for (const QJsonValue &header : extras.value(kExtraHeaders).toArray())
        headers.append(header);

    QJsonObject table = extras.value(kExtraTimeTable).toObject();
    table[QStringLiteral("name")] = QString::fromStdString(sheet.name);
    table[QStringLiteral("duration")] = sheet.duration;
    table[QStringLiteral("fields")] = fields;
    table[QStringLiteral("timeTableHeaders")] = headers;
    QJsonArray tables{table};
    for (const QJsonValue &other : extras.value(kExtraOtherTables).toArray())
        tables.append(other);

    QJsonObject root = extras.value(kExtraDocument).toObject();
    root[QStringLiteral("timeTables")] = tables;
    root[QStringLiteral("version")] = kXdtsVersion;
    if (hasOptions && !root.contains(QStringLiteral("subversion")))
        root[QStringLiteral("subversion")] = QStringLiteral("p1"); // the options extension
    return root;
}

Result<QByteArray> xdtsBytes(const Timesheet &sheet)
{
    auto json = timesheetToXdtsJson(sheet);
    if (!json.ok())
        return json.status();
    QByteArray bytes(kXdtsHeaderLine);
    bytes += '\n';
    bytes += QJsonDocument(*json).toJson(QJsonDocument::Compact);
    bytes += '\n';
    return bytes;
}

Status writeXdts(const std::filesystem::path &path, const Timesheet &sheet)
{
    auto bytes = xdtsBytes(sheet);
    if (!bytes.ok())
        return Status::badInput(toStd(XdtsText::tr("Cannot write the timesheet %1: %2.")
                                          .arg(displayPath(path), QString::fromStdString(bytes.status().message))));
    return writeFileAtomic(path, bytes->toStdString());
}

} // namespace ib
