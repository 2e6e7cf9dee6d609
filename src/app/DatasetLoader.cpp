#include "app/DatasetLoader.hpp"

#include <QtConcurrent>

#include "core/io/DatasetProbe.hpp"

namespace ves {

namespace {

// Runs the readers on the data set in vesalius-probe (next to the executable; core/io/DatasetProbe).
// Empty when the probe loaded it (or is not installed next to us, or cannot start: then we load in
// process, as the readers are deterministic), else the message for the user.
std::string probeInSeparateProcess(const DatasetSpec& spec)
{
    const ProbeResult result = probeDataset(probeBesideExecutable(), spec);
    switch (result.status) {
    case ProbeResult::Status::Loaded:
    case ProbeResult::Status::Unavailable:
    case ProbeResult::Status::NotNeeded:
        return {};
    case ProbeResult::Status::Refused:
    case ProbeResult::Status::Crashed:
        break;
    }
    return result.message;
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
