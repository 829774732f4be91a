#include "MainWindow.h"
#include "Application.h"
#include "ExportWorker.h"
#include "FrameCache.h"
#include "GenerationWorker.h"
#include "OnionSkinPanel.h"
#include "StatusLine.h"
#include "TimesheetView.h"
#include "TrainingPanel.h"
#include "TrainingWorker.h"

#include "io/Cut.h"
#include "io/ImageIo.h"
#include "project/Project.h"
#include "training/TrainingSettings.h"
#include "timing/Xdts.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QColorDialog>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QDirIterator>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QJsonArray>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace ib {

// What the loading thread hands to the window: all values.
struct LoadedCut {
    Status status;
    CutSession session;
    QStringList notes;
    std::optional<QJsonObject> view;  // from the project
    bool fromProject = false;
    QString projectNotice;
    CheckpointSummary checkpoint;
    QString path;                     // what was opened (for recent cuts)
    bool isSample = false;
};

namespace {

constexpr qint64 kDefaultCacheBytes = 768ll << 20;

QString fromStd(const std::string &s) { return QString::fromStdString(s); }

bool isDrawingFile(const QString &path)
{
    return isDrawingExtension(QFileInfo(path).suffix().toLower().prepend(QLatin1Char('.')).toStdString());
}

QJsonObject onionToJson(const OnionSkinOptions &o)
{
    QJsonObject j;
    j[QStringLiteral("enabled")] = o.enabled;
    j[QStringLiteral("showPrevious")] = o.showPrevious;
    j[QStringLiteral("showNext")] = o.showNext;
    j[QStringLiteral("previousCount")] = o.previousCount;
    j[QStringLiteral("nextCount")] = o.nextCount;
    j[QStringLiteral("previousTint")] = o.previousTint.name();
    j[QStringLiteral("nextTint")] = o.nextTint.name();
    j[QStringLiteral("tintStrength")] = o.tintStrength;
    j[QStringLiteral("maxOpacity")] = o.maxOpacity;
    j[QStringLiteral("minOpacity")] = o.minOpacity;
    j[QStringLiteral("showWhilePlaying")] = o.showWhilePlaying;
    return j;
}

OnionSkinOptions onionFromJson(const QJsonObject &j, OnionSkinOptions o)
{
    auto colour = [&](const char *key, QColor fallback) {
        const QColor c(j.value(QLatin1String(key)).toString());
        return c.isValid() ? c : fallback;
    };
    o.enabled = j.value(QStringLiteral("enabled")).toBool(o.enabled);
    o.showPrevious = j.value(QStringLiteral("showPrevious")).toBool(o.showPrevious);
    o.showNext = j.value(QStringLiteral("showNext")).toBool(o.showNext);
    o.previousCount = std::clamp(j.value(QStringLiteral("previousCount")).toInt(o.previousCount), 1, 10);
    o.nextCount = std::clamp(j.value(QStringLiteral("nextCount")).toInt(o.nextCount), 1, 10);
    o.previousTint = colour("previousTint", o.previousTint);
    o.nextTint = colour("nextTint", o.nextTint);
    o.tintStrength = std::clamp(j.value(QStringLiteral("tintStrength")).toDouble(o.tintStrength), 0.0, 1.0);
    o.maxOpacity = std::clamp(j.value(QStringLiteral("maxOpacity")).toDouble(o.maxOpacity), 0.0, 1.0);
    o.minOpacity = std::clamp(j.value(QStringLiteral("minOpacity")).toDouble(o.minOpacity), 0.0, 1.0);
    o.showWhilePlaying = j.value(QStringLiteral("showWhilePlaying")).toBool(o.showWhilePlaying);
    return o;
}

// Reads the timing for a freshly loaded cut (openingTiming()), else ones.
void chooseTiming(LoadedCut &out, const std::optional<Project> &project)
{
    CutSession &s = out.session;
    OpeningTiming timing = openingTiming(project ? &*project : nullptr, s.folder().toStdString());
    for (const std::string &note : timing.notes)
        out.notes << QString::fromStdString(note);
    if (timing.sheet)
        s.setSheet(std::move(*timing.sheet), QString::fromStdString(timing.xdts.string()));
    else
        s.setRhythm(1);
}

LoadedCut loadCutJob(const QString &folder, const QStringList &files, bool isSample, const QString &projectFile)
{
    LoadedCut out;
    out.isSample = isSample;
    out.path = projectFile.isEmpty() ? folder : projectFile;
    std::optional<Project> project;
    QString cutFolder = folder;
    if (!projectFile.isEmpty()) {
        auto loaded = loadWithFallback(projectFile.toStdString());
        if (!loaded.ok()) {
            out.status = loaded.status();
            return out;
        }
        project = loaded->project;
        out.projectNotice = QString::fromStdString(loaded->notice);
        cutFolder = QString::fromStdString(project->cutFolder.string());
    }
    Result<Cut> cut = files.isEmpty() ? loadCut(cutFolder.toStdString()) : [&] {
        std::vector<std::filesystem::path> list;
        for (const QString &f : files)
            list.push_back(f.toStdString());
        std::sort(list.begin(), list.end(), [](const auto &a, const auto &b) { return naturalLess(a.filename().string(), b.filename().string()); });
        return loadCutFiles(cutFolder.toStdString(), list);
    }();
    if (!cut.ok()) {
        out.status = cut.status();
        return out;
    }
    if (cut->count() == 0) {
        out.status = Status::badInput(QCoreApplication::translate("ib::MainWindow", "%1 holds no drawings (PNG, JPEG, TIFF or BMP)")
                                          .arg(cutFolder).toStdString());
        return out;
    }
    for (const std::string &n : cut->notes)
        out.notes << QString::fromStdString(n);
    auto shared = std::make_shared<const Cut>(std::move(*cut));
    out.session = CutSession(shared, Timesheet{}, QString());
    chooseProjectLocation(out.session, isSample);
    if (!projectFile.isEmpty()) {
        out.session.projectFile = projectFile;
        const QFileInfo info(projectFile);
        out.session.dataFolder = info.dir().filePath(info.completeBaseName() + QStringLiteral("_inbetween"));
        out.session.checkpointPath = QDir(out.session.dataFolder).filePath(QStringLiteral("model.pt"));
    } else if (QFileInfo::exists(out.session.projectFile)) {
        auto loaded = loadWithFallback(out.session.projectFile.toStdString());
        if (loaded.ok()) {
            project = loaded->project;
            out.projectNotice = QString::fromStdString(loaded->notice);
        } else {
            out.notes << QString::fromStdString(loaded.status().message);
        }
    }
    chooseTiming(out, project);
    if (project) {
        out.fromProject = true;
        if (!project->checkpoint.empty())
            out.session.checkpointPath = QString::fromStdString(project->checkpoint.string());
        out.session.trainingSettings = project->training;
        out.view = project->view;
        if (!project->generatedFolder.empty())
            out.session.setGeneration(project->generatedFactor, QString::fromStdString(project->generatedFolder.string()));
    }
    if (QFileInfo::exists(out.session.checkpointPath))
        out.checkpoint = TrainingWorker::readCheckpoint(out.session.checkpointPath);
    return out;
}

// The training dock's status, then what generation will make of the model
// (whether the network's correction is used), on its own line.
QString withCorrectionUse(const QString &status, const QString &correctionUse)
{
    return correctionUse.isEmpty() ? status : status + QLatin1Char('\n') + correctionUse;
}

// Column `index` of `sheet`, or the nearest it has (the window keeps one
// column index for the cut's sheet and the result's, which may have fewer);
// null when it has none.
const Column *columnNearest(const Timesheet &sheet, int index)
{
    if (sheet.columns.empty())
        return nullptr;
    return &sheet.columns[size_t(std::clamp(index, 0, int(sheet.columns.size()) - 1))];
}

} // namespace

MainWindow::MainWindow(const StudioOptions &options, QWidget *parent) : QMainWindow(parent), m_options(options)
{
    setObjectName(QStringLiteral("MainWindow"));
    setWindowTitle(tr("Inbetween Studio"));
    setAcceptDrops(true);
    qint64 cacheBytes = options.cacheBytes;
    if (cacheBytes <= 0 && options.useSettings)
        cacheBytes = QSettings().value(QStringLiteral("cache/megabytes"), kDefaultCacheBytes >> 20).toLongLong() << 20;
    if (cacheBytes <= 0)
        cacheBytes = kDefaultCacheBytes;
    m_cache = new FrameCache(cacheBytes, this);
    m_training = new TrainingWorker(this);
    m_generation = new GenerationWorker(this);
    m_export = new ExportWorker(this);

    m_viewer = new Viewer(this);
    setCentralWidget(m_viewer);
    createDocks();
    createActions();
    createMenus();

    // A normal widget: an action's status tip still shows over it while
    // the pointer is on the action.
    m_statusLine = new StatusLine(this);
    statusBar()->addWidget(m_statusLine, 1);
    m_frameLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_frameLabel);
    m_jobProgress = new QProgressBar(this);
    m_jobProgress->setMaximumWidth(220);
    m_jobProgress->setVisible(false);
    statusBar()->addPermanentWidget(m_jobProgress);

    m_playTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_playTimer, &QTimer::timeout, this, &MainWindow::playTick);
    m_autosaveTimer.setInterval(20000);
    connect(&m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
    m_autosaveTimer.start();

    connect(m_cache, &FrameCache::frameReady, this, [this](const QString &displayKey) {
        // A frame finished decoding: repaint if it is the one on screen and
        // the viewer showed a fallback.
        if (requestForFrame(m_frame).displayKey() == displayKey && m_shownKey != displayKey)
            showFrame();
    });
    // A new zoom wants images made at its scale.
    connect(m_viewer, &Viewer::zoomChanged, this, [this] {
        if (m_session.isOpen() && requestForFrame(m_frame).displayKey() != m_shownKey)
            showFrame();
    });
    connect(m_sheetView, &TimesheetView::frameRequested, this, [this](int frame) {
        setPlaying(false);
        setCurrentFrame(frame);
    });
    connect(m_sheetView, &TimesheetView::columnActivated, this, &MainWindow::setActiveColumn);
    connect(m_onionPanel, &OnionSkinPanel::optionsChanged, this, &MainWindow::setOnionSkin);

    connect(m_trainingPanel, &TrainingPanel::startRequested, this, &MainWindow::startTraining);
    connect(m_trainingPanel, &TrainingPanel::pauseRequested, this, &MainWindow::pauseTraining);
    connect(m_trainingPanel, &TrainingPanel::resumeRequested, this, &MainWindow::resumeTraining);
    connect(m_trainingPanel, &TrainingPanel::stopRequested, this, &MainWindow::stopTraining);
    connect(m_trainingPanel, &TrainingPanel::settingsChanged, this, &MainWindow::markDirty);
    connect(m_training, &TrainingWorker::progress, this, &MainWindow::onTrainingProgress);
    connect(m_training, &TrainingWorker::preview, m_trainingPanel, &TrainingPanel::showPreview);
    connect(m_training, &TrainingWorker::checkpointSaved, this, [this](qint64 iteration, const QString &) {
        m_trainingPanel->showStatus(tr("Model saved at iteration %1").arg(iteration));
        m_trainingPanel->setResumableIteration(iteration);
        markDirty();
        updateActions();
    });
    connect(m_training, &TrainingWorker::note, this, [this](const QString &text) { setStatus(text, 10000); });
    connect(m_training, &TrainingWorker::finished, this, &MainWindow::onTrainingFinished);

    connect(m_generation, &GenerationWorker::progress, this, [this](int done, int total) {
        m_jobProgress->setVisible(true);
        m_jobProgress->setRange(0, std::max(1, total));
        m_jobProgress->setValue(done);
        m_jobProgress->setFormat(tr("Generating %v/%m"));
    });
    connect(m_generation, &GenerationWorker::frameReady, this, [this](int index, const QImage &image) {
        onGeneratedFrame(m_session.keyForPlanIndex(index), image);
    });
    connect(m_generation, &GenerationWorker::extraReady, this, &MainWindow::onGeneratedFrame);
    connect(m_generation, &GenerationWorker::finished, this, &MainWindow::onGenerationFinished);
    connect(m_export, &ExportWorker::progress, this, [this](int done, int total) {
        m_jobProgress->setVisible(true);
        m_jobProgress->setRange(0, std::max(1, total));
        m_jobProgress->setValue(done);
        m_jobProgress->setFormat(tr("Exporting %v/%m"));
    });
    connect(m_export, &ExportWorker::finished, this, &MainWindow::onExportFinished);

    bool restored = false, stateRestored = false;
    if (m_options.useSettings) {
        QSettings settings;
        restored = restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
        stateRestored = restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
        m_onion = onionFromJson(settings.value(QStringLiteral("view/onion")).toJsonObject(), m_onion);
        m_lastExport = restoredExportChoice(settings);
        if (settings.value(QStringLiteral("view/background")).toString() == QLatin1String("checkerboard"))
            m_background = Viewer::Background::Checkerboard;
        const QColor paper(settings.value(QStringLiteral("view/paper")).toString());
        if (paper.isValid())
            m_paper = paper;
    }
    if (!restored)
        resize(1400, 900);
    // First start: the onion skin's few rows get their own height and the
    // training dock the rest (an even split cut the loss plot short).
    if (!stateRestored)
        resizeDocks({m_onionDock}, {m_onionPanel->sizeHint().height()}, Qt::Vertical);
    m_onionPanel->setOptions(m_onion);
    m_viewer->setBackground(m_background, m_paper);
    action(QStringLiteral("onion"))->setChecked(m_onion.enabled);
    action(m_background == Viewer::Background::Checkerboard ? QStringLiteral("checkerboard") : QStringLiteral("paper"))->setChecked(true);
    rebuildRecentMenu();
    updateActions();
    updateTitle();
    updateFrameStatus();
}

MainWindow::~MainWindow()
{
    // Workers join their threads in their destructors: generation stops
    // after its frame, training checkpoints first. Then the decoder.
    m_playTimer.stop();
    delete m_generation;
    delete m_training;
    delete m_export;
    delete m_cache;
}

QAction *MainWindow::action(const QString &name) const { return m_actions.value(name); }

bool MainWindow::trainingRunning() const { return m_training->running(); }
bool MainWindow::generationRunning() const { return m_generation->running(); }
bool MainWindow::exportRunning() const { return m_export->running(); }

int MainWindow::frameCount() const { return m_session.isOpen() ? m_session.displaySheet(m_showGenerated).duration : 0; }

void MainWindow::createDocks()
{
    m_sheetView = new TimesheetView(this);
    m_sheetDock = new QDockWidget(tr("Timesheet"), this);
    m_sheetDock->setObjectName(QStringLiteral("TimesheetDock"));
    m_sheetDock->setWidget(m_sheetView);
    addDockWidget(Qt::LeftDockWidgetArea, m_sheetDock);
    m_sheetView->setAvailability([this](const Cell &cell) { return m_session.isAvailable(m_session.keyForCell(cell)); });

    m_trainingPanel = new TrainingPanel(this);
    m_trainingDock = new QDockWidget(tr("Training"), this);
    m_trainingDock->setObjectName(QStringLiteral("TrainingDock"));
    // In a scroll area: a dock shorter than the panel's wrapped texts (the
    // preset's description, a two-line status) scrolls instead of squeezing
    // them until lines are cut off. QScrollArea sizes the panel by its
    // height for the dock's width.
    auto *trainingScroll = new QScrollArea(this);
    trainingScroll->setWidgetResizable(true);
    trainingScroll->setFrameShape(QFrame::NoFrame);
    trainingScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    trainingScroll->setWidget(m_trainingPanel);
    trainingScroll->setMinimumWidth(m_trainingPanel->minimumSizeHint().width() + trainingScroll->verticalScrollBar()->sizeHint().width());
    m_trainingDock->setWidget(trainingScroll);
    addDockWidget(Qt::RightDockWidgetArea, m_trainingDock);

    m_onionPanel = new OnionSkinPanel(this);
    m_onionDock = new QDockWidget(tr("Onion Skin"), this);
    m_onionDock->setObjectName(QStringLiteral("OnionSkinDock"));
    m_onionDock->setWidget(m_onionPanel);
    addDockWidget(Qt::RightDockWidgetArea, m_onionDock);
}

void MainWindow::createActions()
{
    auto add = [this](const QString &name, const QString &text, std::initializer_list<QKeySequence> keys, auto slot) {
        auto *a = new QAction(text, this);
        a->setObjectName(name);
        a->setShortcuts(QList<QKeySequence>(keys));
        a->setShortcutContext(Qt::WindowShortcut);
        connect(a, &QAction::triggered, this, slot);
        addAction(a);
        m_actions.insert(name, a);
        return a;
    };
    add(QStringLiteral("open"), tr("&Open Cut…"), {QKeySequence::Open}, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a cut (a folder of drawings)"),
                                                              m_session.isOpen() ? QFileInfo(m_session.folder()).path() : QDir::homePath());
        if (!dir.isEmpty())
            openPath(dir);
    });
    add(QStringLiteral("openProject"), tr("Open &Project…"), {}, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Open a project"), QDir::homePath(), tr("Inbetween Studio projects (*.ibproj)"));
        if (!file.isEmpty())
            openPath(file);
    });
    add(QStringLiteral("openSample"), tr("Open &Sample Cut"), {}, [this] { openSampleCut(); });
    add(QStringLiteral("importXdts"), tr("&Import Timesheet (XDTS)…"), {}, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Timesheet"), m_session.folder(), tr("XDTS timesheets (*.xdts)"));
        if (!file.isEmpty())
            importTimesheet(file);
    });
    add(QStringLiteral("save"), tr("&Save Project"), {QKeySequence::Save}, [this] { saveProjectNow(); });
    add(QStringLiteral("export"), tr("&Export…"), {QKeySequence(Qt::CTRL | Qt::Key_E)}, [this] { showExportDialog(); });
    add(QStringLiteral("cancelExport"), tr("Cancel E&xport"), {}, [this] { cancelExport(); });
    add(QStringLiteral("preferences"), tr("Pre&ferences…"), {QKeySequence::Preferences}, [this] { showPreferences(); });
    add(QStringLiteral("quit"), tr("&Quit"), {QKeySequence::Quit}, [this] { close(); });

    add(QStringLiteral("play"), tr("&Play / Stop"), {QKeySequence(Qt::Key_Space)}, [this] { togglePlayback(); });
    auto *loop = add(QStringLiteral("loop"), tr("&Loop"), {QKeySequence(Qt::Key_L)}, [this](bool on) { m_loop = on; markDirty(); });
    loop->setCheckable(true);
    loop->setChecked(m_loop);
    add(QStringLiteral("next"), tr("&Next Frame"), {QKeySequence(Qt::Key_Right), QKeySequence(Qt::Key_Period)}, [this] { stepFrames(1); });
    add(QStringLiteral("previous"), tr("P&revious Frame"), {QKeySequence(Qt::Key_Left), QKeySequence(Qt::Key_Comma)}, [this] { stepFrames(-1); });
    add(QStringLiteral("nextDrawing"), tr("Next &Drawing"), {QKeySequence(Qt::CTRL | Qt::Key_Right)}, [this] { stepDrawings(1); });
    add(QStringLiteral("previousDrawing"), tr("Previous D&rawing"), {QKeySequence(Qt::CTRL | Qt::Key_Left)}, [this] { stepDrawings(-1); });
    add(QStringLiteral("first"), tr("&First Frame"), {QKeySequence(Qt::Key_Home)}, [this] { goToFirstFrame(); });
    add(QStringLiteral("last"), tr("L&ast Frame"), {QKeySequence(Qt::Key_End)}, [this] { goToLastFrame(); });

    auto *onion = add(QStringLiteral("onion"), tr("&Onion Skin"), {QKeySequence(Qt::Key_O)}, [this](bool on) {
        OnionSkinOptions o = m_onion;
        o.enabled = on;
        setOnionSkin(o);
    });
    onion->setCheckable(true);
    auto *generated = add(QStringLiteral("showGenerated"), tr("Show &Generated"), {QKeySequence(Qt::Key_G)}, [this](bool on) { setShowGenerated(on); });
    generated->setCheckable(true);
    generated->setChecked(m_showGenerated);
    add(QStringLiteral("zoomIn"), tr("Zoom &In"), {QKeySequence::ZoomIn, QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal)}, [this] { m_viewer->zoomIn(); });
    add(QStringLiteral("zoomOut"), tr("Zoom &Out"), {QKeySequence::ZoomOut, QKeySequence(Qt::Key_Minus)}, [this] { m_viewer->zoomOut(); });
    add(QStringLiteral("fit"), tr("&Fit to Window"), {QKeySequence(Qt::CTRL | Qt::Key_0)}, [this] { m_viewer->zoomToFit(); });
    add(QStringLiteral("actualSize"), tr("&Actual Pixels (100 %)"), {QKeySequence(Qt::CTRL | Qt::Key_1)}, [this] { m_viewer->zoomToActualSize(); });
    auto *background = new QActionGroup(this);
    auto *checker = add(QStringLiteral("checkerboard"), tr("&Checkerboard Background"), {}, [this] { setBackground(Viewer::Background::Checkerboard); });
    auto *paper = add(QStringLiteral("paper"), tr("&Paper Background"), {}, [this] { setBackground(Viewer::Background::Paper); });
    for (QAction *a : {checker, paper}) {
        a->setCheckable(true);
        background->addAction(a);
    }
    add(QStringLiteral("paperColor"), tr("Paper &Colour…"), {}, [this] { choosePaperColor(); });

    m_rhythmGroup = new QActionGroup(this);
    m_rhythmGroup->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
    const QString rhythmNames[] = {tr("On &Ones"), tr("On &Twos"), tr("On T&hrees")};
    for (int r = 1; r <= 3; ++r) {
        auto *a = add(QStringLiteral("rhythm%1").arg(r), rhythmNames[r - 1], {}, [this, r] { setRhythm(r); });
        a->setCheckable(true);
        a->setChecked(r == 1);
        m_rhythmGroup->addAction(a);
    }

    add(QStringLiteral("markInbetween"), tr("&Inbetween Here (○)"), {QKeySequence(Qt::Key_I)}, [this] { markInbetweenHere(); })
        ->setToolTip(tr("Write or take away a ○ at this frame: the inbetween goes exactly there, a quarter, half or three "
                        "quarters of the way to the next drawing as the frame lies in the hold"));

    add(QStringLiteral("generate2"), tr("Generate ×&2"), {QKeySequence(Qt::CTRL | Qt::Key_2)}, [this] { generate(2); });
    add(QStringLiteral("generate4"), tr("Generate ×&4"), {QKeySequence(Qt::CTRL | Qt::Key_4)}, [this] { generate(4); });
    add(QStringLiteral("cancelGeneration"), tr("&Cancel Generation"), {}, [this] { cancelGeneration(); });
    auto *results = new QActionGroup(this);
    results->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
    for (int f : {2, 4}) {
        auto *a = add(QStringLiteral("useResult%1").arg(f), tr("Show the ×%1 Result").arg(f), {}, [this, f] { useResult(f); });
        a->setCheckable(true);
        results->addAction(a);
    }
    add(QStringLiteral("startOver"), tr("Discard the Model and Start &Over…"), {}, [this] { startOver(); });
    add(QStringLiteral("about"), tr("&About Inbetween Studio"), {}, [this] {
        QMessageBox::about(this, tr("About Inbetween Studio"),
                           tr("<b>Inbetween Studio</b> %1<br>Trains a network on one cut's own drawings and makes its "
                              "inbetweens (Yagi, 2017).").arg(QStringLiteral(IB_VERSION)));
    });
}

void MainWindow::createMenus()
{
    // Standard icons for the transport controls; the rest show their text.
    const std::pair<const char *, QStyle::StandardPixmap> icons[] = {
        {"open", QStyle::SP_DirOpenIcon},          {"first", QStyle::SP_MediaSkipBackward},
        {"previous", QStyle::SP_MediaSeekBackward}, {"play", QStyle::SP_MediaPlay},
        {"next", QStyle::SP_MediaSeekForward},     {"last", QStyle::SP_MediaSkipForward},
        {"loop", QStyle::SP_BrowserReload},        {"save", QStyle::SP_DialogSaveButton}};
    for (const auto &[name, pixmap] : icons)
        action(QLatin1String(name))->setIcon(style()->standardIcon(pixmap));

    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(action(QStringLiteral("open")));
    file->addAction(action(QStringLiteral("openProject")));
    file->addAction(action(QStringLiteral("openSample")));
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addAction(action(QStringLiteral("importXdts")));
    file->addAction(action(QStringLiteral("save")));
    file->addAction(action(QStringLiteral("export")));
    file->addAction(action(QStringLiteral("cancelExport")));
    file->addSeparator();
    file->addAction(action(QStringLiteral("preferences")));
    file->addAction(action(QStringLiteral("quit")));

    QMenu *view = menuBar()->addMenu(tr("&View"));
    for (const char *name : {"zoomIn", "zoomOut", "fit", "actualSize"})
        view->addAction(action(QLatin1String(name)));
    view->addSeparator();
    view->addAction(action(QStringLiteral("onion")));
    view->addAction(action(QStringLiteral("showGenerated")));
    view->addSeparator();
    view->addAction(action(QStringLiteral("checkerboard")));
    view->addAction(action(QStringLiteral("paper")));
    view->addAction(action(QStringLiteral("paperColor")));
    view->addSeparator();
    view->addAction(m_sheetDock->toggleViewAction());
    view->addAction(m_trainingDock->toggleViewAction());
    view->addAction(m_onionDock->toggleViewAction());

    QMenu *play = menuBar()->addMenu(tr("&Playback"));
    for (const char *name : {"play", "loop", "next", "previous", "nextDrawing", "previousDrawing", "first", "last"})
        play->addAction(action(QLatin1String(name)));

    QMenu *timing = menuBar()->addMenu(tr("&Timing"));
    for (int r = 1; r <= 3; ++r)
        timing->addAction(action(QStringLiteral("rhythm%1").arg(r)));
    timing->addSeparator();
    timing->addAction(action(QStringLiteral("markInbetween")));
    timing->addSeparator();
    timing->addAction(action(QStringLiteral("importXdts")));

    // Right-click on a cell: what can be written there.
    m_sheetView->setContextMenuPolicy(Qt::ActionsContextMenu);
    m_sheetView->addAction(action(QStringLiteral("markInbetween")));

    QMenu *model = menuBar()->addMenu(tr("&Inbetweens"));
    model->addAction(action(QStringLiteral("generate2")));
    model->addAction(action(QStringLiteral("generate4")));
    model->addAction(action(QStringLiteral("cancelGeneration")));
    model->addSeparator();
    model->addAction(action(QStringLiteral("useResult2")));
    model->addAction(action(QStringLiteral("useResult4")));
    model->addSeparator();
    model->addAction(action(QStringLiteral("startOver")));

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(action(QStringLiteral("about")));

    QToolBar *bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("MainToolBar"));
    bar->addAction(action(QStringLiteral("open")));
    bar->addSeparator();
    for (const char *name : {"first", "previous", "play", "next", "last", "loop"})
        bar->addAction(action(QLatin1String(name)));
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("onion")));
    bar->addAction(action(QStringLiteral("showGenerated")));
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("generate2")));
    bar->addAction(action(QStringLiteral("generate4")));
    bar->addAction(action(QStringLiteral("export")));
    bar->addSeparator();
    bar->addAction(action(QStringLiteral("fit")));
    bar->addAction(action(QStringLiteral("actualSize")));
}

// ---------------------------------------------------------------------------
// Opening cuts

QString MainWindow::findSampleCut(const QString &compiledPath)
{
    // Installed: <prefix>/bin/inbetween-studio next to <prefix>/share/inbetween-studio/sample_cut.
    const QString installed = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../share/inbetween-studio/sample_cut"));
    if (QFileInfo(installed).isDir())
        return QDir::cleanPath(installed);
    if (!compiledPath.isEmpty() && QFileInfo(compiledPath).isDir())
        return compiledPath;
#ifdef IB_SAMPLE_CUT_DIR
    const QString source = QStringLiteral(IB_SAMPLE_CUT_DIR);
    if (QFileInfo(source).isDir())
        return source;
#endif
    return {};
}

void MainWindow::openSampleCut()
{
    const QString path = m_options.samplePath.isEmpty() ? findSampleCut() : m_options.samplePath;
    if (path.isEmpty() || !QFileInfo(path).isDir()) {
        setStatus(tr("The sample cut is not installed (looked in share/inbetween-studio/sample_cut)"));
        if (m_options.interactive)
            QMessageBox::warning(this, tr("Open Sample Cut"), m_lastStatus);
        return;
    }
    startLoad([path] { return loadCutJob(path, {}, true, {}); }, QFileInfo(path).fileName());
}

void MainWindow::openPath(const QString &pathIn)
{
    const QString path = QFileInfo(pathIn).absoluteFilePath();
    const QFileInfo info(path);
    if (!info.exists()) {
        const QString message = tr("%1 does not exist").arg(pathIn);
        setStatus(message);
        Q_EMIT openFailed(message);
        return;
    }
    if (info.isFile() && info.suffix().compare(QLatin1String("xdts"), Qt::CaseInsensitive) == 0 && m_session.isOpen()) {
        importTimesheet(path);
        return;
    }
    if (info.isFile() && info.suffix().compare(QLatin1String("ibproj"), Qt::CaseInsensitive) == 0) {
        startLoad([path] { return loadCutJob({}, {}, false, path); }, info.fileName());
        return;
    }
    if (info.isFile() && isDrawingFile(path)) {
        openFiles({path});
        return;
    }
    const QString sample = findSampleCut(m_options.samplePath);
    const bool isSample = !sample.isEmpty() && QFileInfo(sample).canonicalFilePath() == info.canonicalFilePath();
    startLoad([path, isSample] { return loadCutJob(path, {}, isSample, {}); }, info.fileName());
}

void MainWindow::openFiles(const QStringList &files)
{
    QStringList drawings;
    for (const QString &f : files)
        if (isDrawingFile(f))
            drawings << QFileInfo(f).absoluteFilePath();
    if (drawings.isEmpty())
        return;
    if (drawings.size() == 1) {
        // One drawing stands for its folder.
        openPath(QFileInfo(drawings.front()).absolutePath());
        return;
    }
    const QString folder = QFileInfo(drawings.front()).absolutePath();
    startLoad([folder, drawings] { return loadCutJob(folder, drawings, false, {}); }, QFileInfo(folder).fileName());
}

void MainWindow::startLoad(std::function<LoadedCut()> job, const QString &what)
{
    if (m_loading) {
        setStatus(tr("Still opening the previous cut"));
        return;
    }
    if (m_training->running() || m_generation->running()) {
        const QString message = tr("Stop training and generation before opening another cut");
        setStatus(message);
        Q_EMIT openFailed(message);
        return;
    }
    setPlaying(false);
    if (m_session.isOpen())
        autosave();
    m_loading = true;
    setStatus(tr("Opening %1…").arg(what));
    QApplication::setOverrideCursor(Qt::BusyCursor);
    auto *watcher = new QFutureWatcher<LoadedCut>(this);
    connect(watcher, &QFutureWatcher<LoadedCut>::finished, this, [this, watcher] {
        QApplication::restoreOverrideCursor();
        m_loading = false;
        LoadedCut loaded = watcher->result();
        watcher->deleteLater();
        applyLoaded(std::move(loaded));
    });
    watcher->setFuture(QtConcurrent::run(std::move(job)));
}

void MainWindow::applyLoaded(LoadedCut loaded)
{
    if (!loaded.status.ok()) {
        const QString message = fromStd(loaded.status.message);
        setStatus(message);
        if (m_options.interactive)
            QMessageBox::warning(this, tr("Cannot open the cut"), message);
        Q_EMIT openFailed(message);
        return;
    }
    m_session = std::move(loaded.session);
    m_isSample = loaded.isSample;
    m_projectExists = loaded.fromProject;
    m_dirty = false;
    m_frame = 0;
    m_column = 0;
    m_cache->setLoader(m_session.loader());
    const cv::Size size = m_session.cut()->size();
    m_rhythmGroup->setEnabled(true);
    for (int r = 1; r <= 3; ++r)
        action(QStringLiteral("rhythm%1").arg(r))->setChecked(m_session.xdtsPath().isEmpty() && !m_session.sheet().hasTicks() && r == m_session.rhythm());

    m_trainingPanel->clearPlot();
    m_trainingPanel->showStatus(QString());
    if (loaded.checkpoint.valid) {
        m_trainingPanel->setResumableIteration(loaded.checkpoint.iteration);
        m_trainingPanel->setLossHistory(loaded.checkpoint.lossHistory);
        if (!loaded.checkpoint.preset.isEmpty())
            m_trainingPanel->setPreset(loaded.checkpoint.preset);
        m_trainingPanel->showStatus(withCorrectionUse(tr("A saved model (iteration %1) can be continued or used to generate").arg(loaded.checkpoint.iteration),
                                                      loaded.checkpoint.correctionUse));
    } else {
        m_trainingPanel->setResumableIteration(-1);
        if (!loaded.checkpoint.error.isEmpty() && QFileInfo::exists(m_session.checkpointPath))
            m_trainingPanel->showStatus(loaded.checkpoint.error, true);
    }
    const QString preset = m_session.trainingSettings.value(QStringLiteral("preset")).toString();
    if (!loaded.checkpoint.valid && !preset.isEmpty())
        m_trainingPanel->setPreset(preset);
    m_trainingPanel->setState(checkTrainable(*m_session.cut()).ok() ? TrainingPanel::State::Idle : TrainingPanel::State::NoCut);

    if (loaded.view)
        applyView(*loaded.view);
    refreshSheet();
    m_viewer->zoomToFit();
    showFrame();
    addRecent(loaded.path);
    updateTitle();
    updateActions();
    QStringList notes = loaded.notes;
    if (!loaded.projectNotice.isEmpty())
        notes.prepend(loaded.projectNotice);
    QString summary = tr("%1: %n drawing(s), %2×%3", "", m_session.drawingCount())
                          .arg(m_session.displayName()).arg(size.width).arg(size.height);
    if (!m_session.xdtsPath().isEmpty())
        summary += tr(", timing from %1").arg(QFileInfo(m_session.xdtsPath()).fileName());
    setStatus(notes.isEmpty() ? summary : summary + QStringLiteral(" — ") + notes.join(QStringLiteral("; ")));
    if (m_options.interactive && !loaded.projectNotice.isEmpty())
        QMessageBox::information(this, tr("Project restored from its backup"), loaded.projectNotice);
    Q_EMIT cutOpened();
}

void MainWindow::applyView(const QJsonObject &view)
{
    m_onion = onionFromJson(view.value(QStringLiteral("onion")).toObject(), m_onion);
    m_onionPanel->setOptions(m_onion);
    action(QStringLiteral("onion"))->setChecked(m_onion.enabled);
    m_showGenerated = view.value(QStringLiteral("showGenerated")).toBool(m_showGenerated);
    action(QStringLiteral("showGenerated"))->setChecked(m_showGenerated);
    m_loop = view.value(QStringLiteral("loop")).toBool(m_loop);
    action(QStringLiteral("loop"))->setChecked(m_loop);
    const QString background = view.value(QStringLiteral("background")).toString();
    if (background == QLatin1String("checkerboard"))
        m_background = Viewer::Background::Checkerboard;
    else if (background == QLatin1String("paper"))
        m_background = Viewer::Background::Paper;
    const QColor paper(view.value(QStringLiteral("paper")).toString());
    if (paper.isValid())
        m_paper = paper;
    m_viewer->setBackground(m_background, m_paper);
    action(m_background == Viewer::Background::Checkerboard ? QStringLiteral("checkerboard") : QStringLiteral("paper"))->setChecked(true);
    // The embedded sheet is the timing; the rhythm only labels the menu.
    const int rhythm = view.value(QStringLiteral("rhythm")).toInt(0);
    if (rhythm >= 1 && rhythm <= 3)
        m_session.noteRhythm(rhythm);
    for (int r = 1; r <= 3; ++r)
        action(QStringLiteral("rhythm%1").arg(r))->setChecked(m_session.xdtsPath().isEmpty() && !m_session.sheet().hasTicks() && r == m_session.rhythm());
    const QString device = view.value(QStringLiteral("device")).toString();
    if (!device.isEmpty())
        m_trainingPanel->setDevice(device);
    if (view.contains(QStringLiteral("budgetMinutes")))
        m_trainingPanel->setBudgetMinutes(view.value(QStringLiteral("budgetMinutes")).toInt());
    if (view.contains(QStringLiteral("targetIterations")))
        m_trainingPanel->setTargetIterations(qint64(view.value(QStringLiteral("targetIterations")).toDouble()));
    const QString preset = view.value(QStringLiteral("preset")).toString();
    if (!preset.isEmpty() && m_trainingPanel->startButton()->text() == tr("Start"))
        m_trainingPanel->setPreset(preset);
    m_column = std::max(0, view.value(QStringLiteral("column")).toInt(0));
    m_frame = std::max(0, view.value(QStringLiteral("frame")).toInt(0));
}

QJsonObject MainWindow::viewState() const
{
    QJsonObject v;
    v[QStringLiteral("onion")] = onionToJson(m_onion);
    v[QStringLiteral("showGenerated")] = m_showGenerated;
    v[QStringLiteral("loop")] = m_loop;
    v[QStringLiteral("background")] = m_background == Viewer::Background::Checkerboard ? QStringLiteral("checkerboard") : QStringLiteral("paper");
    v[QStringLiteral("paper")] = m_paper.name();
    v[QStringLiteral("rhythm")] = m_session.rhythm();
    v[QStringLiteral("device")] = m_trainingPanel->device();
    v[QStringLiteral("preset")] = m_trainingPanel->preset();
    v[QStringLiteral("budgetMinutes")] = m_trainingPanel->budgetMinutes();
    v[QStringLiteral("targetIterations")] = double(m_trainingPanel->targetIterations());
    v[QStringLiteral("column")] = m_column;
    v[QStringLiteral("frame")] = m_frame;
    return v;
}

void MainWindow::importTimesheet(const QString &path)
{
    if (!m_session.isOpen())
        return;
    auto sheet = readXdts(path.toStdString());
    if (!sheet.ok()) {
        setStatus(fromStd(sheet.status().message));
        if (m_options.interactive)
            QMessageBox::warning(this, tr("Cannot read the timesheet"), m_lastStatus);
        return;
    }
    replaceTiming(std::move(*sheet), path);
    setStatus(tr("Timing from %1").arg(QFileInfo(path).fileName()));
}

void MainWindow::replaceTiming(Timesheet sheet, const QString &xdtsPath)
{
    m_session.setSheet(std::move(sheet), xdtsPath);
    m_session.setGeneration(m_session.factor(), m_session.generatedFolder());
    for (QAction *a : m_rhythmGroup->actions())
        a->setChecked(false);
    refreshSheet();
    showFrame();
    markDirty();
    m_projectExists = true;
}

void MainWindow::setRhythm(int framesPerDrawing)
{
    if (!m_session.isOpen())
        return;
    const bool fromFile = !m_session.xdtsPath().isEmpty();
    if ((fromFile || m_session.sheet().hasTicks()) && m_options.interactive
        && QMessageBox::question(this, tr("Replace the timing?"),
                                 fromFile ? tr("The timing comes from %1. Replace it by one drawing every %n frame(s)?", "", framesPerDrawing)
                                                .arg(QFileInfo(m_session.xdtsPath()).fileName())
                                          : tr("The sheet has ○ marks. Replace it by one drawing every %n frame(s), without marks?", "",
                                               framesPerDrawing))
               != QMessageBox::Yes) {
        for (int r = 1; r <= 3; ++r)
            action(QStringLiteral("rhythm%1").arg(r))->setChecked(false);
        return;
    }
    m_session.setRhythm(framesPerDrawing);
    m_session.setGeneration(m_session.factor(), m_session.generatedFolder());
    action(QStringLiteral("rhythm%1").arg(std::clamp(framesPerDrawing, 1, 3)))->setChecked(true);
    refreshSheet();
    showFrame();
    markDirty();
}

void MainWindow::markInbetweenHere()
{
    if (!m_session.isOpen() || m_generation->running())
        return;
    if (&m_session.displaySheet(m_showGenerated) != &m_session.sheet()) {
        setStatus(tr("Marks go on the drawings' timing: turn off Show Generated first"));
        return;
    }
    Timesheet sheet = m_session.sheet();
    const Status toggled = toggleInbetweenMark(sheet, m_column, m_frame);
    if (!toggled.ok()) {
        setStatus(fromStd(toggled.message));
        return;
    }
    const Cell &cell = sheet.columns[size_t(m_column)].cells[size_t(m_frame)];
    QString message;
    if (cell.mark == CellMark::Tick1) {
        const Result<MarkTarget> target = inbetweenMarkTarget(sheet, m_column, m_frame);
        const QString fraction = target->fraction < 0.5 ? QStringLiteral("¼") : target->fraction > 0.5 ? QStringLiteral("¾") : QStringLiteral("½");
        int marks = 0;
        for (const Column &column : sheet.columns)
            for (const Cell &c : column.cells)
                marks += c.mark == CellMark::Tick1 ? 1 : 0;
        message = tr("○ at frame %1: the inbetween %2 of the way from %3 to %4. Inbetweens now go only where the sheet has ○ "
                     "(%n mark(s)).", "", marks)
                      .arg(sheetRowNumber(m_frame))
                      .arg(fraction, fromStd(target->from), fromStd(target->to));
    } else {
        message = sheet.hasTicks() ? tr("○ taken away at frame %1.").arg(sheetRowNumber(m_frame))
                                   : tr("○ taken away at frame %1. No ○ left: inbetweens go between every two drawings again.")
                                         .arg(sheetRowNumber(m_frame));
    }
    if (!m_session.xdtsPath().isEmpty())
        message += QLatin1Char(' ') + tr("The timing is kept in the project from now on; %1 is left as it was.")
                                          .arg(QFileInfo(m_session.xdtsPath()).fileName());
    replaceTiming(std::move(sheet), {});
    setStatus(message);
}

void MainWindow::addRecent(const QString &path)
{
    if (!m_options.useSettings || path.isEmpty() || m_isSample)
        return;
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentCuts")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > 10)
        recent.removeLast();
    settings.setValue(QStringLiteral("recentCuts"), recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = m_options.useSettings ? QSettings().value(QStringLiteral("recentCuts")).toStringList() : QStringList();
    int n = 0;
    for (const QString &path : recent) {
        if (!QFileInfo::exists(path))
            continue;
        ++n;
        QAction *a = m_recentMenu->addAction(QStringLiteral("&%1 %2").arg(n % 10).arg(QDir::toNativeSeparators(path)));
        connect(a, &QAction::triggered, this, [this, path] { openPath(path); });
    }
    if (n == 0) {
        m_recentMenu->addAction(tr("No recent cuts"))->setEnabled(false);
    } else {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(tr("Clear the List"), this, [this] {
            QSettings().remove(QStringLiteral("recentCuts"));
            rebuildRecentMenu();
        });
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (!event->mimeData()->hasUrls())
        return;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile()) {
            event->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent *event)
{
    QStringList paths;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    if (paths.isEmpty())
        return;
    event->acceptProposedAction();
    if (paths.size() == 1) {
        openPath(paths.front());
        return;
    }
    openFiles(paths);
}

// ---------------------------------------------------------------------------
// Showing frames

void MainWindow::refreshSheet()
{
    const Timesheet &sheet = m_session.isOpen() ? m_session.displaySheet(m_showGenerated) : Timesheet{};
    m_column = std::clamp(m_column, 0, std::max(0, int(sheet.columns.size()) - 1));
    m_frame = std::clamp(m_frame, 0, std::max(0, sheet.duration - 1));
    m_exposures = sheet.columns.empty() ? std::vector<Exposure>{} : sheet.columns[size_t(m_column)].exposures();
    m_sheetView->setSheet(sheet);
    m_sheetView->setActiveColumn(m_column);
    m_sheetView->setCurrentFrame(m_frame);
    if (m_session.isOpen())
        m_playTimer.setInterval(std::max(1, 1000 / std::max(1, sheet.fps)));
}

FrameRequest MainWindow::requestForFrame(int frame) const
{
    FrameRequest r;
    if (!m_session.isOpen() || m_exposures.empty())
        return r;
    const Timesheet &sheet = m_session.displaySheet(m_showGenerated);
    if (sheet.columns.empty())
        return r;
    // The exposure holding the frame (exposures are in order).
    auto it = std::upper_bound(m_exposures.begin(), m_exposures.end(), frame,
                               [](int f, const Exposure &e) { return f < e.first; });
    const int e = int(it - m_exposures.begin()) - 1;
    if (e < 0)
        return r;
    auto usable = [this](const Cell &cell) -> QString {
        const QString key = m_session.keyForCell(cell);
        if (key.isEmpty() || key.startsWith(QLatin1String("missing:")))
            return {};
        if (!m_session.isAvailable(key)) // not generated yet: show what it follows
            return m_session.keyForCell(Cell::ofDrawing(cell.from));
        return key;
    };
    r.key = usable(m_exposures[size_t(e)].cell);
    const bool playingWithout = isPlaying() && !m_onion.showWhilePlaying;
    const bool onion = m_onion.enabled && !playingWithout;
    if (onion) {
        // Neighbouring drawings, skipping empty cels and repeats of the current one.
        QString last = r.key;
        for (int i = e - 1; i >= 0 && int(r.previous.size()) < m_onion.effectivePrevious(); --i) {
            const QString k = usable(m_exposures[size_t(i)].cell);
            if (!k.isEmpty() && k != last && k != r.key) {
                r.previous.push_back(k);
                last = k;
            }
        }
        last = r.key;
        for (int i = e + 1; i < int(m_exposures.size()) && int(r.next.size()) < m_onion.effectiveNext(); ++i) {
            const QString k = usable(m_exposures[size_t(i)].cell);
            if (!k.isEmpty() && k != last && k != r.key) {
                r.next.push_back(k);
                last = k;
            }
        }
    }
    r.onion = m_onion;
    r.paper = m_background == Viewer::Background::Checkerboard ? QColor(255, 255, 255, 0) : m_paper;
    // Compositing also makes the paper transparent on the checkerboard, or
    // gives it the paper colour.
    r.composite = !r.previous.empty() || !r.next.empty() || r.paper != QColor(Qt::white);
    r.scale = m_viewer->displayScale();
    return r;
}

void MainWindow::showFrame()
{
    if (!m_session.isOpen()) {
        m_viewer->setImage({});
        return;
    }
    const Timesheet &sheet = m_session.displaySheet(m_showGenerated);
    const Cell &cell = sheet.columns.empty() ? Cell() : sheet.columns[size_t(m_column)].at(m_frame);
    const FrameRequest request = requestForFrame(m_frame);
    QImage image;
    if (!request.key.isEmpty())
        image = m_cache->get(request);
    m_shownKey = request.displayKey();
    QString caption = QStringLiteral("%1  %2").arg(sheetRowNumber(m_frame)).arg(fromStd(frameLabel(m_frame, sheet.fps)));
    const QString key = m_session.keyForCell(cell);
    if (cell.isEmpty()) {
        caption += tr("  ·  empty cel");
    } else {
        caption += QStringLiteral("  ·  %1").arg(fromStd(cell.drawing));
        if (cell.isGenerated())
            caption += m_session.isAvailable(key) ? tr("  (generated, %1 → %2)").arg(fromStd(cell.from), fromStd(cell.to))
                                                  : tr("  (not generated yet)");
        else if (key.startsWith(QLatin1String("missing:")))
            caption += tr("  (no such drawing in the cut)");
    }
    if (image.isNull()) {
        // An empty cel or a drawing that is not there: paper.
        const cv::Size cutSize = m_session.cut()->size();
        image = QImage(scaledSize(QSize(cutSize.width, cutSize.height), request.scale), QImage::Format_ARGB32_Premultiplied);
        image.fill(request.paper);
    }
    const cv::Size full = m_session.cut()->size();
    m_viewer->setImage(image, QSize(full.width, full.height));
    m_viewer->setCaption(caption);
    m_sheetView->setCurrentFrame(m_frame);
    updateFrameStatus();
    schedulePrefetch();
    Q_EMIT frameShown(m_frame);
}

void MainWindow::schedulePrefetch()
{
    if (!m_session.isOpen())
        return;
    const cv::Size size = m_session.cut()->size();
    const qint64 frameBytes = std::max<qint64>(1, qint64(size.width) * size.height * 4);
    // Budget: the composites and their raw drawings share it.
    const bool onion = m_onion.enabled;
    const qint64 perFrame = frameBytes * (onion ? 2 : 1);
    const int fit = int(std::max<qint64>(0, m_cache->budget() / perFrame - 2));
    const int ahead = std::min(isPlaying() ? 36 : 16, fit * 2 / 3);
    const int behind = std::min(8, fit / 3);
    std::vector<FrameRequest> requests;
    std::set<QString> seen{requestForFrame(m_frame).displayKey()};
    auto want = [&](int f) {
        if (f < 0 || f >= frameCount())
            return;
        FrameRequest r = requestForFrame(f);
        if (r.key.isEmpty() || !seen.insert(r.displayKey()).second)
            return;
        requests.push_back(std::move(r));
    };
    // Nearest first, ahead before behind.
    for (int d = 1; d <= std::max(ahead, behind); ++d) {
        if (d <= ahead)
            want(m_loop && frameCount() > 0 ? (m_frame + d) % frameCount() : m_frame + d);
        if (d <= behind && !isPlaying())
            want(m_frame - d);
    }
    m_cache->prefetch(std::move(requests));
}

void MainWindow::setCurrentFrame(int frame)
{
    const int count = frameCount();
    if (count == 0)
        return;
    frame = std::clamp(frame, 0, count - 1);
    if (frame == m_frame && !m_viewer->image().isNull())
        return;
    m_frame = frame;
    showFrame();
}

void MainWindow::stepFrames(int delta)
{
    const int count = frameCount();
    if (count == 0)
        return;
    setPlaying(false);
    int f = m_frame + delta;
    if (m_loop)
        f = ((f % count) + count) % count;
    setCurrentFrame(f);
}

void MainWindow::stepDrawings(int delta)
{
    if (m_exposures.empty())
        return;
    setPlaying(false);
    auto it = std::upper_bound(m_exposures.begin(), m_exposures.end(), m_frame, [](int f, const Exposure &e) { return f < e.first; });
    int e = int(it - m_exposures.begin()) - 1 + delta;
    e = std::clamp(e, 0, int(m_exposures.size()) - 1);
    setCurrentFrame(m_exposures[size_t(e)].first);
}

void MainWindow::goToFirstFrame()
{
    setPlaying(false);
    setCurrentFrame(0);
}

void MainWindow::goToLastFrame()
{
    setPlaying(false);
    setCurrentFrame(frameCount() - 1);
}

void MainWindow::togglePlayback() { setPlaying(!isPlaying()); }

void MainWindow::setPlaying(bool playing)
{
    if (playing == isPlaying())
        return;
    if (playing && frameCount() < 2)
        return;
    if (playing) {
        if (!m_loop && m_frame >= frameCount() - 1)
            m_frame = 0;
        m_playStartFrame = m_frame;
        m_playClock.start();
        m_playTimer.start();
    } else {
        m_playTimer.stop();
    }
    action(QStringLiteral("play"))->setText(playing ? tr("&Stop") : tr("&Play"));
    action(QStringLiteral("play"))->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaStop : QStyle::SP_MediaPlay));
    showFrame(); // the onion skin may differ while playing
}

void MainWindow::playTick()
{
    const int count = frameCount();
    if (count == 0) {
        setPlaying(false);
        return;
    }
    // Frames follow the clock, so a slow frame is skipped rather than
    // slowing the cut down.
    const int fps = std::max(1, m_session.displaySheet(m_showGenerated).fps);
    const qint64 elapsedFrames = m_playClock.elapsed() * fps / 1000;
    qint64 f = m_playStartFrame + elapsedFrames;
    if (f >= count) {
        if (!m_loop) {
            m_frame = count - 1;
            setPlaying(false);
            return;
        }
        f %= count;
    }
    if (int(f) != m_frame) {
        m_frame = int(f);
        showFrame();
    }
}

void MainWindow::setOnionSkin(const OnionSkinOptions &options)
{
    m_onion = options;
    if (m_onionPanel->options() != options)
        m_onionPanel->setOptions(options);
    action(QStringLiteral("onion"))->setChecked(options.enabled);
    if (m_options.useSettings)
        QSettings().setValue(QStringLiteral("view/onion"), onionToJson(options));
    showFrame();
    markDirty();
}

void MainWindow::setShowGenerated(bool show)
{
    if (show == m_showGenerated)
        return;
    // Keep the same moment of the cut: the generated sheet has more frames.
    std::string drawing;
    if (m_session.isOpen()) {
        const Timesheet &before = m_session.displaySheet(m_showGenerated);
        if (!before.columns.empty()) {
            const Cell &c = before.columns[size_t(m_column)].at(m_frame);
            drawing = c.isGenerated() ? c.from : c.drawing;
        }
    }
    m_showGenerated = show;
    action(QStringLiteral("showGenerated"))->setChecked(show);
    if (m_session.isOpen() && !drawing.empty()) {
        const Timesheet &after = m_session.displaySheet(m_showGenerated);
        if (m_column < int(after.columns.size())) {
            const Column &col = after.columns[size_t(m_column)];
            for (int f = 0; f < after.duration; ++f)
                if (!col.at(f).isGenerated() && col.at(f).drawing == drawing) {
                    m_frame = f;
                    break;
                }
        }
    }
    refreshSheet();
    showFrame();
    markDirty();
}

void MainWindow::setActiveColumn(int column)
{
    m_column = column;
    refreshSheet();
    showFrame();
}

void MainWindow::setBackground(Viewer::Background background)
{
    m_background = background;
    m_viewer->setBackground(m_background, m_paper);
    if (m_options.useSettings)
        QSettings().setValue(QStringLiteral("view/background"),
                             background == Viewer::Background::Checkerboard ? QStringLiteral("checkerboard") : QStringLiteral("paper"));
    showFrame();
    markDirty();
}

void MainWindow::choosePaperColor()
{
    const QColor c = QColorDialog::getColor(m_paper, this, tr("Paper colour"));
    if (!c.isValid())
        return;
    m_paper = c;
    if (m_options.useSettings)
        QSettings().setValue(QStringLiteral("view/paper"), c.name());
    setBackground(Viewer::Background::Paper);
    action(QStringLiteral("paper"))->setChecked(true);
}

void MainWindow::updateFrameStatus()
{
    if (!m_session.isOpen()) {
        m_frameLabel->setText(tr("No cut"));
        return;
    }
    const Timesheet &sheet = m_session.displaySheet(m_showGenerated);
    m_frameLabel->setText(tr("frame %1 of %2 (%3) · %4 fps · cache %5 MiB")
                              .arg(m_frame + 1)
                              .arg(sheet.duration)
                              .arg(fromStd(durationLabel(sheet.duration, sheet.fps)))
                              .arg(sheet.fps)
                              .arg(m_cache->usedBytes() >> 20));
}

void MainWindow::setStatus(const QString &text, int timeoutMs)
{
    m_lastStatus = text;
    m_statusLine->showText(text, timeoutMs);
}

void MainWindow::updateTitle()
{
    if (!m_session.isOpen()) {
        setWindowTitle(tr("Inbetween Studio"));
        return;
    }
    setWindowTitle(tr("%1 — Inbetween Studio").arg(m_session.displayName()));
}

bool MainWindow::hasModel() const { return m_session.isOpen() && QFileInfo::exists(m_session.checkpointPath); }

void MainWindow::updateActions()
{
    const bool open = m_session.isOpen();
    const bool busy = m_generation->running();
    for (const char *name : {"save", "export", "importXdts", "play", "next", "previous", "nextDrawing", "previousDrawing", "first", "last"})
        action(QLatin1String(name))->setEnabled(open);
    for (int r = 1; r <= 3; ++r)
        action(QStringLiteral("rhythm%1").arg(r))->setEnabled(open && !busy);
    action(QStringLiteral("markInbetween"))->setEnabled(open && !busy);
    action(QStringLiteral("generate2"))->setEnabled(open && !busy);
    action(QStringLiteral("generate4"))->setEnabled(open && !busy);
    action(QStringLiteral("cancelGeneration"))->setEnabled(busy);
    action(QStringLiteral("cancelExport"))->setEnabled(m_export->running());
    for (int f : {2, 4}) {
        QAction *a = action(QStringLiteral("useResult%1").arg(f));
        // Any frame of that run (a marked sheet's run may not write 0001.png);
        // the first match is enough.
        const QString result = resultFolder(f);
        a->setEnabled(open && !busy
                      && (QDirIterator(result, {QStringLiteral("*.png")}, QDir::Files).hasNext() || QDir(result).exists(QStringLiteral("extra"))));
        a->setChecked(open && m_session.factor() == f);
    }
    action(QStringLiteral("startOver"))->setEnabled(open && hasModel() && !m_training->running() && !busy);
    const QString how = !open ? tr("Open a cut first")
                        : hasModel() ? tr("With the model trained on this cut")
                                     : tr("No model yet: the drawings moved along optical flow (training adds the network's correction)");
    for (const char *name : {"generate2", "generate4"})
        action(QLatin1String(name))->setToolTip(action(QLatin1String(name))->text().remove(QLatin1Char('&')) + QStringLiteral(" — ") + how);
}

// ---------------------------------------------------------------------------
// Training

void MainWindow::startTraining()
{
    if (!m_session.isOpen() || m_training->running())
        return;
    const Status trainable = checkTrainable(*m_session.cut());
    if (!trainable.ok()) {
        m_trainingPanel->showStatus(fromStd(trainable.message), true);
        return;
    }
    QDir().mkpath(m_session.dataFolder);
    TrainingJob job;
    job.drawings = std::make_shared<const std::vector<cv::Mat>>(m_session.cut()->drawings);
    job.preset = m_trainingPanel->preset();
    job.device = m_trainingPanel->device();
    job.checkpointPath = m_session.checkpointPath;
    job.resume = QFileInfo::exists(m_session.checkpointPath);
    job.startFrom = m_trainingPanel->startFromModel();
    job.shippedStart = !m_trainingPanel->randomWeights();
    job.maxSeconds = m_trainingPanel->budgetMinutes() * 60.0;
    job.targetIterations = m_trainingPanel->targetIterations();
    // A preview is a full-size forward pass: less often on large drawings.
    const cv::Size size = m_session.cut()->size();
    job.previewIntervalSeconds = double(size.area()) > 0.5e6 ? 10.0 : 3.0;
    if (auto settings = presetSettings(job.preset.toStdString()))
        m_session.trainingSettings = settings->toJson();
    if (!job.resume)
        m_trainingPanel->clearPlot();
    if (!m_training->start(job))
        return; // finished() reports why
    m_trainingPanel->setState(TrainingPanel::State::Running);
    m_trainingPanel->showStatus(job.resume ? tr("Continuing the saved model…") : tr("Training started"));
    m_projectExists = true;
    markDirty();
    autosave();
    updateActions();
}

void MainWindow::pauseTraining()
{
    m_training->pause();
    m_trainingPanel->setState(TrainingPanel::State::Paused);
}

void MainWindow::resumeTraining()
{
    m_training->resume();
    m_trainingPanel->setState(TrainingPanel::State::Running);
}

void MainWindow::stopTraining()
{
    if (!m_training->running())
        return;
    m_training->stop();
    m_trainingPanel->setState(TrainingPanel::State::Stopping);
}

void MainWindow::onTrainingProgress(const TrainingUpdate &update)
{
    m_trainingPanel->showProgress(update);
}

void MainWindow::onTrainingFinished(const TrainingOutcome &outcome)
{
    m_trainingPanel->setState(m_session.isOpen() ? TrainingPanel::State::Idle : TrainingPanel::State::NoCut);
    const bool saved = QFileInfo::exists(m_session.checkpointPath);
    if (saved)
        m_trainingPanel->setResumableIteration(outcome.iteration);
    // The saved model says whether its correction passed the check; read
    // once per run, not per checkpoint (the file holds the optimizer too).
    const QString correctionUse = saved ? TrainingWorker::readCheckpoint(m_session.checkpointPath).correctionUse : QString();
    switch (outcome.kind) {
    case TrainingOutcome::Kind::Finished:
        m_trainingPanel->showStatus(withCorrectionUse(tr("Training finished at iteration %1; the model is saved").arg(outcome.iteration), correctionUse));
        break;
    case TrainingOutcome::Kind::Stopped:
        m_trainingPanel->showStatus(withCorrectionUse(tr("Training stopped at iteration %1; the model is saved (Continue picks it up)").arg(outcome.iteration),
                                                      correctionUse));
        break;
    case TrainingOutcome::Kind::Failed:
        m_trainingPanel->showStatus(outcome.message, true);
        setStatus(outcome.message);
        break;
    }
    markDirty();
    autosave();
    updateActions();
    Q_EMIT trainingFinished(outcome);
    closeIfIdle();
}

void MainWindow::startOver()
{
    if (!hasModel() || m_training->running())
        return;
    if (m_options.interactive
        && QMessageBox::question(this, tr("Start over?"), tr("Delete the trained model of this cut? Generated frames stay until you generate again."))
               != QMessageBox::Yes)
        return;
    QFile::remove(m_session.checkpointPath);
    QFile::remove(m_session.checkpointPath + QStringLiteral(".prev"));
    m_trainingPanel->setResumableIteration(-1);
    m_trainingPanel->clearPlot();
    m_trainingPanel->showStatus(tr("The model was deleted; Start trains a new one"));
    m_trainingPanel->setState(TrainingPanel::State::Idle);
    markDirty();
    updateActions();
}

// ---------------------------------------------------------------------------
// Generation

void MainWindow::generate(int factor)
{
    if (!m_session.isOpen() || m_generation->running())
        return;
    if (m_session.drawingCount() < 2) {
        setStatus(tr("Generating inbetweens needs at least 2 drawings"));
        return;
    }
    const QString folder = resultFolder(factor);
    QDir().mkpath(folder);
    CutSession &s = m_session;
    // A new run: frames of an earlier one count as missing until replaced.
    s.setGeneration(factor, folder);
    s.clearAvailability();
    m_cache->setLoader(s.loader());
    GenerationJob job;
    job.cut = s.cut();
    // Without a model, the drawings moved along the cut's motion: what the
    // aligned presets give when their correction is not used, in seconds.
    const bool fromModel = hasModel();
    if (fromModel)
        job.checkpointPath = s.checkpointPath;
    job.device = m_trainingPanel->device();
    job.factor = factor;
    job.outputFolder = folder;
    job.wholeSequence = s.generatesWholeSequence();
    if (!job.wholeSequence) // the folder no longer holds one complete sequence
        QFile::remove(QDir(folder).filePath(QStringLiteral("frames.json")));
    for (const SheetInbetween &e : s.extraInbetweens()) {
        GenerationExtra x;
        x.need = e;
        for (int q : e.quarters) {
            const QString key = CutSession::generatedKey(e.from, e.to, q);
            x.keys.push_back(key);
            x.files.push_back(s.fileForKey(key));
        }
        job.extras.push_back(std::move(x));
    }
    if (!m_generation->start(job))
        return;
    m_jobProgress->setVisible(true);
    m_jobProgress->setRange(0, 0);
    m_jobProgress->setFormat(tr("Generating…"));
    if (!m_showGenerated)
        setShowGenerated(true);
    else {
        refreshSheet();
        showFrame();
    }
    m_projectExists = true;
    markDirty();
    updateActions();
    if (fromModel)
        setStatus(tr("Generating ×%1 with the model saved at %2").arg(factor).arg(QFileInfo(s.checkpointPath).lastModified().toString(Qt::TextDate)));
    else
        setStatus(tr("Generating ×%1 from motion alone (no model yet): the drawings moved along optical flow").arg(factor));
}

void MainWindow::cancelGeneration() { m_generation->cancel(); }

// Stops after the frame being written; the files of an earlier export to
// the same place stay as they were (core/export writes temporary names).
void MainWindow::cancelExport() { m_export->cancel(); }

QString MainWindow::resultFolder(int factor) const
{
    return m_session.isOpen() ? QDir(m_session.dataFolder).filePath(QStringLiteral("generated_x%1").arg(factor)) : QString();
}

void MainWindow::useResult(int factor)
{
    if (!m_session.isOpen() || m_generation->running() || factor == m_session.factor())
        return;
    m_session.setGeneration(factor, resultFolder(factor));
    m_cache->setLoader(m_session.loader());
    if (!m_showGenerated)
        setShowGenerated(true);
    refreshSheet();
    showFrame();
    markDirty();
    updateActions();
    setStatus(tr("Showing the ×%1 result (%n generated frame(s))", "", m_session.availableGeneratedCount()).arg(factor));
}

void MainWindow::onGeneratedFrame(const QString &key, const QImage &image)
{
    if (!m_session.isGeneratedKey(key))
        return;
    m_session.markAvailable(key);
    m_cache->insert(key, image);
    m_sheetView->viewport()->update();
    // Repaint when the frame on screen (or its onion skin) uses it.
    const FrameRequest now = requestForFrame(m_frame);
    const bool uses = now.key == key || std::count(now.previous.begin(), now.previous.end(), key)
                      || std::count(now.next.begin(), now.next.end(), key);
    const Timesheet &sheet = m_session.displaySheet(m_showGenerated);
    const bool fallback = !sheet.columns.empty() && m_session.keyForCell(sheet.columns[size_t(m_column)].at(m_frame)) == key;
    if (uses || fallback || !isPlaying())
        showFrame();
}

void MainWindow::onGenerationFinished(const GenerationOutcome &outcome)
{
    m_jobProgress->setVisible(false);
    switch (outcome.kind) {
    case GenerationOutcome::Kind::Finished:
        if (outcome.framesDone == 0 && outcome.inbetweensDone > 0)
            setStatus(tr("Generated the %n inbetween(s) the ○ marks ask for %1, in %2", "", outcome.inbetweensDone)
                          .arg(outcome.method.isEmpty() ? tr("with the cut's model") : outcome.method,
                               QDir::toNativeSeparators(outcome.outputFolder)));
        else if (outcome.method.isEmpty())
            setStatus(tr("Generated ×%1: %n frame(s) in %2", "", outcome.framesDone).arg(outcome.factor).arg(QDir::toNativeSeparators(outcome.outputFolder)));
        else
            setStatus(tr("Generated ×%1 %3: %n frame(s) in %2", "", outcome.framesDone)
                          .arg(outcome.factor)
                          .arg(QDir::toNativeSeparators(outcome.outputFolder), outcome.method));
        break;
    case GenerationOutcome::Kind::Cancelled:
        setStatus(outcome.message.isEmpty() ? tr("Generation cancelled") : outcome.message);
        break;
    case GenerationOutcome::Kind::Failed:
        setStatus(outcome.message);
        if (m_options.interactive && !m_closeWhenIdle)
            QMessageBox::warning(this, tr("Generation failed"), outcome.message);
        break;
    }
    m_sheetView->viewport()->update();
    showFrame();
    markDirty();
    autosave();
    updateActions();
    Q_EMIT generationFinished(outcome);
    closeIfIdle();
}

// ---------------------------------------------------------------------------
// Export

void MainWindow::showExportDialog()
{
    if (!m_session.isOpen())
        return;
    static int mp4State = -1; // the check writes a tiny file: do it once
    static QString mp4Why;
    if (mp4State < 0) {
        std::string why;
        mp4State = mp4ExportAvailable(&why) ? 1 : 0;
        mp4Why = QString::fromStdString(why);
    }
    const ExportChoice initial = suggestedExport();
    const Timesheet *result = m_session.resultSheet();
    const bool hasGenerated = result && m_session.availableGeneratedCount() > 0;
    const int frames = std::max(m_session.sheet().duration, result ? result->duration : 0);
    const Timesheet &shown = m_session.sheet();
    const Column *shownColumn = columnNearest(shown, m_column);
    const QString columnName = shownColumn ? QString::fromStdString(shownColumn->name) : QString();
    ExportDialog dialog(initial, frames, hasGenerated, mp4State == 1, mp4Why, m_session.factor(), columnName, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    startExport(dialog.choice());
}

ExportChoice MainWindow::suggestedExport() const
{
    ExportChoice choice = m_lastExport;
    if (m_session.isOpen()) {
        if (choice.destination.isEmpty() || m_lastExportCut != m_session.folder()) {
            // This cut's export folder, or a file of the kind's type there.
            const QString suffix = ExportDialog::fileSuffixFor(choice.kind);
            choice.destination = QDir(m_session.dataFolder).filePath(suffix.isEmpty() ? QStringLiteral("export")
                                                                                      : QStringLiteral("export.") + suffix);
        }
        choice.fps = m_session.sheet().fps;
    }
    return choice;
}

namespace {
// Files an export would write over: its images (or its one file) and its
// timesheet, where they exist already.
QStringList filesReplacedBy(const ExportJob &job)
{
    QStringList existing;
    std::vector<std::filesystem::path> planned;
    if (job.writeImages)
        planned = plannedExportFiles(job.frames, job.settings);
    if (!job.xdtsPath.isEmpty())
        planned.push_back(job.xdtsPath.toStdString());
    std::error_code ec;
    for (const auto &file : planned)
        if (std::filesystem::exists(file, ec))
            existing.push_back(QString::fromStdString(file.string()));
    return existing;
}
} // namespace

bool MainWindow::startExport(const ExportChoice &choice)
{
    auto fail = [this](const QString &message) {
        setStatus(message);
        if (m_options.interactive)
            QMessageBox::warning(this, tr("Cannot export"), message);
        ExportOutcome o;
        o.message = message;
        Q_EMIT exportFinished(o);
        return false;
    };
    if (!m_session.isOpen())
        return fail(tr("Open a cut first"));
    if (m_export->running())
        return fail(tr("An export is already running"));
    if (choice.destination.isEmpty())
        return fail(tr("Choose where to export"));
    const bool useResult = choice.includeGenerated && m_session.resultSheet();
    const Timesheet &sheet = useResult ? *m_session.resultSheet() : m_session.sheet();
    const Column *column = columnNearest(sheet, m_column);
    if (!column)
        return fail(tr("The timesheet has no columns"));

    ExportJob job;
    job.writeImages = choice.kind != ExportChoice::Kind::XdtsOnly;
    if (job.writeImages) {
        auto frames = framesOfSheetColumn(*m_session.cut(), m_session.ids(), *column, sheet.duration,
                                          m_session.generatedFolder().toStdString(), m_session.factor(), choice.followTiming);
        if (!frames.ok()) {
            // The shared message suits the command line; here there is one
            // more way out, the dialog's own check box, worth naming only
            // if the cut's own sheet would export.
            QString message = QString::fromStdString(frames.status().message);
            const auto originalsOnly = [&] {
                const Timesheet &own = m_session.sheet();
                const Column *ownColumn = columnNearest(own, m_column);
                if (!ownColumn)
                    return false;
                return framesOfSheetColumn(*m_session.cut(), m_session.ids(), *ownColumn, own.duration,
                                           m_session.generatedFolder().toStdString(), m_session.factor(), choice.followTiming)
                    .ok();
            };
            if (useResult && originalsOnly())
                message += QLatin1Char('\n') + tr("Or export without the generated inbetweens (untick \"Include the generated inbetweens\").");
            return fail(message);
        }
        job.frames = std::move(*frames);
        ExportSettings &st = job.settings;
        switch (choice.kind) {
        case ExportChoice::Kind::PngSequence: st.format = ExportFormat::ImageSequence; st.extension = ".png"; break;
        case ExportChoice::Kind::TiffSequence: st.format = ExportFormat::ImageSequence; st.extension = ".tif"; break;
        case ExportChoice::Kind::Mp4: st.format = ExportFormat::Mp4Video; break;
        case ExportChoice::Kind::Apng: st.format = ExportFormat::AnimatedPng; break;
        case ExportChoice::Kind::Gif: st.format = ExportFormat::AnimatedGif; break;
        case ExportChoice::Kind::XdtsOnly: break;
        }
        st.destination = choice.destination.toStdString();
        st.prefix = choice.prefix.toStdString();
        st.numbering = choice.numbering;
        st.firstFrame = std::max(0, choice.firstFrame - 1);
        st.lastFrame = choice.lastFrame <= 0 ? -1 : choice.lastFrame - 1;
        st.includeOriginals = choice.includeOriginals;
        st.transparentPaper = choice.transparentPaper;
        st.fps = choice.fps > 0 ? choice.fps : sheet.fps;
        st.previewScale = std::clamp(choice.previewScale, 0.05, 1.0);
    }
    if (choice.writeXdts) {
        job.sheet = sheet;
        job.xdtsPath = ExportDialog::xdtsPathFor(choice);
        if (choice.kind == ExportChoice::Kind::PngSequence || choice.kind == ExportChoice::Kind::TiffSequence)
            QDir().mkpath(choice.destination);
    }
    if (m_options.interactive) {
        const QStringList replaced = filesReplacedBy(job);
        if (!replaced.isEmpty()) {
            const QString first = QDir::toNativeSeparators(replaced.front());
            const auto answer = QMessageBox::question(
                this, tr("Replace files?"),
                tr("%n file(s) of this export are there already (%1). Replace them?", "", int(replaced.size())).arg(first),
                QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
            if (answer != QMessageBox::Yes) {
                setStatus(tr("Export cancelled; nothing was replaced"));
                ExportOutcome o;
                o.cancelled = true;
                o.message = tr("Export cancelled; nothing was replaced");
                Q_EMIT exportFinished(o);
                return false;
            }
        }
    }
    if (!m_export->start(std::move(job)))
        return fail(tr("An export is already running"));
    m_lastExport = choice;
    m_lastExportCut = m_session.folder();
    if (m_options.useSettings) {
        QSettings settings;
        saveExportChoice(settings, choice);
    }
    m_jobProgress->setVisible(true);
    m_jobProgress->setRange(0, 0);
    m_jobProgress->setFormat(tr("Exporting…"));
    setStatus(tr("Exporting to %1…").arg(QDir::toNativeSeparators(choice.destination)));
    updateActions();
    return true;
}

void MainWindow::onExportFinished(const ExportOutcome &outcome)
{
    m_jobProgress->setVisible(false);
    updateActions();
    if (outcome.ok) {
        setStatus(tr("Exported %n file(s)", "", int(outcome.files.size())), 0);
    } else {
        setStatus(outcome.message);
        if (m_options.interactive && !outcome.cancelled)
            QMessageBox::warning(this, tr("Export failed"), outcome.message);
    }
    Q_EMIT exportFinished(outcome);
    closeIfIdle();
}

void MainWindow::closeIfIdle()
{
    if (m_closeWhenIdle && !m_training->running() && !m_generation->running() && !m_export->running())
        QMetaObject::invokeMethod(this, &QWidget::close, Qt::QueuedConnection);
}

// ---------------------------------------------------------------------------
// Project, settings, closing

void MainWindow::markDirty() { m_dirty = true; }

void MainWindow::autosave()
{
    if (m_session.isOpen() && m_dirty && m_projectExists)
        saveProjectNow();
}

bool MainWindow::saveProjectNow()
{
    if (!m_session.isOpen())
        return false;
    Project p;
    p.cutFolder = m_session.folder().toStdString();
    if (!m_session.xdtsPath().isEmpty())
        p.timesheetFile = m_session.xdtsPath().toStdString();
    else
        p.timesheet = m_session.sheet();
    p.training = m_session.trainingSettings;
    p.checkpoint = m_session.checkpointPath.toStdString();
    if (m_session.factor() != 0 && !m_session.generatedFolder().isEmpty()) {
        p.generatedFolder = m_session.generatedFolder().toStdString();
        p.generatedFactor = m_session.factor();
    }
    p.view = viewState();
    QDir().mkpath(QFileInfo(m_session.projectFile).absolutePath());
    const Status s = saveProject(p, m_session.projectFile.toStdString());
    if (!s.ok()) {
        setStatus(tr("Cannot save the project: %1").arg(fromStd(s.message)));
        return false;
    }
    m_dirty = false;
    m_projectExists = true;
    return true;
}

void MainWindow::setCacheBudget(qint64 bytes)
{
    m_cache->setBudget(bytes);
    if (m_options.useSettings)
        QSettings().setValue(QStringLiteral("cache/megabytes"), bytes >> 20);
    schedulePrefetch();
    updateFrameStatus();
}

void MainWindow::showPreferences()
{
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Preferences"));
    auto *form = new QFormLayout(&dialog);
    auto *cache = new QSpinBox(&dialog);
    cache->setRange(64, 65536);
    cache->setSingleStep(64);
    cache->setSuffix(tr(" MiB"));
    cache->setValue(int(m_cache->budget() >> 20));
    cache->setToolTip(tr("Memory for decoded frames around the playhead. A 1754×1240 frame takes about 8.3 MiB."));
    form->addRow(tr("Frame cache"), cache);
    // Language names are shown in their own language, so whoever cannot read
    // the current one still finds theirs.
    auto *language = new QComboBox(&dialog);
    language->addItem(tr("System default"), QString());
    language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    language->addItem(QStringLiteral("日本語"), QStringLiteral("ja"));
    const QString currentLanguage = QSettings().value(QLatin1String(kLanguageSetting)).toString();
    language->setCurrentIndex(std::max(0, language->findData(currentLanguage)));
    language->setToolTip(tr("Takes effect the next time the application starts."));
    form->addRow(tr("Language"), language);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return;
    setCacheBudget(qint64(cache->value()) << 20);
    const QString chosen = language->currentData().toString();
    if (m_options.useSettings && chosen != currentLanguage) {
        QSettings().setValue(QLatin1String(kLanguageSetting), chosen);
        setStatus(tr("The language changes the next time Inbetween Studio starts."));
    }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (m_training->running() || m_generation->running() || m_export->running()) {
        if (!m_closeWhenIdle) {
            if (m_options.interactive) {
                QMessageBox box(QMessageBox::Question, tr("Training is running"),
                                m_training->running() ? tr("Stop training, save the model and close? Training can be continued "
                                                           "when you open this cut again.")
                                                      : tr("Cancel the work in progress and close?"),
                                QMessageBox::NoButton, this);
                QPushButton *stop = box.addButton(tr("Stop and Close"), QMessageBox::AcceptRole);
                box.addButton(QMessageBox::Cancel);
                box.setDefaultButton(stop);
                box.exec();
                if (box.clickedButton() != stop) {
                    event->ignore();
                    return;
                }
            }
            m_closeWhenIdle = true;
            setPlaying(false);
            stopTraining();
            m_generation->cancel();
            m_export->cancel();
            setStatus(tr("Saving the model before closing…"));
        }
        event->ignore(); // closes when the workers have finished
        return;
    }
    setPlaying(false);
    if (m_session.isOpen() && (m_dirty || m_projectExists) && m_projectExists)
        saveProjectNow();
    if (m_options.useSettings) {
        QSettings settings;
        settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
        settings.setValue(QStringLiteral("window/state"), saveState());
    }
    event->accept();
}

} // namespace ib
