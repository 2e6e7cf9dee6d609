// Help > About Vesalius names the version, the sample data's licences (the CC BY 4.0 attribution
// of the abdominal CT) and the libraries'; File > Open sample greys a sample that is not installed
// with the reason as its tooltip, and opens the real abdominal CT when the build has it.
#include <cstdlib>
#include <memory>

#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QtTest>

#include "WindowTestSupport.hpp"
#include "app/AboutDialog.hpp"
#include "core/Version.hpp"
#include "core/io/Samples.hpp"

using namespace ves;

class AboutAndSamplesGuiTest : public QObject {
    Q_OBJECT
private slots:
    void cleanup()
    {
        m_window.reset();
        ::unsetenv(kSamplesDirVariable);
    }

    void aboutNamesTheVersionTheDataLicencesAndTheLibraries()
    {
        test::openPhantomWindow(m_window);
        QAction* about = m_window->findChild<QAction*>("aboutAction");
        QVERIFY(about != nullptr);
        QCOMPARE(about->text(), QString("&About Vesalius"));
        about->trigger();
        auto* dialog = m_window->findChild<AboutDialog*>();
        QVERIFY(dialog != nullptr);
        QTRY_VERIFY(dialog->isVisible());
        const QString text = dialog->textView()->toPlainText();
        const QString version = "Vesalius " + QString::fromUtf8(kVersion.data(), kVersion.size());
        QVERIFY2(text.startsWith(version), qPrintable(text.left(80)));
        for (const char* expected :
             {"Creative Commons Attribution 4.0 International licence", "(CC BY 4.0)", "Wasserthal J. et al.",
              "https://doi.org/10.1148/ryai.230024", "Apache License 2.0", "no patient data", "Qt", "LGPL-3.0-only",
              "VTK", "GDCM", "BSD-3-Clause", "pugixml", "GLM", "MIT", "FreeType", "FTL or GPL-2.0"})
            QVERIFY2(text.contains(expected), expected);
        // About Qt is the next entry of the same menu (its box is modal: not opened here).
        QAction* aboutQt = m_window->findChild<QAction*>("aboutQtAction");
        QVERIFY(aboutQt != nullptr);
        auto* help = qobject_cast<QMenu*>(about->parent());
        QVERIFY(help != nullptr && help->actions().contains(aboutQt));
        // Opened again, the same dialog comes up.
        about->trigger();
        QCOMPARE(m_window->findChildren<AboutDialog*>().size(), 1);
    }

    void aMissingSampleIsGreyedWithWhereItWasLookedFor()
    {
        QTemporaryDir empty;
        ::setenv(kSamplesDirVariable, empty.path().toUtf8().constData(), 1);
        test::openPhantomWindow(m_window);
        QAction* ct = m_window->findChild<QAction*>("sample-abdomen-ct");
        QAction* phantom = m_window->findChild<QAction*>("sample-phantom");
        QVERIFY(ct != nullptr && phantom != nullptr);
        QCOMPARE(ct->text(), QString("Abdominal CT (TotalSegmentator)"));
        QCOMPARE(phantom->text(), QString("Torso phantom"));
        QVERIFY(!ct->isEnabled());
        QVERIFY(phantom->isEnabled());
        const QString tip = ct->toolTip();
        QVERIFY2(tip.contains("is not installed"), qPrintable(tip));
        QVERIFY2(tip.contains(empty.path() + "/abdomen-ct (no ct.nii.gz, labels.nii.gz, classes.tsv)"),
                 qPrintable(tip));
        QVERIFY2(tip.contains("Install the vesalius package"), qPrintable(tip));
        // Asked for anyway (a script, a stale shortcut): the message, and the phantom stays.
        const std::string before = m_window->dataset()->name;
        m_window->openSample("abdomen-ct");
        QVERIFY2(m_window->lastMessage().startsWith("Sample not available: the sample 'abdomen-ct'"),
                 qPrintable(m_window->lastMessage()));
        QVERIFY(!m_window->loading());
        QCOMPARE(m_window->dataset()->name, before);
    }

    void theAbdominalCtOpensFromTheMenuAndThePhantomComesBack()
    {
        if (!VES_BUILD_HAS_SAMPLE)
            QSKIP("this build has no abdominal CT sample (VES_SAMPLE_DATA_DIR lacked it at configure time)");
        test::openPhantomWindow(m_window);
        QAction* ct = m_window->findChild<QAction*>("sample-abdomen-ct");
        QVERIFY(ct != nullptr);
        QVERIFY2(ct->isEnabled(), qPrintable(ct->toolTip()));
        QSignalSpy finished(m_window.get(), &MainWindow::loadFinished);
        ct->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        QVERIFY2(finished.first().first().toBool(), qPrintable(m_window->lastMessage()));
        QCOMPARE(m_window->dataset()->name, std::string("ct.nii.gz"));
        QVERIFY(m_window->dataset()->labels.has_value());
        QCOMPARE(m_window->dataset()->ct.grid.dims, glm::ivec3(122, 101, 112));
        const AnatomyLabel* liver = m_window->dataset()->anatomy.findLabel(5); // classes.tsv: 5 liver
        QVERIFY(liver != nullptr && !liver->empty);

        m_window->findChild<QAction*>("sample-phantom")->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 60000);
        QVERIFY(finished.last().first().toBool());
        QCOMPARE(m_window->dataset()->name, std::string("Torso phantom"));
    }

private:
    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<AboutAndSamplesGuiTest>(argc, argv, "ves_gui_about_samples_tests");
}

#include "AboutAndSamplesGuiTest.moc"
