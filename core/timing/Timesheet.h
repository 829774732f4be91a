#pragma once
// The X-sheet (timesheet) model, after OpenToonz: timing lives apart from
// the drawings. A sheet has columns (cels A, B, ...); a column has one cell
// per frame; a cell names a drawing ("3", "3a") or is empty (×). A hold is
// consecutive cells with the same drawing.
//
// Frames are indexed from 0 in code and in XDTS. Paper sheets number rows
// from 1, so row N on paper is frame index N-1; labels follow the paper (see
// frameLabel()).
//
// Thread safety: plain values, no shared state; safe to copy across threads.
// The free functions are reentrant.

#include "timing/DrawingIds.h"
#include "util/Status.h"

#include <QJsonObject>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ib {

// Limits that keep a hostile or mistaken file from exhausting memory. A cut
// is seconds long; 100000 frames is over an hour at 24 fps.
constexpr int kMaxTimesheetFrames = 100000;
constexpr int kMaxTimesheetColumns = 26 * 4;
// Columns × frames: 1e6 cells is about 100 MB in memory.
constexpr long long kMaxTimesheetCells = 1000000;

// Marks written on a cell.
enum class CellMark {
    None,
    Tick1, // ○ inbetween expected here (XDTS SYMBOL_TICK_1)
    Tick2, // ● (XDTS SYMBOL_TICK_2); kept, but does not ask for generation
};

struct Cell {
    std::string drawing;          // drawing id, "" = empty cel (×)
    // Provenance of a generated inbetween; empty / 0 for drawn drawings.
    std::string from;             // the drawing it follows
    std::string to;               // the drawing it leads to
    double fraction = 0;          // 0.25, 0.5 or 0.75 of the way from → to
    CellMark mark = CellMark::None;
    bool keyframe = false;        // XDTS p1 OPTION_KEYFRAME
    bool referenceFrame = false;  // XDTS p1 OPTION_REFERENCEFRAME

    bool isEmpty() const { return drawing.empty(); }
    bool isGenerated() const { return fraction > 0; }
    // Same drawing, ignoring marks: what makes a hold.
    bool sameDrawing(const Cell &other) const { return drawing == other.drawing; }
    // The cell without marks or options: what a held frame shows.
    Cell held() const;

    static Cell ofDrawing(std::string id);
    bool operator==(const Cell &other) const;
    bool operator!=(const Cell &other) const { return !(*this == other); }
};

// A run of consecutive frames showing the same drawing (or nothing).
struct Exposure {
    int first = 0;  // frame index where the drawing starts
    int length = 0; // frames it is shown, ≥ 1
    Cell cell;      // the cell at `first` (with its marks)
};

struct Column {
    std::string name;         // "A", "B", ...
    std::vector<Cell> cells;  // one per frame, size() == sheet duration

    // The cell at a frame; an empty cell outside the column.
    const Cell &at(int frame) const;
    // True where a number (or ×) is written on paper: frame 0 when it shows
    // a drawing, and every frame whose drawing differs from the frame before.
    bool changesAt(int frame) const;
    // True where paper shows a hold line: a drawing continuing from the
    // frame before.
    bool isHeld(int frame) const;
    // First frame and one-past-last frame of the exposure containing `frame`.
    int exposureStart(int frame) const;
    int exposureEnd(int frame) const;
    // All runs in order, empty ones included (cell.isEmpty()).
    std::vector<Exposure> exposures() const;
};

struct Timesheet {
    int fps = 24;
    int duration = 0;         // frames
    std::string name;         // time table name, e.g. "c012"
    std::vector<Column> columns;
    // XDTS content this model does not interpret (header, dialogue and
    // camera fields, further time tables, unknown keys), kept so that a
    // read → write round trip preserves it. Owned by Xdts.cpp; treat as
    // opaque. Its "fields" (dialogue, camera) follow this sheet's frames:
    // resultTimesheet() moves their entries along with inserted frames.
    QJsonObject xdtsExtras;

    // One column "A" with drawings "1".."n", each shown `framesPerDrawing`
    // frames (1 ones, 2 twos, 3 threes). drawingCount or framesPerDrawing
    // below 1 gives an empty sheet; only the drawings that fit in
    // kMaxTimesheetFrames are placed.
    static Timesheet onRhythm(int drawingCount, int framesPerDrawing, int fps = 24);
    // The same for a cut's drawings under the ids its files give them
    // (DrawingIds): A0001, A0003, A0005 on twos is 1 1 3 3 5 5, as a key
    // animator numbers drawings with gaps for the inbetweens to come.
    static Timesheet onRhythm(const DrawingIds &ids, int framesPerDrawing, int fps = 24);

    // Appends a column of `duration` empty cells (default name: next letter).
    Column &addColumn(std::string columnName = {});
    // Changes the duration: new frames hold each column's last drawing
    // (without its marks), as a sheet's last drawing holds to the end.
    void resize(int frames);
    // True when some cell carries ○ (Tick1).
    bool hasTicks() const;
    // Checks the invariants (every column has `duration` cells, limits, fps).
    Status validate() const;
};

// Column names: 0 → "A", 25 → "Z", 26 → "AA", 27 → "AB", ...
std::string columnName(int index);

// Drawings of a cut are numbered from 1 in file order: index 0 → "1".
std::string drawingIdForIndex(int index);
// "3" (or "003") → 2; anything else ("3a", "0", "x") → -1.
int drawingIndexForId(const std::string &id);

// Seconds+frames as written on sheets: durationLabel(36, 24) == "1+12",
// durationLabel(48, 24) == "2+0", durationLabel(5, 24) == "0+5".
std::string durationLabel(int frames, int fps = 24);
// The label of a frame row: the time elapsed through that row, counting rows
// from 1 as paper does. frameLabel(35) == "1+12" (row 36, the last row of a
// 1+12 cut), frameLabel(36) == "1+13", frameLabel(23) == "1+0".
std::string frameLabel(int frameIndex, int fps = 24);
// The 1-based row number printed on a paper sheet.
inline int sheetRowNumber(int frameIndex) { return frameIndex + 1; }
// True for the last row of each second: sheets draw a line below it.
bool endsSecond(int frameIndex, int fps = 24);
// "1+12" → 36, "36" → 36 (plain frames); nothing for malformed text or
// frames ≥ fps in the seconds+frames form.
std::optional<int> parseDurationLabel(std::string_view text, int fps = 24);

// The quarter (1, 2 or 3) nearest a generated cell's fraction: 0.25 → 1,
// 0.5 → 2, 0.75 → 3; anything else to the nearest of those.
int quarterOf(double fraction);

// Name of a generated drawing: the source id plus a letter, 'a'/'b'/'c' for
// 1/4, 1/2, 3/4 — the same fraction always has the same letter, so the 1/2
// frame is "1b" at factor 2 and at factor 4. `group` picks a further set of
// three letters (group 1: d/e/f, ...) for a drawing that leads to several
// different drawings on the sheet; groups past 'z' fall back to
// "<from>-<to>" plus the letter.
std::string generatedDrawingName(const std::string &from, double fraction, int group = 0,
                                 const std::string &to = {});

// The timing of the result of generating with `factor` (2 or 4).
//
// Unmarked sheets (no ○ anywhere): wherever a column changes directly from
// one drawn drawing A to a different drawn drawing B (no empty cel between,
// neither generated), factor-1 frames are inserted after A's last frame,
// showing the inbetweens A→B at 1/factor, 2/factor, ... (1 for ×2, 3 for
// ×4). Held frames stay as they are and nothing is generated across a hold:
// 1 1 2 2 ×2 → 1 1 1b 2 2. Other columns hold their cell over inserted
// frames, so columns stay in sync. A sheet on ones gives the plan of
// planFrames(): 1 2 3 ×2 → 1 1b 2 2b 3.
//
// Marked sheets (some ○): the marks say where inbetweens go; nothing is
// inserted, the duration stays and `factor` is not used. A ○ at frame t on
// drawing A (exposed from frame a) with the next different drawing B at
// frame b gets the inbetween at fraction (t-a)/(b-a) rounded to the nearest
// quarter within [1/4, 3/4]; it is shown from t up to the next ○ or B. The
// ○ is then fulfilled and dropped from the result. A ○ with no B after it
// (held to the end, or followed by ×) stays a mark and generates nothing.
// ● marks are kept and never generate.
//
// Fails when the factor is not 2 or 4, or the result would exceed the limits.
Result<Timesheet> resultTimesheet(const Timesheet &sheet, int factor);

// What a ○ (inbetween here) at a frame asks resultTimesheet() for.
struct MarkTarget {
    std::string from;     // the drawing held at the frame
    std::string to;       // the next different drawing in the column
    double fraction = 0;  // 0.25, 0.5 or 0.75 of the way from → to
};

// What a ○ at `frame` of column `column` would generate. Fails, with the
// reason in words (naming the sheet row), where it would generate nothing:
// an empty cel, a generated inbetween, a drawing's own first frame (the
// inbetween would replace the drawing), or a drawing no other drawing
// follows.
Result<MarkTarget> inbetweenMarkTarget(const Timesheet &sheet, int column, int frame);

// Writes a ○ at the frame, or takes away the ○ that is there. Writing fails
// where inbetweenMarkTarget() does, and replaces a ● there.
Status toggleInbetweenMark(Timesheet &sheet, int column, int frame);

// One pair of drawings the generator must run on.
struct InbetweenPair {
    int column = 0;
    std::string from;
    std::string to;
    std::vector<double> fractions;                // needed, ascending: {0.5} or {0.25, 0.5, 0.75}...
    std::vector<std::string> names;               // generated drawing id per fraction
};

// The distinct pairs resultTimesheet() fills, in order of first appearance
// (by column, then frame), so the generator runs only those.
Result<std::vector<InbetweenPair>> inbetweenPairs(const Timesheet &sheet, int factor);

} // namespace ib
