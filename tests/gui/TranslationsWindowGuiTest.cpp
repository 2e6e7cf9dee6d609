// The interface in other languages (issue 17, item 2), in the real window:
// - every text the window shows is translatable: under a translator that marks every text it is
//   asked for, no widget, action, menu, dock or tooltip shows an unmarked literal (only data:
//   structure and lesson names, numbers, file names);
// - in Swedish and in German every menu is translated and no button, check box or tool button is
//   narrower than its text needs (nothing cut off), with every dock open;
// - switching the language opens the window in it with the data set, scene, slices, lessons and
//   pins of before.
#include <QAbstractButton>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QTableWidget>
#include <QToolBar>
#include <QToolButton>
#include <QTranslator>

#include "WindowTestSupport.hpp"
#include "app/LessonPanel.hpp"
#include "app/Translations.hpp"
#include "core/lesson/LessonPlayback.hpp"

using namespace ves;

namespace {

constexpr QChar kOpen(0x27E6), kClose(0x27E7); // the marks around every translated text

// Answers every text with itself between marks: a text reaching a widget without the marks was
// never asked of a translator.
class MarkingTranslator : public QTranslator {
public:
    bool isEmpty() const override { return false; }
    QString translate(const char*, const char* source, const char*, int) const override
    {
        return QString(kOpen) + QString::fromUtf8(source) + kClose;
    }
};

QString withoutMnemonic(QString text)
{
    text.replace("&&", "\x01");
    text.remove('&');
    return text.replace("\x01", "&");
}

} // namespace

class TranslationsWindowGuiTest : public QObject {
    Q_OBJECT

private slots:
    void cleanup()
    {
        m_window.reset();
        applyInterfaceLanguage("en");
    }

    void everyTextTheWindowShowsIsTranslatable()
    {
        MarkingTranslator marks;
        QCoreApplication::installTranslator(&marks);
        ves::test::openPhantomWindow(m_window);
        showEverything();
        // Data, not interface: structure captions, group names, lesson titles, language names.
        QSet<QString> data{"Vesalius", "English", "Svenska", "Deutsch", "Latin"};
        m_window->dataset()->anatomy.forEachLabel([&](const AnatomyLabel& l) {
            for (const auto& [language, caption] : l.caption)
                data.insert(QString::fromStdString(caption));
        });
        for (const Lesson& lesson : builtInLessons())
            data.insert(QString::fromStdString(lesson.title));
        QStringList unmarked;
        const auto check = [&](const QString& where, const QString& raw) {
            const QString text = withoutMnemonic(raw).trimmed();
            if (text.isEmpty() || text.contains(kOpen) || data.contains(text))
                return;
            // Numbers (with their unit) and punctuation are no words to translate.
            if (!text.contains(QRegularExpression("[A-Za-z]{2,}")) ||
                QRegularExpression("^[-+0-9.,\\s]+(mm|HU|%|px)?$").match(text).hasMatch())
                return;
            unmarked << where + ": \"" + text + "\"";
        };
        for (QWidget* w : m_window->findChildren<QWidget*>()) {
            if (!w->isVisible() && !qobject_cast<QMenu*>(w))
                continue;
            const QString name = w->metaObject()->className() + QString(" ") + w->objectName();
            check(name + " tooltip", w->toolTip());
            if (auto* b = qobject_cast<QAbstractButton*>(w))
                check(name, b->text());
            if (auto* l = qobject_cast<QLabel*>(w); l && l->textFormat() != Qt::RichText)
                check(name, l->text());
            if (auto* g = qobject_cast<QGroupBox*>(w))
                check(name, g->title());
            if (auto* e = qobject_cast<QLineEdit*>(w))
                check(name + " placeholder", e->placeholderText());
            if (auto* e = qobject_cast<QPlainTextEdit*>(w))
                check(name + " placeholder", e->placeholderText());
            if (auto* d = qobject_cast<QDockWidget*>(w))
                check(name, d->windowTitle());
            if (auto* c = qobject_cast<QComboBox*>(w))
                for (int i = 0; i < c->count(); ++i)
                    check(name + " item", c->itemText(i));
            if (auto* t = qobject_cast<QTableWidget*>(w))
                for (int i = 0; i < t->columnCount(); ++i)
                    check(name + " header", t->horizontalHeaderItem(i)->text());
        }
        for (QAction* a : m_window->findChildren<QAction*>()) {
            if (a->isSeparator())
                continue;
            check("action " + a->objectName(), a->text());
            if (a->toolTip() != withoutMnemonic(a->text())) // Qt's default tooltip is the text
                check("action " + a->objectName() + " tooltip", a->toolTip());
        }
        check("window title", m_window->windowTitle().section(" - ", 0, 0));
        QCoreApplication::removeTranslator(&marks);
        QVERIFY2(unmarked.isEmpty(), qPrintable("not translatable:\n" + unmarked.join("\n")));
    }

    void swedishAndGermanTranslateTheMenusAndCutNoButton_data()
    {
        QTest::addColumn<QString>("code");
        QTest::newRow("Swedish") << "sv";
        QTest::newRow("German") << "de";
    }

    void swedishAndGermanTranslateTheMenusAndCutNoButton()
    {
        QFETCH(QString, code);
        QVERIFY(applyInterfaceLanguage(code));
        QCOMPARE(currentInterfaceLanguage(), code);
        ves::test::openPhantomWindow(m_window);
        m_window->resize(1280, 800);
        showEverything();
        // Every menu of the menu bar in the language (no English title left).
        for (const char* english : {"&File", "&Edit", "&View", "&Help"}) {
            const QString translated = QCoreApplication::translate("ves::MainWindow", english);
            QVERIFY2(translated != english, english);
            bool found = false;
            for (QAction* a : m_window->menuBar()->actions())
                found = found || a->text() == translated;
            QVERIFY2(found, qPrintable(translated));
        }
        QStringList cut;
        int checked = 0;
        for (QAbstractButton* b : m_window->findChildren<QAbstractButton*>()) {
            if (!b->isVisible() || b->text().isEmpty() || qobject_cast<QToolButton*>(b->parentWidget()))
                continue;
            ++checked;
            if (b->width() < b->minimumSizeHint().width())
                cut << QString("%1 \"%2\": %3 px of %4")
                           .arg(b->objectName(), b->text())
                           .arg(b->width())
                           .arg(b->minimumSizeHint().width());
        }
        QVERIFY2(checked >= 20, qPrintable(QString::number(checked))); // the docks' buttons and the toolbars'
        QVERIFY2(cut.isEmpty(), qPrintable("cut off:\n" + cut.join("\n")));
    }

    void switchingTheLanguageKeepsTheScene()
    {
        ves::test::openPhantomWindow(m_window);
        Scene& scene = m_window->scene();
        const std::vector<std::size_t> liver = lessonSegments(m_window->dataset()->anatomy, scene, "Liver");
        const std::vector<std::size_t> stomach = lessonSegments(m_window->dataset()->anatomy, scene, "Stomach");
        scene.segments[liver.front()].visibility = SegmentVisibility::Hidden;
        m_window->selectSegment(static_cast<int>(stomach.front()));
        scene.camera.orbit({0, 0, 1}, 30.0);
        scene.pins.push_back({{1, 2, 3}, "note", 0});
        m_window->setViewLayout(ViewLayout::FourUp);
        m_window->lessonPanel()->recordStep();
        const Scene before = m_window->scene();

        MainWindow* german = m_window->setInterfaceLanguage("de");
        QVERIFY(german);
        QVERIFY(!m_window->isVisible());
        QVERIFY(QTest::qWaitForWindowExposed(german));
        QCOMPARE(currentInterfaceLanguage(), QString("de"));
        QVERIFY(german->scene().segments[liver.front()].visibility == SegmentVisibility::Hidden);
        QCOMPARE(german->scene().selectedSegment, static_cast<int>(stomach.front()));
        QCOMPARE(german->scene().camera.orientation, before.camera.orientation);
        QVERIFY(german->scene().pins == before.pins);
        QVERIFY(german->sliceState().layout == ViewLayout::FourUp);
        QCOMPARE(german->lessonPanel()->ownLessons().size(), std::size_t(1));
        QVERIFY(german->dataset());
        QCOMPARE(german->menuBar()->actions().front()->text(), QCoreApplication::translate("ves::MainWindow", "&File"));
        QTRY_VERIFY_WITH_TIMEOUT(german->canvas()->frameCount() > 0, 20000);
        QVERIFY2(german->canvas()->lastError().isEmpty(), qPrintable(german->canvas()->lastError()));
        // The same language again changes nothing; back to English, the scene still there.
        QVERIFY(!german->setInterfaceLanguage("de"));
        MainWindow* english = german->setInterfaceLanguage("en");
        QVERIFY(english);
        QCOMPARE(english->menuBar()->actions().front()->text(), QString("&File"));
        QVERIFY(english->scene().pins == before.pins);
        QVERIFY(!english->setInterfaceLanguage("xx")); // no such translation
        english->close();                              // deleted on close, as the German window was
    }

private:
    // Every dock open (tabbed where Qt puts them), as a curious student leaves them.
    void showEverything()
    {
        for (QDockWidget* d : m_window->findChildren<QDockWidget*>())
            d->show();
        QTest::qWait(200);
    }

    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<TranslationsWindowGuiTest>(argc, argv, "ves_gui_translations_tests");
}

#include "TranslationsWindowGuiTest.moc"
