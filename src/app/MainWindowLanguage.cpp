// MainWindow: the interface language (issue 17, item 2). Qt's widgets take their texts when they
// are made, so a new language is a new window: it is built in that language and takes over the
// old one's data set and state, and the old window goes. Nothing of the scene is lost.
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QMenu>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>

#include "app/AnatomyTree.hpp"
#include "app/CutPanel.hpp"
#include "app/LessonPanel.hpp"
#include "app/MainWindow.hpp"
#include "app/PinPanel.hpp"
#include "app/QuizPanel.hpp"
#include "app/RenderSettingsPanel.hpp"
#include "app/SceneCanvas.hpp"
#include "app/Translations.hpp"
#include "app/ViewArea.hpp"

namespace ves {

void MainWindow::buildInterfaceLanguageMenu(QMenu* view)
{
    QMenu* menu = view->addMenu(tr("&Interface language"));
    menu->setObjectName("interfaceLanguageMenu");
    auto* group = new QActionGroup(menu);
    const QString setting = QSettings().value(kInterfaceLanguageKey).toString();
    const auto add = [&](const QString& text, const QString& code) {
        QAction* a = menu->addAction(text);
        a->setObjectName("interfaceLanguage_" + (code.isEmpty() ? QString("system") : code));
        a->setData(code);
        a->setCheckable(true);
        a->setChecked(code == setting);
        group->addAction(a);
        // Queued: the window that owns this action goes away when the language changes.
        connect(
            a, &QAction::triggered, this, [this, code] { setInterfaceLanguage(code); }, Qt::QueuedConnection);
    };
    // The system's language by name where the locale has one (not the C locale of a bare system).
    const QString system = QLocale::system().nativeLanguageName();
    add(system.isEmpty() ? tr("System language") : tr("System language (%1)").arg(system), QString());
    for (const InterfaceLanguage& l : interfaceLanguages())
        add(l.nativeName, l.code); // in its own language, so that its speakers find it
}

MainWindow* MainWindow::setInterfaceLanguage(const QString& code)
{
    const QString resolved = resolveInterfaceLanguage(code);
    if (loading() || (code.isEmpty() ? false : resolved != code))
        return nullptr; // a data set on its way in, or no translation for `code`
    QSettings settings;
    settings.setValue(kInterfaceLanguageKey, code);
    if (resolved == currentInterfaceLanguage())
        return nullptr; // the same texts: the window stays
    if (!applyInterfaceLanguage(resolved))
        return nullptr;
    auto* next = new MainWindow;
    next->setAttribute(Qt::WA_DeleteOnClose);
    next->setDialogsEnabled(m_dialogs);
    next->takeOver(*this);
    next->show();
    hide();
    if (testAttribute(Qt::WA_DeleteOnClose))
        deleteLater();
    return next;
}

void MainWindow::takeOver(MainWindow& old)
{
    restoreGeometry(old.saveGeometry());
    restoreState(old.saveState());
    m_labelsAction->setChecked(old.m_labelsAction->isChecked());
    if (!QSettings().value("languageChosen").toBool()) {
        // The caption language follows the interface language, unless chosen on its own.
        const QString ui = currentInterfaceLanguage();
        m_language = ui == "en" ? std::string() : ui.toStdString();
    } else {
        m_language = old.m_language;
    }
    if (old.m_data) {
        old.m_quizPanel->stop();
        const Scene scene = old.m_scene;
        const SliceViewState slices = old.m_slices;
        const QStringList expanded = old.expandedKeys();
        // The old views let go of the data first: they never paint a data set that moved away.
        old.m_canvas->setData(nullptr);
        old.m_viewArea->setData(nullptr);
        showDataset(std::move(*old.m_data));
        old.m_data.reset();
        const std::uint64_t revision = m_scene.revision;
        m_scene = scene;
        m_scene.revision = revision + 1;
        m_slices = slices;
        showReplacedScene();
        expandKeys(expanded);
        if (m_scene.selectedSegment > 0)
            selectSegment(m_scene.selectedSegment);
        updateViews();
    }
    m_lessonPanel->setOwnLessons(old.m_lessonPanel->ownLessons());
    if (const Lesson* lesson = old.m_lessonPanel->currentLesson())
        m_lessonPanel->showLesson(lesson->id, old.m_lessonPanel->currentStep(), false); // the view shows it
    m_quizPanel->setQuestionSet(old.m_quizPanel->questionSet());
    statusBar()->showMessage(tr("Interface language: %1").arg(currentInterfaceLanguage()), 5000);
}

} // namespace ves
