#pragma once
// Loading a data set the way the window does it, wherever it is named (File > Open, drag and
// drop, recent files, the command line): the readers run first in vesalius-probe, a process of
// their own, so that a reader crashing on a file that slipped past our validators kills only the
// probe; then the data set is loaded here. In the background for the window (the event loop keeps
// running), or at once before the window is shown.
#include <memory>
#include <string>
#include <vector>

#include <QFutureWatcher>
#include <QObject>

#include "core/io/Dataset.hpp"

namespace ves {

// What a load produces: the data set, or the error that stopped it (for the user, as is).
struct LoadResult {
    std::shared_ptr<Dataset> dataset;
    std::vector<std::string> warnings;
    std::string error;
    DatasetSpec spec;
};

// Probes (not for the phantom) and loads on the calling thread; never throws.
LoadResult loadDatasetIsolated(const DatasetSpec& spec);

// One background load at a time; `finished` carries its result on the GUI thread.
class DatasetLoader : public QObject {
    Q_OBJECT
public:
    explicit DatasetLoader(QObject* parent = nullptr);
    ~DatasetLoader() override; // waits for a load still running

    // False (and nothing starts) while another load runs.
    bool start(const DatasetSpec& spec);
    bool running() const;

signals:
    void finished(const ves::LoadResult& result);

private:
    QFutureWatcher<LoadResult> m_watcher;
};

} // namespace ves
