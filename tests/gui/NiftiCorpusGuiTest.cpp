// nibabel's NIfTI and Analyze test files in the window: each, alone in a folder, opened the way a
// student opens a data set (File > Open data set). The window never goes down; a volume opens
// with the size the table says (a 4D series with the warning shown), and any other file is
// reported naming what it is, leaving the open data set and its scene as they were. The table is
// tests/corpus/nibabel-nifti.tsv, shared with the core and CLI checks.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "../corpus/NibabelCorpus.hpp"
#include "WindowTestSupport.hpp"
#include "app/MainWindow.hpp"

using namespace ves;
namespace fs = std::filesystem;

class NiftiCorpusGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::openPhantomWindow(m_window); }

    void everyNibabelFileOpensOrIsReportedByWhatItIs()
    {
        if (!fs::is_directory(test::nibabelCorpusDir()))
            QSKIP(test::nibabelCorpusMissing().c_str());
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        int index = 0;
        for (const test::NibabelCase& row : test::readNibabelCorpusTable()) {
            DatasetSpec spec;
            spec.ct = test::layOutNibabelCase(row, fs::path(dir.path().toStdString()) / std::to_string(index++));
            const QString failure = test::openCorpusCase(*m_window, spec, row.name, row.opens(), row.detail);
            QVERIFY2(failure.isEmpty(), qPrintable(QString::fromStdString(row.outcome + " ") + failure));
            if (row.outcome == "warn")
                QVERIFY2(m_window->lastMessage().contains(QString::fromStdString(row.warning)),
                         qPrintable(QString::fromStdString(row.name + ": ") + m_window->lastMessage()));
        }
        QTRY_VERIFY_WITH_TIMEOUT(m_window->canvas()->frameCount() > 0, 20000);
        QVERIFY2(m_window->canvas()->lastError().isEmpty(), qPrintable(m_window->canvas()->lastError()));
    }

    void cleanupTestCase() { m_window.reset(); }

private:
    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<NiftiCorpusGuiTest>(argc, argv, "ves_gui_nifti_corpus_tests");
}

#include "NiftiCorpusGuiTest.moc"
