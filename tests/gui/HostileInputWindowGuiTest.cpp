// The hostile-input catalogue in the window: every case opened the way a student opens
// files (File > Open data set, File > Open session); a rejected one shows its message and leaves
// the open data set and its scene exactly as they were, a warned one opens and shows the warning.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "HostileCatalogue.hpp"
#include "WindowTestSupport.hpp"
#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"
#include "core/io/SessionFile.hpp"

using namespace ves;
using namespace ves::hostile;

class HostileInputWindowGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        test::openPhantomWindow(m_window);
        QVERIFY(m_dir.isValid());
        m_cases = writeCatalogue(m_dir.path().toStdString());
        QVERIFY(!m_cases.empty());
    }

    void everyBrokenDataSetIsReportedAndTheSceneKept()
    {
        int checked = 0;
        for (const HostileCase& c : m_cases) {
            if (!c.session.empty())
                continue;
            const std::string name = m_window->dataset()->name;
            const std::string scene = writeSessionJson(m_window->scene());
            QSignalSpy finished(m_window.get(), &MainWindow::loadFinished);
            m_window->openDataset(c.spec);
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
            const bool opened = finished.first().first().toBool();
            const QString context = QString::fromStdString(c.name) + ": " + m_window->lastMessage();
            QVERIFY2(opened == (c.outcome == Outcome::Warned), qPrintable(context));
            expectFragments(c);
            if (c.outcome == Outcome::Rejected) {
                QVERIFY2(m_window->dataset()->name == name, qPrintable(context));
                QVERIFY2(writeSessionJson(m_window->scene()) == scene, qPrintable(context));
            }
            ++checked;
        }
        QVERIFY(checked > 40);
        QVERIFY2(m_window->canvas()->lastError().isEmpty(), qPrintable(m_window->canvas()->lastError()));
    }

    void everyBrokenSessionIsReportedAndChangesNothing()
    {
        QSignalSpy finished(m_window.get(), &MainWindow::loadFinished);
        m_window->openDataset(baseSpec(m_dir.path().toStdString()));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        QVERIFY2(finished.first().first().toBool(), qPrintable(m_window->lastMessage()));
        int checked = 0;
        for (const HostileCase& c : m_cases) {
            if (c.session.empty())
                continue;
            const std::string scene = writeSessionJson(m_window->scene());
            const bool opened = m_window->openSession(QString::fromStdString(c.session.string()));
            const QString context = QString::fromStdString(c.name) + ": " + m_window->lastMessage();
            QVERIFY2(opened == (c.outcome == Outcome::Warned), qPrintable(context));
            expectFragments(c);
            if (c.outcome == Outcome::Rejected)
                QVERIFY2(writeSessionJson(m_window->scene()) == scene, qPrintable(context));
            ++checked;
        }
        QVERIFY(checked > 15);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->canvas()->grabFramebuffer().isNull(), 10000);
    }

    void cleanupTestCase() { m_window.reset(); }

private:
    void expectFragments(const HostileCase& c)
    {
        for (const std::string& f : c.fragments)
            QVERIFY2(m_window->lastMessage().contains(QString::fromStdString(f)),
                     qPrintable(QString::fromStdString(c.name + ": message lacks \"" + f + "\": ") +
                                m_window->lastMessage()));
    }

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
    std::vector<HostileCase> m_cases;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<HostileInputWindowGuiTest>(argc, argv, "ves_gui_hostile_tests");
}

#include "HostileInputWindowGuiTest.moc"
