// pydicom's DICOM test files in the window: each, alone in a folder, opened the way a
// student opens a data set (File > Open data set: the probe in its own process, then the load).
// The window never goes down; a greyscale image opens with the size the table says, any other
// file shows a message that names it and says what it is, and the open data set stays as it was.
// The expectations are tests/corpus/pydicom-dicom.tsv, shared with the core and CLI tests.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "../corpus/PydicomCorpus.hpp"
#include "WindowTestSupport.hpp"
#include "app/MainWindow.hpp"

using namespace ves;
namespace fs = std::filesystem;

class DicomCorpusGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::openPhantomWindow(m_window); }

    void everyPydicomFileOpensOrIsReportedByWhatItIs()
    {
        if (!fs::is_directory(test::pydicomCorpusDir()))
            QSKIP(test::pydicomCorpusMissing().c_str());
        const std::map<std::string, test::CorpusExpectation> table = test::readPydicomCorpusTable();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        int opened = 0, refused = 0;
        for (const auto& [name, expectation] : table) {
            const fs::path source = test::pydicomCorpusDir() / name;
            QVERIFY2(fs::is_regular_file(source), name.c_str());
            const fs::path folder = fs::path(dir.path().toStdString()) / fs::path(name).stem();
            fs::create_directories(folder);
            fs::copy_file(source, folder / name);
            DatasetSpec spec;
            spec.ct = folder;
            const QString failure = test::openCorpusCase(*m_window, spec, name, expectation.opens, expectation.detail);
            QVERIFY2(failure.isEmpty(), qPrintable(failure));
            ++(expectation.opens ? opened : refused);
        }
        qInfo("%d opened, %d refused with their kind named", opened, refused);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->canvas()->frameCount() > 0, 20000);
        QVERIFY2(m_window->canvas()->lastError().isEmpty(), qPrintable(m_window->canvas()->lastError()));
    }

    void cleanupTestCase() { m_window.reset(); }

private:
    std::unique_ptr<MainWindow> m_window;
};

int main(int argc, char** argv)
{
    return ves::test::runWindowTest<DicomCorpusGuiTest>(argc, argv, "ves_gui_dicom_corpus_tests");
}

#include "DicomCorpusGuiTest.moc"
