#pragma once
// Reading and writing XDTS (Exchange Digital Time Sheet, version 5), the
// timesheet format of CLIP STUDIO PAINT, OpenToonz and Tahoma2D.
//
// Read: the first time table's cell field (fieldId 0) becomes the columns;
// names come from timeTableHeaders. Each entry holds until the next; a ○/●
// symbol marks its frame and keeps the drawing; SYMBOL_HYPHEN continues;
// negative frame numbers (CLIP STUDIO) set the initial cell; entries at or
// past `duration` are ignored. Everything else (header, dialogue and camera
// fields, other time tables, unknown keys) goes to Timesheet::xdtsExtras and
// is written back. XDTS has no frame rate: sheets read here get 24 fps.
//
// Hostile input is rejected with a message naming the file: a missing first
// line, damaged or deeply nested JSON, wrong types, numbers that are not
// whole or out of range. Limits: files up to 64 MiB, durations up to
// kMaxTimesheetFrames, frame numbers within ±kMaxTimesheetFrames, trackNo
// below kMaxTimesheetColumns, kMaxTimesheetCells cells, ids up to 256 bytes.
//
// Written: one entry where a drawing changes (or a mark/option sits), an
// explicit SYMBOL_NULL_CELL at frame 0 for a column starting empty and one
// just after its last drawing (as OpenToonz writes), names for every column.
// Provenance of generated cells is not stored: they are drawings named "1b".
//
// Thread safety: reentrant functions on values.

#include "timing/Timesheet.h"
#include "util/Status.h"

#include <QByteArray>
#include <QJsonObject>

#include <filesystem>

namespace ib {

// The exact first line of an XDTS file.
extern const char *const kXdtsHeaderLine;
constexpr qint64 kMaxXdtsFileBytes = 64ll * 1024 * 1024;

// Reads an .xdts file.
Result<Timesheet> readXdts(const std::filesystem::path &path);
// Parses the bytes of an .xdts file; `path` only names it in messages.
Result<Timesheet> parseXdts(const QByteArray &bytes, const std::filesystem::path &path);

// The timesheet a cut folder carries: its first .xdts file in natural
// order (the one the window opens the cut with, and the one `inbetween
// farm` follows), or an empty path when it has none.
std::filesystem::path findTimesheet(const std::filesystem::path &folder);

// Writes the sheet as .xdts atomically (temporary file, then rename).
Status writeXdts(const std::filesystem::path &path, const Timesheet &sheet);
// The file contents: header line, newline, JSON. Fails when the sheet breaks
// the limits or a drawing id could not be read back (empty, or a SYMBOL_ name).
Result<QByteArray> xdtsBytes(const Timesheet &sheet);

// The JSON object alone (no header line), as embedded in project files, and
// its reader; `path` names the containing file in messages, `where` says
// where in it the object sits (e.g. "timing.sheet"), or is empty.
Result<QJsonObject> timesheetToXdtsJson(const Timesheet &sheet);
Result<Timesheet> timesheetFromXdtsJson(const QJsonObject &json, const std::filesystem::path &path,
                                        const std::string &where = {});

} // namespace ib
