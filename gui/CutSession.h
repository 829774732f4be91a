#pragma once
// The open cut as the window sees it: the drawings, their timing (an XDTS
// sheet or a rhythm), the generated inbetweens and where the project keeps
// its files. A plain value owned by the main window (GUI thread); what the
// workers need from it is copied out (drawings are shared immutably).
//
// Images are named by keys the frame cache understands:
//   "d:<index>"             drawing <index> of the cut (0-based, file order)
//   "g:<from>><to>@<q>"     the inbetween from drawing <from> to <to> at q/4
// The loader() turns a key into a QImage on any thread.

#include "FrameCache.h"

#include "generation/SheetGeneration.h"
#include "timing/DrawingIds.h"
#include "timing/Timesheet.h"

#include <QJsonObject>
#include <QString>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

namespace ib {

struct Cut;

class CutSession {
public:
    CutSession() = default;
    CutSession(std::shared_ptr<const Cut> cut, Timesheet sheet, QString xdtsPath);

    bool isOpen() const { return bool(m_cut); }
    const std::shared_ptr<const Cut> &cut() const { return m_cut; }
    QString folder() const;
    QString displayName() const;
    int drawingCount() const;

    // Timing.
    const Timesheet &sheet() const { return m_sheet; }
    QString xdtsPath() const { return m_xdtsPath; }
    void setSheet(Timesheet sheet, QString xdtsPath = {});
    int rhythm() const { return m_rhythm; }
    // Rebuilds the sheet on ones/twos/threes (drops an XDTS timing).
    void setRhythm(int framesPerDrawing);
    // Records the rhythm an embedded sheet was built on (restoring a project).
    void noteRhythm(int framesPerDrawing) { m_rhythm = framesPerDrawing; }

    // Generation: the factor and folder of the result (0 = none chosen).
    int factor() const { return m_factor; }
    QString generatedFolder() const { return m_generatedFolder; }
    // Chooses the result to show; scans the folder for frames already there.
    void setGeneration(int factor, const QString &folder);
    // The result's timing, or null when no factor is chosen or it fails.
    const Timesheet *resultSheet() const { return m_result ? &*m_result : nullptr; }
    QString resultError() const { return m_resultError; }
    // The sheet shown: the result when showGenerated and there is one.
    const Timesheet &displaySheet(bool showGenerated) const;
    // Whether generation writes the whole ×factor sequence: not for a sheet
    // with ○ marks, which needs only the inbetweens its marks ask for.
    bool generatesWholeSequence() const { return sheetGeneratesWholeSequence(m_sheet); }
    // Inbetweens the result needs beyond the ×factor sequence (all of them
    // when the sequence is not generated); the generation worker makes
    // these after the sequence.
    std::vector<SheetInbetween> extraInbetweens() const;
    // Number of frames of the ×factor sequence (planFrames).
    int planSize() const;

    // Keys.
    QString keyForCell(const Cell &cell) const; // "" for an empty cel
    QString keyForPlanIndex(int planIndex) const;
    static QString drawingKey(int index);
    static QString generatedKey(int from, int to, int quarter);
    // File of a generated key (which may not exist yet).
    QString fileForKey(const QString &key) const;
    bool isGeneratedKey(const QString &key) const { return key.startsWith(QLatin1String("g:")); }
    bool isAvailable(const QString &key) const;
    void markAvailable(const QString &key) { m_available.insert(key); }
    void clearAvailability() { m_available.clear(); }
    int availableGeneratedCount() const { return int(m_available.size()); }
    // Drawing index of a drawing id ("3" → 2), −1 when the cut has none.
    int indexForId(const std::string &id) const;
    const DrawingIds &ids() const { return m_ids; }
    std::string idForIndex(int index) const;

    // A function of values that loads any key (for the frame cache).
    FrameCache::Loader loader() const;

    // Project files.
    QString projectFile;     // .ibproj
    QString dataFolder;      // model and generated frames
    QString checkpointPath;  // model file
    QJsonObject trainingSettings; // TrainingSettings::toJson() of the last run
    QJsonObject view;        // the window's view state, stored as given

private:
    void rebuildResult();
    std::shared_ptr<const Cut> m_cut;
    Timesheet m_sheet;
    QString m_xdtsPath;
    int m_rhythm = 1;
    DrawingIds m_ids;
    int m_factor = 0;
    QString m_generatedFolder;
    std::optional<Timesheet> m_result;
    QString m_resultError;
    std::set<QString> m_available;
};

// Where the project of a cut folder lives: next to the drawings when the
// folder is writable and not the bundled sample, else in the user's data
// folder. Sets projectFile, dataFolder and checkpointPath.
void chooseProjectLocation(CutSession &session, bool isSample);

} // namespace ib
