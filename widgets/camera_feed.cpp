#include "camera_feed.h"

#include <QFileInfo>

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
}

CameraFeed::~CameraFeed() { finishWorker(); }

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
    finishWorker();
    m_thread = new QThread(this);
    m_thread->setObjectName(QStringLiteral("camera"));
    m_worker = new CameraWorker(*m_setup, spec, loop);
    m_worker->moveToThread(m_thread);
    connect(m_thread, &QThread::started, m_worker, &CameraWorker::run);
    // Queued: both come from the worker's thread.
    // A worker stopped and replaced may still have signals on their way: only the current one's count.
    const int run = ++m_run;
    connect(m_worker, &CameraWorker::opened, this, [this, run](const QString& description, int frames, double) {
        if (run != m_run) return;
        m_description = description;
        m_sourceFrames = frames;
        if (m_phase == Phase::Starting) setPhase(Phase::Running);
    });
    connect(m_worker, &CameraWorker::frameReady, this, [this, run] {
        if (run == m_run) takeFrame();
    });
    connect(m_worker, &CameraWorker::finished, this, [this, run](CameraEnd end, const QString& message) {
        if (run != m_run) return;
        // Frames measured before the end are still shown.
        takeFrame();
        if (m_thread) m_thread->quit();
        if (end == CameraEnd::Failed) setPhase(Phase::Failed, message);
        if (end == CameraEnd::Ended) setPhase(Phase::Ended, message);
    });
    m_description.clear();
    m_sourceFrames = -1;
    m_live = spec.kind == vision::SourceKind::Camera;
    m_taken = 0;
    setPhase(Phase::Starting);
    m_thread->start();
    return std::nullopt;
}

void CameraFeed::finishWorker() {
    if (!m_thread) return;
    // What the old worker still has on its way (an end it reached meanwhile) is not news.
    ++m_run;
    if (m_worker) m_worker->requestStop();
    m_thread->quit();
    m_thread->wait();
    // The thread has ended: nothing runs in the worker any more, and its queued signals to
    // this object are dropped with it.
    delete m_worker;
    m_worker = nullptr;
    delete m_thread;
    m_thread = nullptr;
}

void CameraFeed::stop() {
    const bool wasActive = active();
    finishWorker();
    if (wasActive) setPhase(Phase::Stopped);
}

void CameraFeed::setPaused(bool paused) {
    if (!m_worker || (m_phase != Phase::Running && m_phase != Phase::Paused)) return;
    m_worker->setPaused(paused);
    setPhase(paused ? Phase::Paused : Phase::Running);
}

void CameraFeed::takeFrame() {
    if (!m_worker) return;
    std::optional<CameraFrame> frame = m_worker->take();
    if (!frame) return;
    m_latest = std::move(frame);
    ++m_taken;
    if (m_latest->measurement.status == vision::MeasureStatus::Ok) m_staleTimer.start(kFreshFor);
    emit frameChanged();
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
