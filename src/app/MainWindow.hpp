#pragma once
// The main window: the canvas in the centre; docks for the organ tree with its info text and
// actions (I1, I5); menus and a toolbar for data, sessions, export, views, lens and labels (I3,
// I4, I7, I8); settings remembered between runs (QSettings): window layout, labels, caption
// language, whether absent structures are listed, and the render settings (those that differ from
// RenderSettings{}, saved whenever the Rendering panel changes them, applied to every data set
// shown; a session opened afterwards overrides them).
#include <memory>
#include <optional>
#include <string>

#include <QMainWindow>
#include <QStringList>

#include "app/DatasetLoader.hpp"
#include "core/io/Dataset.hpp"
#include "core/model/Peeling.hpp"
#include "core/model/Scene.hpp"
#include "core/model/VisibilityHistory.hpp"
#include "core/slice/SliceViewState.hpp"

class QAction;
class QTimer;
class QDockWidget;
class QKeySequence;
class QLabel;
class QLineEdit;
class QMenu;
class QProgressBar;
class QSlider;
class QSortFilterProxyModel;
class QStandardItem;
class QTextBrowser;
class QTreeView;

namespace ves {

class AnatomyTreeModel;
class CutPanel;
class LessonPanel;
class PinPanel;
class QuizPanel;
class RenderSettingsPanel;
class SceneCanvas;
class SliceView;
class ViewArea;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Shows a loaded data set; the window owns it from now on.
    void showDataset(Dataset dataset);
    // Loads in the background (the window stays responsive; a progress bar shows it); on
    // failure an error dialog names the problem and the current scene stays as it was.
    void openDataset(const DatasetSpec& spec);
    bool loading() const;
    // Opens a sample data set (core/io/Samples.hpp) as File > Open sample does; one that is not
    // installed gives the message saying where it was looked for.
    void openSample(const std::string& name);

    // Sessions (I8): atomic save; a damaged file gives an error and changes nothing.
    bool saveSession(const QString& path);
    bool openSession(const QString& path);
    // The view as an image with labels, at the view's size or `sizePx` (device pixels). In a
    // layout with slices, every view shown, composed as on screen (ViewArea::renderImage).
    QImage exportImage(QSize sizePx = {});

    // Slice views (Cross-sections): the layout of the view area, and the state the slice views
    // share (crosshair, window, label display). Switching the layout updates the actions.
    void setViewLayout(ViewLayout layout);
    // The one-slice layout with `orientation` large.
    void showLargeSlice(SliceOrientation orientation);
    void setSliceWindow(const CtWindow& window);
    void setSliceLabelMode(SliceLabelMode mode);
    void setSlicePlanesIn3d(bool shown);
    const SliceViewState& sliceState() const { return m_slices; }
    SliceView* sliceView(SliceOrientation orientation) const;
    ViewArea* viewArea() const { return m_viewArea; }
    // Repaints every view shown after a change of the scene (each slice view renders again only
    // when what it shows changed).
    void updateViews();

    // Caption language for the tree, the labels and the info text ("" = English default). Chosen
    // here, it no longer follows the interface language.
    void setLanguage(const std::string& language);
    // The interface language (app/Translations.hpp: "en", "sv", "de"; "" = the system's): installs
    // its translation and opens a new window in it that takes over this one's data set, scene,
    // slice views, lessons, question set, layout and docks; this window is hidden and deleted
    // later (when it was made with new; the caller owns a window on the stack). Returns the new
    // window (deleted when closed), or nullptr when nothing changed (the same language, a data
    // set still loading, no such translation).
    MainWindow* setInterfaceLanguage(const QString& code);
    const std::string& language() const { return m_language; }
    // Lists the structures absent from the label map in the tree (greyed out); off by default.
    void setShowAbsentStructures(bool show);
    bool showAbsentStructures() const;
    // QSettings key of the remembered render settings (JSON, see writeRenderSettingsJson).
    static constexpr const char* kRenderSettingsKey = "renderSettings";
    // QSettings key of the quiz progress (JSON, see writeQuizProgressJson).
    static constexpr const char* kQuizProgressKey = "quizProgress";

    Scene& scene() { return m_scene; }
    const Dataset* dataset() const { return m_data.get(); }
    SceneCanvas* canvas() const { return m_canvas; }
    AnatomyTreeModel* treeModel() const { return m_treeModel; }
    QTreeView* treeView() const { return m_tree; }
    QLineEdit* searchField() const { return m_search; }
    QTextBrowser* infoView() const { return m_info; }
    RenderSettingsPanel* settingsPanel() const { return m_settingsPanel; }
    QuizPanel* quizPanel() const { return m_quizPanel; }
    CutPanel* cutPanel() const { return m_cutPanel; }
    LessonPanel* lessonPanel() const { return m_lessonPanel; }
    PinPanel* pinPanel() const { return m_pinPanel; }
    // Places a pin where the view shows a surface at `positionLogical` (canvas coordinates), as
    // Shift + click does, and opens its note for typing; false (and a status message) where there
    // is no surface or the pins are full.
    bool placePinAt(QPointF positionLogical);
    // Selects a segment (dense index) in the tree, scrolled into view, and highlights it.
    void selectSegment(int segment);
    // Selects the structure a lesson names (caption, synonym or label id), or highlights the members
    // of the body system it names; a name the data lacks is said in the status bar.
    void selectByName(const QString& name);
    // Tree actions on the current item (I1): show, hide, hide all others, show everything.
    void showCurrent();
    void hideCurrent();
    void hideOthers();
    // Frames the current structure or system in the view ("Show me", F, double-click).
    void showMe();
    void showAll();
    void setCurrentVisibility(SegmentVisibility visibility);
    // The label item (source model) for the tree's current index, or the group item.
    QStandardItem* currentItem() const;
    // Messages shown in dialogs go here too, so tests can read them without a modal dialog.
    QString lastMessage() const { return m_lastMessage; }
    // Off by default in tests: no modal dialogs, only lastMessage().
    void setDialogsEnabled(bool enabled) { m_dialogs = enabled; }

signals:
    void datasetShown();
    void loadFinished(bool ok);

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    // "Torso phantom" or the CT's path, for the status bar and the recent-files menu.
    static QString describeSpec(const DatasetSpec& spec);
    void buildMenus();
    // A dock on the right holding `panel`, hidden until its View menu action opens it.
    QDockWidget* addPanelDock(QWidget* panel, const QString& title, const QString& name);
    // The dock's show/hide action in the View menu, with its text, object name (unchanged when
    // empty), shortcut and tooltip.
    QAction* addDockToggle(QDockWidget* dock, const QString& text, const QString& name, const QKeySequence& shortcut,
                           const QString& toolTip);
    // The Layout and Slices menus and the Slices toolbar (MainWindowSlices.cpp).
    void buildSliceActions();
    // Checks the layout, window, label and plane actions that match m_slices.
    void syncSliceActions();
    void buildSampleMenu(QMenu* file);
    void refreshSampleMenu(); // enabled and tooltip per sample, from where it is found now
    void buildHelpMenu();
    void showAbout();
    void buildAnatomyDock();
    void showInfo(const QModelIndex& proxyIndex);
    void showTreeMenu(const QPoint& position);
    void editImportance();
    void editColour();
    void editOpacity();
    void showStandardView(StandardView view);
    void report(const QString& title, const QString& text, bool error = true);
    void addRecent(const DatasetSpec& spec);
    void rebuildRecentMenu();
    void rebuildLanguageMenu();
    void buildInterfaceLanguageMenu(QMenu* view);
    // Moves `old`'s data set and state into this new window (setInterfaceLanguage).
    void takeOver(MainWindow& old);
    // After m_scene and m_slices were replaced as a whole (a session, a lesson step, a language
    // switch): the tree's states, the panels, the lens action, the slice actions and the layout
    // show them. The selection and the repaint are the caller's.
    void showReplacedScene();
    void onLoadFinished(const LoadResult& result);
    void openDatasetDialog();
    // Rebuilds the tree (language, absent structures) keeping the current item, the expanded
    // groups and the search.
    void rebuildTree();
    // Keys (AnatomyTreeModel::kKeyRole) of the expanded groups, and back.
    QStringList expandedKeys() const;
    void expandKeys(const QStringList& keys);
    // The search changed: filter, select the best match, keep the expansion of before the search.
    void onSearchChanged(const QString& text);
    // Best match of a search in the tree (proxy index): an exact caption first, then an exact
    // synonym or localized name, then captions and names with a word starting with the text, then
    // those containing it; structures before systems at equal rank, document order otherwise.
    QModelIndex bestSearchMatch(const QString& text) const;
    void restoreRenderSettings();
    void rememberRenderSettings();

    Scene m_scene;
    SliceViewState m_slices;
    ViewArea* m_viewArea = nullptr;
    QList<QAction*> m_layoutActions;     // 3D only, four-up, axial, coronal, sagittal large
    QList<QAction*> m_windowActions;     // soft tissue, lung, bone
    QList<QAction*> m_sliceLabelActions; // fill, outline, off
    QAction* m_planesAction = nullptr;
    QAction* m_sliceLeaderLabelsAction = nullptr; // all three views at once
    std::unique_ptr<Dataset> m_data;
    std::string m_language;
    SceneCanvas* m_canvas = nullptr;
    AnatomyTreeModel* m_treeModel = nullptr;
    QSortFilterProxyModel* m_treeProxy = nullptr;
    QTreeView* m_tree = nullptr;
    QLineEdit* m_search = nullptr;
    QTextBrowser* m_info = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_sampleMenu = nullptr;
    QMenu* m_languageMenu = nullptr;
    QAction* m_lensAction = nullptr;
    QAction* m_labelsAction = nullptr;
    QAction* m_settingsDockAction = nullptr;
    QAction* m_showAbsentAction = nullptr;
    QStringList m_expandedBeforeSearch; // the tree's expansion when a search began
    bool m_searching = false;
    QMenu* m_viewMenu = nullptr;
    RenderSettingsPanel* m_settingsPanel = nullptr;
    QuizPanel* m_quizPanel = nullptr;
    CutPanel* m_cutPanel = nullptr;
    QDockWidget* m_anatomyDock = nullptr;
    Anatomy m_noAnatomy; // what the quiz panel sees before the first data set
    bool m_labelsBeforeQuiz = true;
    // The slice views as they were when the quiz began (questions on slices change them); restored
    // when it ends, the window excepted (the student's own).
    std::optional<SliceViewState> m_slicesBeforeQuiz;
    bool m_quizOnSlice = false; // the question shown is asked on a slice
    void onQuizActive(bool active);
    // Questions on slices: the sections for the quiz, and the slice layout per question (MainWindowSlices.cpp).
    void connectQuizToSlices();
    void onCanvasClick(int segment);
    // Alt + click in the 3D view or a slice: hides the structure there (not during a quiz).
    void hideClicked(int segment);
    // Undo / Redo of visibility changes (MainWindowHistory.cpp): the states after every change are
    // recorded once the event that made them is done, so one click is one step.
    void buildEditMenu();
    void recordVisibility();
    void undoVisibility();
    void redoVisibility();
    void syncUndoActions();
    // Peeling (MainWindowHistory.cpp): the slider's position over the states it started from.
    void resetPeeling();
    void peelTo(int position);
    void followPeelingOf(const VisibilityStates& now); // the slider after a change made elsewhere
    void showPeelPosition();
    QSlider* m_peelSlider = nullptr;
    QLabel* m_peelLabel = nullptr;
    std::optional<VisibilityStates> m_peelBase;
    std::vector<PeelLayer> m_peelLayers, m_peelPresent;
    VisibilityHistory m_history;
    QTimer* m_historyTimer = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
    // Lessons (MainWindowLessons.cpp): the dock, and showing its current step in the view.
    void buildLessonDock();
    void playLessonStep();
    LessonPanel* m_lessonPanel = nullptr;
    // Pins (MainWindowLessons.cpp, beside the lessons: both are the student's own notes).
    void buildPinDock();
    PinPanel* m_pinPanel = nullptr;
    bool m_labelsBeforeLessonQuestion = true;
    QProgressBar* m_progress = nullptr;
    DatasetLoader* m_loader = nullptr;
    QString m_lastMessage;
    bool m_dialogs = true;
};

} // namespace ves
