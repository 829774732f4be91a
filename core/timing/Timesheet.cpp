#include "timing/Timesheet.h"

#include "util/Text.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace ib {

namespace {
struct TimesheetText {
    Q_DECLARE_TR_FUNCTIONS(Timesheet)
};

constexpr int kMaxFps = 1000;
constexpr size_t kMaxDrawingIdBytes = 256;

bool isDigits(std::string_view s)
{
    return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return c >= '0' && c <= '9'; });
}

// The pair a column changes between at frame g, for insertion: two drawn
// (not generated) drawings, different, with no empty cel between.
bool changesBetweenDrawings(const Column &column, int g)
{
    if (g <= 0 || g >= int(column.cells.size()))
        return false;
    const Cell &a = column.cells[size_t(g - 1)];
    const Cell &b = column.cells[size_t(g)];
    return !a.isEmpty() && !b.isEmpty() && !a.isGenerated() && !b.isGenerated() && a.drawing != b.drawing;
}

// Hands out letter groups per (from, to) so that one name never means two
// different images: the first drawing that `from` leads to gets a/b/c, the
// next d/e/f, ... Groups whose names a drawn drawing of the column already
// uses are skipped.
class Namer {
public:
    explicit Namer(const Column &column)
    {
        for (const Cell &c : column.cells)
            if (!c.isEmpty())
                m_taken.insert(c.drawing);
    }

    int group(const std::string &from, const std::string &to)
    {
        auto &targets = m_groups[from];
        for (const auto &[target, g] : targets)
            if (target == to)
                return g;
        int g = targets.empty() ? 0 : targets.back().second + 1;
        while (collides(from, to, g))
            ++g;
        targets.emplace_back(to, g);
        return g;
    }

private:
    bool collides(const std::string &from, const std::string &to, int g) const
    {
        for (double f : {0.25, 0.5, 0.75})
            if (m_taken.count(generatedDrawingName(from, f, g, to)))
                return true;
        return false;
    }

    std::set<std::string> m_taken;
    std::map<std::string, std::vector<std::pair<std::string, int>>> m_groups;
};

Cell generatedCell(Namer &namer, const std::string &from, const std::string &to, double fraction)
{
    Cell c;
    c.drawing = generatedDrawingName(from, fraction, namer.group(from, to), to);
    c.from = from;
    c.to = to;
    c.fraction = fraction;
    return c;
}

struct Plan {
    Timesheet sheet;
    std::vector<InbetweenPair> pairs;
};

// Collects the distinct generated (column, from, to) of a result, in column
// then frame order, with the fractions each needs.
std::vector<InbetweenPair> collectPairs(const Timesheet &result)
{
    std::vector<InbetweenPair> pairs;
    for (size_t c = 0; c < result.columns.size(); ++c) {
        const size_t firstOfColumn = pairs.size();
        for (const Cell &cell : result.columns[c].cells) {
            if (!cell.isGenerated())
                continue;
            auto it = std::find_if(pairs.begin() + long(firstOfColumn), pairs.end(),
                                   [&](const InbetweenPair &p) { return p.from == cell.from && p.to == cell.to; });
            if (it == pairs.end()) {
                pairs.push_back({int(c), cell.from, cell.to, {}, {}});
                it = pairs.end() - 1;
            }
            if (std::find(it->fractions.begin(), it->fractions.end(), cell.fraction) == it->fractions.end()) {
                // Keep fractions ascending with their names alongside.
                const auto pos = std::upper_bound(it->fractions.begin(), it->fractions.end(), cell.fraction);
                const long index = pos - it->fractions.begin();
                it->fractions.insert(pos, cell.fraction);
                it->names.insert(it->names.begin() + index, cell.drawing);
            }
        }
    }
    return pairs;
}

// Moves the frame numbers of the kept XDTS fields (dialogue, camera) to
// where those frames went in the result. Entries past the end move with the
// end; negative ones (initial values) stay.
QJsonObject remapExtraFrames(const QJsonObject &extras, const std::vector<int> &newFrameOf, int oldDuration, int newDuration)
{
    const QString fieldsKey = QStringLiteral("fields");
    if (!extras.value(fieldsKey).isArray())
        return extras;
    auto mapFrame = [&](double f) -> double {
        if (f < 0)
            return f;
        if (f >= oldDuration)
            return f + (newDuration - oldDuration);
        return newFrameOf[size_t(f)];
    };
    QJsonArray fields = extras.value(fieldsKey).toArray();
    for (qsizetype i = 0; i < fields.size(); ++i) {
        QJsonObject field = fields[i].toObject();
        QJsonArray tracks = field.value(QStringLiteral("tracks")).toArray();
        for (qsizetype j = 0; j < tracks.size(); ++j) {
            QJsonObject track = tracks[j].toObject();
            QJsonArray frames = track.value(QStringLiteral("frames")).toArray();
            for (qsizetype k = 0; k < frames.size(); ++k) {
                QJsonObject entry = frames[k].toObject();
                const QJsonValue frame = entry.value(QStringLiteral("frame"));
                if (frame.isDouble() && std::isfinite(frame.toDouble()))
                    entry[QStringLiteral("frame")] = mapFrame(std::floor(frame.toDouble()));
                frames[k] = entry;
            }
            if (!frames.isEmpty())
                track[QStringLiteral("frames")] = frames;
            tracks[j] = track;
        }
        if (!tracks.isEmpty())
            field[QStringLiteral("tracks")] = tracks;
        fields[i] = field;
    }
    QJsonObject out = extras;
    out[fieldsKey] = fields;
    return out;
}

Result<Plan> planByInsertion(const Timesheet &sheet, int factor)
{
    const int n = sheet.duration;
    std::vector<char> boundary(size_t(std::max(n, 1)), 0); // boundary[g]: insert before frame g
    long long boundaries = 0;
    for (int g = 1; g < n; ++g) {
        for (const Column &column : sheet.columns) {
            if (changesBetweenDrawings(column, g)) {
                boundary[size_t(g)] = 1;
                ++boundaries;
                break;
            }
        }
    }
    const long long newDuration = n + (factor - 1) * boundaries;
    if (newDuration > kMaxTimesheetFrames)
        return Status::badInput(toStd(TimesheetText::tr("The result would be %1 frames long, more than the %2 frames a timesheet may have")
                                          .arg(newDuration).arg(kMaxTimesheetFrames)));
    if (newDuration * (long long)sheet.columns.size() > kMaxTimesheetCells)
        return Status::badInput(toStd(TimesheetText::tr("The result would have %1 cells, more than the %2 a timesheet may have")
                                          .arg(newDuration * (long long)sheet.columns.size()).arg(kMaxTimesheetCells)));

    Plan plan;
    Timesheet &out = plan.sheet;
    out.fps = sheet.fps;
    out.name = sheet.name;
    out.duration = int(newDuration);
    out.columns.resize(sheet.columns.size());
    std::vector<Namer> namers;
    for (size_t c = 0; c < sheet.columns.size(); ++c) {
        out.columns[c].name = sheet.columns[c].name;
        out.columns[c].cells.reserve(size_t(newDuration));
        namers.emplace_back(sheet.columns[c]);
    }
    std::vector<int> newFrameOf(size_t(n), 0);
    for (int f = 0; f < n; ++f) {
        newFrameOf[size_t(f)] = int(out.columns.empty() ? 0 : out.columns[0].cells.size());
        for (size_t c = 0; c < sheet.columns.size(); ++c)
            out.columns[c].cells.push_back(sheet.columns[c].cells[size_t(f)]);
        if (f + 1 >= n || !boundary[size_t(f + 1)])
            continue;
        for (int j = 1; j < factor; ++j) {
            const double fraction = double(j) / factor;
            for (size_t c = 0; c < sheet.columns.size(); ++c) {
                const Column &column = sheet.columns[c];
                const Cell &a = column.cells[size_t(f)];
                if (changesBetweenDrawings(column, f + 1))
                    out.columns[c].cells.push_back(generatedCell(namers[c], a.drawing, column.cells[size_t(f + 1)].drawing, fraction));
                else
                    out.columns[c].cells.push_back(a.held());
            }
        }
    }
    // A sheet without columns still has its frames counted for the extras.
    if (out.columns.empty()) {
        int next = 0;
        for (int f = 0; f < n; ++f) {
            newFrameOf[size_t(f)] = next;
            next += (f + 1 < n && boundary[size_t(f + 1)]) ? factor : 1;
        }
    }
    out.xdtsExtras = remapExtraFrames(sheet.xdtsExtras, newFrameOf, n, out.duration);
    plan.pairs = collectPairs(out);
    return plan;
}

// What a ○ at frame t of the column asks for; nothing where it would make
// nothing, with the reason in *why (a sheet row for the person, 1-based).
std::optional<MarkTarget> markTarget(const Column &column, int t, std::string *why)
{
    auto fail = [&](const QString &reason) -> std::optional<MarkTarget> {
        if (why)
            *why = toStd(reason);
        return std::nullopt;
    };
    const int n = int(column.cells.size());
    const QString where = TimesheetText::tr("Frame %1 of column %2").arg(sheetRowNumber(t)).arg(QString::fromStdString(column.name));
    if (t < 0 || t >= n)
        return fail(TimesheetText::tr("%1: outside the sheet").arg(where));
    const Cell &cell = column.cells[size_t(t)];
    if (cell.isEmpty())
        return fail(TimesheetText::tr("%1: an empty cel, there is no drawing to inbetween from").arg(where));
    if (cell.isGenerated())
        return fail(TimesheetText::tr("%1: already a generated inbetween").arg(where));
    const int a = column.exposureStart(t);
    const int b = column.exposureEnd(t);
    if (a == t)
        return fail(TimesheetText::tr("%1: drawing %2 starts here; mark a frame it is held on, where the inbetween is to be shown")
                        .arg(where, QString::fromStdString(cell.drawing)));
    if (b >= n || column.cells[size_t(b)].isEmpty() || column.cells[size_t(b)].isGenerated())
        return fail(TimesheetText::tr("%1: no other drawing follows drawing %2, so there is nothing to inbetween toward")
                        .arg(where, QString::fromStdString(cell.drawing)));
    MarkTarget target;
    target.from = cell.drawing;
    target.to = column.cells[size_t(b)].drawing;
    target.fraction = std::clamp(std::round(4.0 * (t - a) / (b - a)) / 4.0, 0.25, 0.75);
    return target;
}

Plan planByTicks(const Timesheet &sheet)
{
    Plan plan;
    plan.sheet = sheet;
    for (size_t c = 0; c < sheet.columns.size(); ++c) {
        const Column &column = sheet.columns[c];
        Column &outColumn = plan.sheet.columns[c];
        Namer namer(column);
        const int n = int(column.cells.size());
        for (int t = 0; t < n; ++t) {
            const Cell &cell = column.cells[size_t(t)];
            if (cell.mark != CellMark::Tick1)
                continue;
            const std::optional<MarkTarget> target = markTarget(column, t, nullptr);
            if (!target)
                continue;
            const int b = column.exposureEnd(t);
            int end = t + 1;
            while (end < b && column.cells[size_t(end)].mark != CellMark::Tick1)
                ++end;
            const Cell generated = generatedCell(namer, target->from, target->to, target->fraction);
            for (int u = t; u < end; ++u) {
                const Cell &original = column.cells[size_t(u)];
                Cell placed = generated;
                placed.mark = (u == t) ? CellMark::None : original.mark; // the ○ is fulfilled
                placed.keyframe = original.keyframe;
                placed.referenceFrame = original.referenceFrame;
                outColumn.cells[size_t(u)] = placed;
            }
        }
    }
    plan.pairs = collectPairs(plan.sheet);
    return plan;
}

Result<Plan> plan(const Timesheet &sheet, int factor)
{
    if (factor != 2 && factor != 4)
        return Status::usage(toStd(TimesheetText::tr("The factor must be 2 or 4, not %1").arg(factor)));
    Status valid = sheet.validate();
    if (!valid.ok())
        return valid;
    if (sheet.hasTicks())
        return planByTicks(sheet);
    return planByInsertion(sheet, factor);
}
} // namespace

// ---------------------------------------------------------------------------

Cell Cell::held() const
{
    Cell c = *this;
    c.mark = CellMark::None;
    c.keyframe = false;
    c.referenceFrame = false;
    return c;
}

Cell Cell::ofDrawing(std::string id)
{
    Cell c;
    c.drawing = std::move(id);
    return c;
}

bool Cell::operator==(const Cell &o) const
{
    return drawing == o.drawing && from == o.from && to == o.to && fraction == o.fraction && mark == o.mark
        && keyframe == o.keyframe && referenceFrame == o.referenceFrame;
}

const Cell &Column::at(int frame) const
{
    static const Cell empty;
    if (frame < 0 || frame >= int(cells.size()))
        return empty;
    return cells[size_t(frame)];
}

bool Column::changesAt(int frame) const
{
    if (frame < 0 || frame >= int(cells.size()))
        return false;
    if (frame == 0)
        return !cells[0].isEmpty();
    return !cells[size_t(frame)].sameDrawing(cells[size_t(frame - 1)]);
}

bool Column::isHeld(int frame) const
{
    if (frame <= 0 || frame >= int(cells.size()))
        return false;
    return !cells[size_t(frame)].isEmpty() && cells[size_t(frame)].sameDrawing(cells[size_t(frame - 1)]);
}

int Column::exposureStart(int frame) const
{
    if (cells.empty())
        return 0;
    frame = std::clamp(frame, 0, int(cells.size()) - 1);
    while (frame > 0 && cells[size_t(frame)].sameDrawing(cells[size_t(frame - 1)]))
        --frame;
    return frame;
}

int Column::exposureEnd(int frame) const
{
    if (cells.empty())
        return 0;
    frame = std::clamp(frame, 0, int(cells.size()) - 1);
    int end = frame + 1;
    while (end < int(cells.size()) && cells[size_t(end)].sameDrawing(cells[size_t(frame)]))
        ++end;
    return end;
}

std::vector<Exposure> Column::exposures() const
{
    std::vector<Exposure> runs;
    for (int f = 0; f < int(cells.size());) {
        const int end = exposureEnd(f);
        runs.push_back({f, end - f, cells[size_t(f)]});
        f = end;
    }
    return runs;
}

namespace {
Timesheet sheetOnRhythm(int drawingCount, int framesPerDrawing, int fps, const std::function<std::string(int)> &idOf)
{
    Timesheet sheet;
    sheet.fps = fps;
    Column column;
    column.name = columnName(0);
    if (drawingCount >= 1 && framesPerDrawing >= 1) {
        const int fitting = std::min<long long>(drawingCount, kMaxTimesheetFrames / framesPerDrawing);
        column.cells.reserve(size_t(fitting) * size_t(framesPerDrawing));
        for (int i = 0; i < fitting; ++i)
            for (int k = 0; k < framesPerDrawing; ++k)
                column.cells.push_back(Cell::ofDrawing(idOf(i)));
    }
    sheet.duration = int(column.cells.size());
    sheet.columns.push_back(std::move(column));
    return sheet;
}
} // namespace

Timesheet Timesheet::onRhythm(int drawingCount, int framesPerDrawing, int fps)
{
    return sheetOnRhythm(drawingCount, framesPerDrawing, fps, drawingIdForIndex);
}

Timesheet Timesheet::onRhythm(const DrawingIds &ids, int framesPerDrawing, int fps)
{
    return sheetOnRhythm(ids.count(), framesPerDrawing, fps, [&ids](int index) { return ids.idFor(index); });
}

Column &Timesheet::addColumn(std::string columnNameText)
{
    Column column;
    column.name = columnNameText.empty() ? columnName(int(columns.size())) : std::move(columnNameText);
    column.cells.assign(size_t(std::max(duration, 0)), Cell());
    columns.push_back(std::move(column));
    return columns.back();
}

void Timesheet::resize(int frames)
{
    frames = std::max(frames, 0);
    for (Column &column : columns) {
        const Cell last = column.cells.empty() ? Cell() : column.cells.back().held();
        column.cells.resize(size_t(frames), last);
    }
    duration = frames;
}

bool Timesheet::hasTicks() const
{
    for (const Column &column : columns)
        for (const Cell &cell : column.cells)
            if (cell.mark == CellMark::Tick1)
                return true;
    return false;
}

Status Timesheet::validate() const
{
    if (fps < 1 || fps > kMaxFps)
        return Status::badInput(toStd(TimesheetText::tr("The frame rate %1 is outside 1 to %2 frames per second").arg(fps).arg(kMaxFps)));
    if (duration < 0 || duration > kMaxTimesheetFrames)
        return Status::badInput(toStd(TimesheetText::tr("The duration %1 is outside 0 to %2 frames").arg(duration).arg(kMaxTimesheetFrames)));
    if (columns.size() > size_t(kMaxTimesheetColumns))
        return Status::badInput(toStd(TimesheetText::tr("The timesheet has %1 columns; at most %2 are supported").arg(columns.size()).arg(kMaxTimesheetColumns)));
    if ((long long)columns.size() * duration > kMaxTimesheetCells)
        return Status::badInput(toStd(TimesheetText::tr("The timesheet has %1 cells; at most %2 are supported")
                                          .arg((long long)columns.size() * duration).arg(kMaxTimesheetCells)));
    for (const Column &column : columns) {
        if (int(column.cells.size()) != duration)
            return Status::badInput(toStd(TimesheetText::tr("Column %1 has %2 cells but the timesheet is %3 frames long")
                                              .arg(QString::fromStdString(column.name)).arg(column.cells.size()).arg(duration)));
        for (const Cell &cell : column.cells)
            if (cell.drawing.size() > kMaxDrawingIdBytes)
                return Status::badInput(toStd(TimesheetText::tr("Column %1 names a drawing with more than %2 characters")
                                                  .arg(QString::fromStdString(column.name)).arg(kMaxDrawingIdBytes)));
    }
    return Status::success();
}

std::string columnName(int index)
{
    if (index < 0)
        return {};
    std::string name;
    long long i = index;
    do {
        name.insert(name.begin(), char('A' + i % 26));
        i = i / 26 - 1;
    } while (i >= 0);
    return name;
}

std::string drawingIdForIndex(int index) { return std::to_string(index + 1); }

int drawingIndexForId(const std::string &id)
{
    if (!isDigits(id))
        return -1;
    size_t start = 0;
    while (start + 1 < id.size() && id[start] == '0')
        ++start;
    if (id.size() - start > 9)
        return -1;
    const int value = std::stoi(id.substr(start));
    return value >= 1 ? value - 1 : -1;
}

std::string durationLabel(int frames, int fps)
{
    if (fps < 1)
        fps = 24;
    const long long n = frames;
    const long long magnitude = n < 0 ? -n : n;
    return std::string(n < 0 ? "-" : "") + std::to_string(magnitude / fps) + "+" + std::to_string(magnitude % fps);
}

std::string frameLabel(int frameIndex, int fps) { return durationLabel(frameIndex + 1, fps); }

bool endsSecond(int frameIndex, int fps)
{
    return fps > 0 && frameIndex >= 0 && (frameIndex + 1) % fps == 0;
}

std::optional<int> parseDurationLabel(std::string_view text, int fps)
{
    if (fps < 1)
        return std::nullopt;
    while (!text.empty() && text.front() == ' ')
        text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ')
        text.remove_suffix(1);
    auto number = [](std::string_view s) -> std::optional<long long> {
        if (!isDigits(s) || s.size() > 9)
            return std::nullopt;
        return std::stoll(std::string(s));
    };
    long long total = 0;
    const size_t plus = text.find('+');
    if (plus == std::string_view::npos) {
        const auto frames = number(text);
        if (!frames)
            return std::nullopt;
        total = *frames;
    } else {
        const auto seconds = number(text.substr(0, plus));
        const auto frames = number(text.substr(plus + 1));
        if (!seconds || !frames || *frames >= fps)
            return std::nullopt;
        total = *seconds * fps + *frames;
    }
    if (total > kMaxTimesheetFrames)
        return std::nullopt;
    return int(total);
}

int quarterOf(double fraction) { return std::clamp(int(std::lround(fraction * 4)), 1, 3); }

std::string generatedDrawingName(const std::string &from, double fraction, int group, const std::string &to)
{
    const int quarter = quarterOf(fraction);
    constexpr int kGroups = 26 / 3; // a–x: eight groups of three letters
    if (group >= 0 && group < kGroups)
        return from + char('a' + group * 3 + quarter - 1);
    return from + "-" + to + char('a' + quarter - 1);
}

Result<MarkTarget> inbetweenMarkTarget(const Timesheet &sheet, int column, int frame)
{
    if (column < 0 || column >= int(sheet.columns.size()))
        return Status::usage(toStd(TimesheetText::tr("The sheet has no column %1").arg(column + 1)));
    std::string why;
    std::optional<MarkTarget> target = markTarget(sheet.columns[size_t(column)], frame, &why);
    if (!target)
        return Status::usage(why);
    return *target;
}

Status toggleInbetweenMark(Timesheet &sheet, int column, int frame)
{
    if (column >= 0 && column < int(sheet.columns.size()) && frame >= 0 && frame < sheet.duration) {
        Cell &cell = sheet.columns[size_t(column)].cells[size_t(frame)];
        if (cell.mark == CellMark::Tick1) {
            cell.mark = CellMark::None;
            return Status::success();
        }
    }
    const Result<MarkTarget> target = inbetweenMarkTarget(sheet, column, frame);
    if (!target.ok())
        return target.status();
    sheet.columns[size_t(column)].cells[size_t(frame)].mark = CellMark::Tick1;
    return Status::success();
}

Result<Timesheet> resultTimesheet(const Timesheet &sheet, int factor)
{
    Result<Plan> p = plan(sheet, factor);
    if (!p.ok())
        return p.status();
    return std::move(p->sheet);
}

Result<std::vector<InbetweenPair>> inbetweenPairs(const Timesheet &sheet, int factor)
{
    Result<Plan> p = plan(sheet, factor);
    if (!p.ok())
        return p.status();
    return std::move(p->pairs);
}

} // namespace ib
