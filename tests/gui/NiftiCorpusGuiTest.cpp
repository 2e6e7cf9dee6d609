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
#include "core/io/SessionFile.hpp"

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
            const std::string before = m_window->dataset()->name;
            const std::string scene = writeSessionJson(m_window->scene());
            QSignalSpy finished(m_window.get(), &MainWindow::loadFinished);
            m_window->openDataset(spec);
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
            const bool ok = finished.first().first().toBool();
            const QString context =
                QString::fromStdString(row.name + " (" + row.outcome + "): ") + m_window->lastMessage();
            QVERIFY2(ok == row.opens(), qPrintable(context));
            if (ok) {
                const glm::ivec3 d = m_window->dataset()->ct.grid.dims;
                const std::string dims = std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
                QVERIFY2(dims == row.detail, qPrintable(context + " opened as " + QString::fromStdString(dims)));
                if (row.outcome == "warn")
                    QVERIFY2(m_window->lastMessage().contains(QString::fromStdString(row.warning)),
                             qPrintable(context));
            } else {
                QVERIFY2(m_window->lastMessage().contains(QString::fromStdString(row.detail)), qPrintable(context));
                QVERIFY2(m_window->lastMessage().contains(QString::fromStdString(row.name)), qPrintable(context));
                QVERIFY2(m_window->dataset()->name == before, qPrintable(context));
                QVERIFY2(writeSessionJson(m_window->scene()) == scene, qPrintable(context));
            }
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
