#include "camera_feed.h"

#include "camera_run.h"

#include <QDeadlineTimer>
#include <QFileInfo>

#include <algorithm>
#include <utility>

namespace rrr {

PoseOffset poseOffset(const Pose& pose, const Pose& measured) {
    return {pose.x - measured.x, pose.y - measured.y, wrapPi(pose.phi - measured.phi)};
}

CameraFeed::CameraFeed(QObject* parent) : QObject(parent) {
    m_staleTimer.setSingleShot(true);
    m_staleTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_staleTimer, &QTimer::timeout, this, [this] {
        // A timer may fire a little early: wait out the rest.
        if (freshPose()) {
            const auto left = kFreshFor - (std::chrono::steady_clock::now() - m_latest->grabbed);
            m_staleTimer.start(std::chrono::duration_cast<std::chrono::milliseconds>(left) + std::chrono::milliseconds(1));
            return;
        }
        emit freshnessChanged();
    });
    m_releaseTimer.setSingleShot(true);
    connect(&m_releaseTimer, &QTimer::timeout, this, &CameraFeed::giveUpWaiting);
}

CameraFeed::~CameraFeed() {
    // Nothing is news to the observers now.
    blockSignals(true);
    retireCurrent();
    const QDeadlineTimer deadline(kExitWait);
    for (const QPointer<CameraRun>& run : m_retiring) {
        if (!run) continue;
        // Those that end in time go now (there may be no event loop left to delete them later).
        if (run->wait(deadline)) {
            delete run.data();
            continue;
        }
        // A read that still blocks keeps its run: it deletes itself if the read returns
        // while an event loop runs, else the program ends without joining its thread. Its
        // worker knows nothing of this feed, and its connections to the feed go with it.
        qWarning("camera: a stopped read of %s has not returned; leaving it to end with the program",
                 run->spec().location.c_str());
    }
}

std::optional<QString> CameraFeed::loadSetup(const QString& path) {
    if (active()) return tr("Stop the camera before choosing another setup file.");
    try {
        vision::CameraSetup setup = vision::loadSetupFile(path.toStdString());
        m_setup = std::move(setup);
    } catch (const std::exception& e) {
        return tr("Cannot use the camera setup “%1”:\n%2").arg(QFileInfo(path).fileName(), QString::fromStdString(e.what()));
    }
    m_setupPath = QFileInfo(path).absoluteFilePath();
    return std::nullopt;
}

std::optional<QString> CameraFeed::start(const vision::SourceSpec& spec, bool loop) {
    if (active()) return tr("The camera is already running.");
    if (!m_setup) return tr("Choose a camera setup file first: it says where the markers are.");
    retireCurrent();
    m_current = new CameraRun(*m_setup, spec, loop);
    CameraWorker* worker = m_current->worker();
    // Queued: these come from the worker's thread. A stopped run is disconnected, but what it
    // sent before may still be queued: only the current run's count.
    const int run = ++m_run;
    connect(worker, &CameraWorker::opened, this, [this, run](const QString& description, int frames, double) {
        if (run != m_run) return;
        m_description = description;
        m_sourceFrames = frames;
        if (m_phase == Phase::Starting) setPhase(Phase::Running);
    });
    connect(worker, &CameraWorker::frameReady, this, [this, run] {
        if (run == m_run) takeFrame();
    });
    // Queued behind the frameReady() of the frame the worker had in hand.
    connect(worker, &CameraWorker::holding, this, [this, run] {
        if (run != m_run || m_phase != Phase::Paused) return;
        takeFrame();
        emit holding();
    });
    connect(worker, &CameraWorker::finished, this, [this, run](CameraEnd end, const QString& message) {
        if (run != m_run) return;
        // Frames measured before the end are still shown.
        takeFrame();
        // Its thread ends by itself now.
        retireCurrent();
        if (end == CameraEnd::Failed) setPhase(Phase::Failed, message);
        if (end == CameraEnd::Ended) setPhase(Phase::Ended, message);
    });
    m_description.clear();
    m_sourceFrames = -1;
    m_live = spec.kind == vision::SourceKind::Camera;
    m_taken = 0;
    restartAverage();
    setPhase(Phase::Starting);
    startWhenFree();
    return std::nullopt;
}

void CameraFeed::startWhenFree() {
    if (!m_current || m_current->started()) return;
    std::erase_if(m_retiring, [](const QPointer<CameraRun>& r) { return !r || r->done(); });
    const vision::SourceSpec& spec = m_current->spec();
    const bool held = std::any_of(m_retiring.begin(), m_retiring.end(),
                                  [&spec](const QPointer<CameraRun>& r) { return vision::sameSource(r->spec(), spec); });
    if (held) {
        if (!m_releaseTimer.isActive()) m_releaseTimer.start(m_releaseWait);
        setWaiting(true);
        return;
    }
    m_releaseTimer.stop();
    setWaiting(false);
    m_current->start();
}

void CameraFeed::giveUpWaiting() {
    if (!m_current || m_current->started()) return;
    const vision::SourceSpec spec = m_current->spec();
    retireCurrent();
    const QString what = spec.kind == vision::SourceKind::Camera
                             ? QString::fromStdString(vision::FrameSource::cameraDevice(spec.location))
                             : QString::fromStdString(spec.location);
    setPhase(Phase::Failed, tr("%1 is still held by the stopped read, which has not returned for %2 s (is the device hung?)")
                                .arg(what)
                                .arg(m_releaseWait.count() / 1000.0));
}

void CameraFeed::setWaiting(bool waiting) {
    if (waiting == m_waiting) return;
    m_waiting = waiting;
    emit waitingChanged(waiting);
}

void CameraFeed::retireCurrent() {
    m_releaseTimer.stop();
    setWaiting(false);
    if (!m_current) return;
    // What the old worker still has on its way (an end it reached meanwhile) is not news.
    ++m_run;
    CameraRun* run = std::exchange(m_current, nullptr);
    disconnect(run->worker(), nullptr, this, nullptr);
    if (!run->started()) {
        delete run;
        return;
    }
    run->retire();
    if (run->done()) return;
    m_retiring.emplace_back(run);
    // A start waiting for this source goes on when the read returns.
    connect(run, &CameraRun::ended, this, &CameraFeed::startWhenFree);
}

int CameraFeed::retiring() const {
    return static_cast<int>(std::count_if(m_retiring.begin(), m_retiring.end(),
                                          [](const QPointer<CameraRun>& r) { return r && !r->done(); }));
}

void CameraFeed::stop() {
    const bool wasActive = active();
    retireCurrent();
    if (wasActive) setPhase(Phase::Stopped);
}

void CameraFeed::setPaused(bool paused) {
    if (!m_current || (m_phase != Phase::Running && m_phase != Phase::Paused)) return;
    m_current->worker()->setPaused(paused);
    setPhase(paused ? Phase::Paused : Phase::Running);
}

void CameraFeed::takeFrame() {
    if (!m_current) return;
    std::optional<CameraFrame> frame = m_current->worker()->take();
    if (!frame) return;
    m_latest = std::move(frame);
    ++m_taken;
    if (m_latest->measurement.status == vision::MeasureStatus::Ok) m_staleTimer.start(kFreshFor);
    const bool averaged = m_latest->grabbed > m_averageSince &&
                          m_average.add(m_latest->measurement) != vision::PoseAverage::Added::Skipped;
    emit frameChanged();
    if (averaged) emit averageChanged();
}

void CameraFeed::setAverageFrames(int frames) {
    if (frames == m_average.frames()) return;
    m_average.setFrames(frames);
    emit averageChanged();
}

void CameraFeed::restartAverage() {
    m_average.restart();
    m_averageSince = std::chrono::steady_clock::now();
    emit averageChanged();
}

std::optional<Pose> CameraFeed::measuredPose() const {
    if (!m_latest || m_latest->measurement.status != vision::MeasureStatus::Ok) return std::nullopt;
    return m_latest->measurement.platform.pose;
}

std::optional<Pose> CameraFeed::freshPose() const {
    const std::optional<Pose> pose = measuredPose();
    if (!pose || std::chrono::steady_clock::now() - m_latest->grabbed > kFreshFor) return std::nullopt;
    return pose;
}

void CameraFeed::setPhase(Phase phase, const QString& message) {
    m_message = message;
    if (phase == m_phase) return;
    m_phase = phase;
    emit phaseChanged(phase);
}

}  // namespace rrr
