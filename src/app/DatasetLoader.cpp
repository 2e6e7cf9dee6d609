#include "app/DatasetLoader.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <QProcess>
#include <QtConcurrent>

namespace ves {

namespace {

// Runs the readers on the data set in vesalius-probe (next to the executable). Empty when the
// probe loaded it (or is not installed next to us, or cannot start: then we load in process, as
// the readers are deterministic), else the message for the user.
std::string probeInSeparateProcess(const DatasetSpec& spec)
{
    const QString probe = QCoreApplication::applicationDirPath() + "/vesalius-probe";
    if (!QFileInfo(probe).isExecutable())
        return {};
    QStringList args{"--ct", QString::fromStdString(spec.ct.string())};
    const auto add = [&args](const char* option, const std::filesystem::path& path) {
        if (!path.empty())
            args << option << QString::fromStdString(path.string());
    };
    add("--labels", spec.labels);
    add("--anatomy", spec.anatomy);
    add("--classes", spec.classes);
    add("--tf", spec.tf);
    QProcess process;
    process.start(probe, args);
    if (!process.waitForStarted(10000))
        return {};
    process.waitForFinished(-1);
    const QString what = QString::fromStdString(spec.ct.string());
    if (process.exitStatus() == QProcess::CrashExit)
        return QObject::tr("Could not read %1: the reader crashed on it (the file is damaged or of a kind we do not "
                           "support). Check the file, or convert it to NIfTI.")
            .arg(what)
            .toStdString();
    if (process.exitCode() != 0)
        return QString::fromUtf8(process.readAllStandardError()).trimmed().toStdString();
    return {};
}

} // namespace

LoadResult loadDatasetIsolated(const DatasetSpec& spec)
{
    LoadResult result;
    result.spec = spec;
    try {
        if (!spec.phantom) {
            result.error = probeInSeparateProcess(spec);
            if (!result.error.empty())
                return result;
        }
        Diagnostics diagnostics;
        result.dataset = std::make_shared<Dataset>(loadDataset(spec, diagnostics));
        result.warnings = diagnostics.warnings;
    } catch (const std::exception& e) {
        result.error = e.what();
    }
    return result;
}

DatasetLoader::DatasetLoader(QObject* parent) : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcher<LoadResult>::finished, this, [this] { emit finished(m_watcher.result()); });
}

DatasetLoader::~DatasetLoader()
{
    if (m_watcher.isRunning())
        m_watcher.waitForFinished();
}

bool DatasetLoader::start(const DatasetSpec& spec)
{
    if (m_watcher.isRunning())
        return false;
    m_watcher.setFuture(QtConcurrent::run(loadDatasetIsolated, spec));
    return true;
}

bool DatasetLoader::running() const
{
    return m_watcher.isRunning();
}

} // namespace ves
