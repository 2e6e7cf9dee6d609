#include "app/InteractionBench.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QMouseEvent>

#include "app/MainWindow.hpp"
#include "app/SceneCanvas.hpp"
#include "core/SettingRanges.hpp"

namespace ves {

namespace {

// After the drag, probes go on this long: the full-quality frame that follows counts too.
constexpr double kSettleSeconds = 3.0;

// A custom event stamped when posted; the receiver notes how long it waited in the queue.
class ProbeEvent : public QEvent {
public:
    static QEvent::Type type()
    {
        static const int t = QEvent::registerEventType();
        return static_cast<QEvent::Type>(t);
    }
    explicit ProbeEvent(qint64 postedNs) : QEvent(type()), m_postedNs(postedNs) {}
    qint64 postedNs() const { return m_postedNs; }

private:
    qint64 m_postedNs;
};

class ProbeReceiver : public QObject {
public:
    explicit ProbeReceiver(const QElapsedTimer& clock) : m_clock(clock) {}
    std::vector<double> latenciesMs;

protected:
    bool event(QEvent* e) override
    {
        if (e->type() != ProbeEvent::type())
            return QObject::event(e);
        latenciesMs.push_back(static_cast<double>(m_clock.nsecsElapsed() - static_cast<ProbeEvent*>(e)->postedNs()) /
                              1e6);
        return true;
    }

private:
    const QElapsedTimer& m_clock;
};

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::ceil(q * v.size()) - 1));
    return v[i];
}

} // namespace

InteractionFigures measureInteraction(const DatasetSpec& spec, int widthPx, int heightPx, double seconds)
{
    MainWindow window;
    window.setDialogsEnabled(false);
    LoadResult loaded = loadDatasetIsolated(spec); // through the probe, as the window loads
    if (!loaded.dataset)
        throw LoadError(loaded.error);
    window.showDataset(std::move(*loaded.dataset));
    window.resize(widthPx, heightPx);
    window.show();
    SceneCanvas* canvas = window.canvas();
    QElapsedTimer wait;
    wait.start();
    while (canvas->frameCount() < 1 && wait.elapsed() < 120000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    // Let the first full frame settle before the drag starts.
    while (wait.elapsed() < 1500 || canvas->interacting())
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);

    QElapsedTimer clock;
    clock.start();
    ProbeReceiver probes(clock);
    std::vector<double> frameTimesMs, scales;
    int lastFrames = canvas->frameCount();
    std::atomic<qint64> releasedNs{-1}; // set by the input thread when it posts the release
    double fullFrameMs = -1.0;
    QObject::connect(canvas, &QOpenGLWidget::frameSwapped, canvas, [&] {
        if (canvas->frameCount() == lastFrames)
            return;
        lastFrames = canvas->frameCount();
        if (canvas->interacting()) {
            frameTimesMs.push_back(static_cast<double>(clock.nsecsElapsed()) / 1e6);
            scales.push_back(canvas->lastResolutionScale());
        } else if (const qint64 released = releasedNs; released >= 0 && fullFrameMs < 0.0 && !canvas->refining()) {
            // Not dragging, nothing left to refine: the full-quality frame of the last view is shown.
            fullFrameMs = static_cast<double>(clock.nsecsElapsed() - released) / 1e6;
        }
    });
    const QPointF centre(canvas->width() * 0.5, canvas->height() * 0.5);
    const double radius = 0.25 * std::min(canvas->width(), canvas->height());
    const QPointF globalOffset = canvas->mapToGlobal(QPointF(0, 0));
    // Input comes from another thread, as the window system queues it whatever the GUI thread is
    // doing: moves at 60 Hz along a circle (a steady orbit) and a probe every 10 ms, each stamped
    // when posted. A probe's wait until delivery is what any click or key would wait.
    std::atomic<bool> running{true};
    const auto post = [&](QEvent::Type type, QPointF position, Qt::MouseButtons buttons) {
        QCoreApplication::postEvent(canvas, new QMouseEvent(type, position, position, position + globalOffset,
                                                            Qt::LeftButton, buttons, Qt::NoModifier));
    };
    post(QEvent::MouseButtonPress, centre + QPointF(radius, 0), Qt::LeftButton);
    const auto dragEnd =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
    std::thread input([&] {
        const auto start = std::chrono::steady_clock::now();
        auto nextMove = start, nextProbe = start;
        bool released = false;
        while (running) {
            const auto now = std::chrono::steady_clock::now();
            if (!released && now >= dragEnd) {
                // The drag ends; probes go on while the full-quality frame is made.
                releasedNs = clock.nsecsElapsed();
                post(QEvent::MouseButtonRelease, centre, Qt::NoButton);
                released = true;
                nextMove = now + std::chrono::hours(1);
            }
            if (!released && now >= nextMove) {
                const double a = 2.0 * M_PI * std::chrono::duration<double>(now - start).count() / 4.0;
                post(QEvent::MouseMove, centre + radius * QPointF(std::cos(a), std::sin(a)), Qt::LeftButton);
                nextMove += std::chrono::milliseconds(16);
            }
            if (now >= nextProbe) {
                QCoreApplication::postEvent(&probes, new ProbeEvent(clock.nsecsElapsed()));
                nextProbe += std::chrono::milliseconds(10);
            }
            std::this_thread::sleep_until(std::min(nextMove, nextProbe));
        }
    });
    while (clock.elapsed() < static_cast<qint64>((seconds + kSettleSeconds) * 1000.0))
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    running = false;
    input.join();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    // Probes still queued count with their wait so far.
    QCoreApplication::sendPostedEvents(&probes, ProbeEvent::type());

    InteractionFigures f;
    f.eventLatencyP99Ms = percentile(probes.latenciesMs, 0.99);
    f.eventLatencyMaxMs = percentile(probes.latenciesMs, 1.0);
    std::vector<double> intervals;
    for (std::size_t i = 1; i < frameTimesMs.size(); ++i)
        intervals.push_back(frameTimesMs[i] - frameTimesMs[i - 1]);
    f.dragMsPerFrameMedian = percentile(intervals, 0.5);
    f.frames = static_cast<int>(frameTimesMs.size());
    f.probes = static_cast<int>(probes.latenciesMs.size());
    f.dragResolutionScaleMedian = percentile(scales, 0.5);
    f.fullFrameAfterReleaseMs = fullFrameMs;
    return f;
}

int runInteractionBench(int argc, char** argv)
{
    DatasetSpec spec;
    spec.phantom = true;
    double seconds = 10.0;
    int width = 1280, height = 800;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "vesalius-bench: " << a << " needs a value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--interaction") {
        } else if (a == "--ct") {
            spec.ct = value();
            spec.phantom = false;
        } else if (a == "--labels") {
            spec.labels = value();
        } else if (a == "--classes") {
            spec.classes = value();
        } else if (a == "--anatomy") {
            spec.anatomy = value();
        } else if (a == "--seconds") {
            const std::string v = value();
            const std::optional<double> parsed = parseNumber(v);
            if (!parsed || !ranges::kBenchSeconds.contains(*parsed)) {
                std::cerr << "vesalius-bench: --seconds must be in " << ranges::kBenchSeconds.text() << ", got '" << v
                          << "'\n";
                std::exit(2);
            }
            seconds = *parsed;
        } else {
            std::cerr << "vesalius-bench --interaction: unknown argument '" << a << "'\n";
            std::exit(2);
        }
    }
    useOpenGl45CoreByDefault();
    QApplication app(argc, argv);
    std::setlocale(LC_NUMERIC, "C");
    QApplication::setApplicationName("vesalius-bench-interaction"); // settings of its own
    try {
        const InteractionFigures f = measureInteraction(spec, width, height, seconds);
        std::cout << "window: " << width << "x" << height << ", drag of " << seconds << " s\n"
                  << "frames_during_drag: " << f.frames << "\nprobes: " << f.probes
                  << "\ndrag_resolution_scale_median: " << f.dragResolutionScaleMedian
                  << "\nfull_frame_after_release_ms: " << f.fullFrameAfterReleaseMs
                  << "\nevent_latency_max_ms: " << f.eventLatencyMaxMs
                  << "\nevent_latency_p99_ms: " << f.eventLatencyP99Ms
                  << "\ndrag_ms_per_frame_median: " << f.dragMsPerFrameMedian << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "vesalius-bench --interaction: " << e.what() << "\n";
        return 1;
    }
}

} // namespace ves
