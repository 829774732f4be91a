#pragma once
// The animator's window: the viewer in the middle, the timesheet on the
// left, training and onion skin on the right; menus for opening cuts,
// playback, generation and export. It owns the open cut (CutSession) and
// the workers, and keeps the GUI thread free: loading, decoding ahead,
// training, generation and export all run on other threads and report
// back through queued signals carrying values.
//
// GUI thread only. The accessors exist for the tests and the screenshot
// tool.

#include "CutSession.h"
#include "ExportDialog.h"
#include "ExportWorker.h"
#include "GenerationWorker.h"
#include "TrainingWorker.h"
#include "OnionSkin.h"
#include "Viewer.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QTimer>

#include <memory>

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QProgressBar;
class QDockWidget;

namespace ib {

class FrameCache;
class StatusLine;
class TimesheetView;
class OnionSkinPanel;
class TrainingPanel;
struct LoadedCut;

struct StudioOptions {
    bool useSettings = true;      // read and write QSettings (recent cuts, window state)
    bool interactive = true;      // message boxes and questions (false: tests decide)
    QString samplePath;           // the bundled sample cut ("" = look it up)
    qint64 cacheBytes = 0;        // frame cache budget (0 = the setting, default 768 MiB)
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const StudioOptions &options = {}, QWidget *parent = nullptr);
    ~MainWindow() override;

    // Opens a cut folder, an .ibproj project, drawing files, or (with a cut
    // open) an .xdts timesheet. Loading is asynchronous: cutOpened() or
    // openFailed() follows.
    void openPath(const QString &path);
    void openFiles(const QStringList &files);
    void openSampleCut();
    bool isLoading() const { return m_loading; }

    const CutSession &session() const { return m_session; }
    int currentFrame() const { return m_frame; }
    int frameCount() const;
    int activeColumn() const { return m_column; }
    bool isPlaying() const { return m_playTimer.isActive(); }
    bool showGenerated() const { return m_showGenerated; }
    OnionSkinOptions onionSkin() const { return m_onion; }
    QString statusMessage() const { return m_lastStatus; }

    Viewer *viewer() const { return m_viewer; }
    TimesheetView *timesheetView() const { return m_sheetView; }
    TrainingPanel *trainingPanel() const { return m_trainingPanel; }
    OnionSkinPanel *onionSkinPanel() const { return m_onionPanel; }
    FrameCache *frameCache() const { return m_cache; }
    bool trainingRunning() const;
    bool generationRunning() const;
    bool exportRunning() const;
    QAction *action(const QString &name) const;

    // Export without the dialog (tests, scripts). In an interactive window
    // it first asks before replacing files that are already there.
    bool startExport(const ExportChoice &choice);
    // What the Export dialog opens with: the last export's choices, and its
    // destination only if it was of this cut (another cut's folder would
    // have that cut's frames replaced); else this cut's own export folder.
    ExportChoice suggestedExport() const;
    static QString findSampleCut(const QString &compiledPath = {});

public Q_SLOTS:
    void setCurrentFrame(int frame);
    void stepFrames(int delta);
    void stepDrawings(int delta);
    void goToFirstFrame();
    void goToLastFrame();
    void togglePlayback();
    void setPlaying(bool playing);
    void setOnionSkin(const ib::OnionSkinOptions &options);
    void setShowGenerated(bool show);
    void setActiveColumn(int column);
    void setRhythm(int framesPerDrawing);
    // Writes or takes away the ○ (inbetween here) at the current frame of
    // the active column, on the drawings' timing.
    void markInbetweenHere();
    void startTraining();
    void pauseTraining();
    void resumeTraining();
    void stopTraining();
    void generate(int factor);
    void cancelGeneration();
    void cancelExport();
    // Shows an earlier ×2 or ×4 result (what export then writes).
    void useResult(int factor);
    void showExportDialog();
    bool saveProjectNow();
    void setCacheBudget(qint64 bytes);

Q_SIGNALS:
    void cutOpened();
    void openFailed(const QString &message);
    void frameShown(int frame);
    void trainingFinished(const ib::TrainingOutcome &outcome);
    void generationFinished(const ib::GenerationOutcome &outcome);
    void exportFinished(const ib::ExportOutcome &outcome);

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void startLoad(std::function<LoadedCut()> job, const QString &what);
    void applyLoaded(LoadedCut loaded);
    void applyView(const QJsonObject &view);
    QJsonObject viewState() const;
    void updateTitle();
    void updateActions();
    void refreshSheet();
    void showFrame();
    void schedulePrefetch();
    FrameRequest requestForFrame(int frame) const;
    void updateFrameStatus();
    void setStatus(const QString &text, int timeoutMs = 0);
    void addRecent(const QString &path);
    void rebuildRecentMenu();
    void markDirty();
    void autosave();
    void importTimesheet(const QString &path);
    // The cut's timing from now on (an XDTS file's, or embedded when
    // xdtsPath is empty), with the result and the sheet shown rebuilt.
    void replaceTiming(Timesheet sheet, const QString &xdtsPath);
    void onTrainingProgress(const TrainingUpdate &update);
    void onTrainingFinished(const TrainingOutcome &outcome);
    void onGeneratedFrame(const QString &key, const QImage &image);
    void onGenerationFinished(const GenerationOutcome &outcome);
    void onExportFinished(const ExportOutcome &outcome);
    void startOver();
    void showPreferences();
    void choosePaperColor();
    void setBackground(Viewer::Background background);
    bool hasModel() const;
    QString resultFolder(int factor) const;
    void playTick();
    void closeIfIdle();

    StudioOptions m_options;
    CutSession m_session;
    bool m_isSample = false;
    bool m_loading = false;
    bool m_dirty = false;
    bool m_projectExists = false;
    bool m_closeWhenIdle = false;
    int m_frame = 0;
    int m_column = 0;
    bool m_showGenerated = true;
    bool m_loop = true;
    OnionSkinOptions m_onion;
    Viewer::Background m_background = Viewer::Background::Paper;
    QColor m_paper = Qt::white;
    QString m_lastStatus;
    QString m_shownKey; // display key of the image on screen
    std::vector<Exposure> m_exposures; // of the active column of the shown sheet

    Viewer *m_viewer = nullptr;
    TimesheetView *m_sheetView = nullptr;
    OnionSkinPanel *m_onionPanel = nullptr;
    TrainingPanel *m_trainingPanel = nullptr;
    QDockWidget *m_sheetDock = nullptr;
    QDockWidget *m_trainingDock = nullptr;
    QDockWidget *m_onionDock = nullptr;
    FrameCache *m_cache = nullptr;
    TrainingWorker *m_training = nullptr;
    GenerationWorker *m_generation = nullptr;
    ExportWorker *m_export = nullptr;
    QTimer m_playTimer;
    QTimer m_autosaveTimer;
    QElapsedTimer m_playClock;
    int m_playStartFrame = 0;
    QProgressBar *m_jobProgress = nullptr;
    StatusLine *m_statusLine = nullptr; // the last message (setStatus)
    QLabel *m_frameLabel = nullptr;
    QMenu *m_recentMenu = nullptr;
    QHash<QString, QAction *> m_actions;
    QActionGroup *m_rhythmGroup = nullptr;
    ExportChoice m_lastExport;
    QString m_lastExportCut; // the cut folder m_lastExport was made for
};

} // namespace ib
