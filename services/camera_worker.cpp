#include "camera_worker.h"

#include <QThread>

#include <exception>
#include <utility>

namespace rrr {

using Clock = std::chrono::steady_clock;

CameraWorker::CameraWorker(vision::CameraSetup setup, vision::SourceSpec spec, bool loop)
    : m_setup(std::move(setup)), m_spec(std::move(spec)), m_loop(loop) {
    qRegisterMetaType<rrr::CameraEnd>();
}

std::optional<CameraFrame> CameraWorker::take() {
    const std::lock_guard lock(m_mutex);
    std::optional<CameraFrame> frame = std::move(m_latest);
    m_latest.reset();
    return frame;
}

double CameraWorker::rate(Clock::time_point now) {
    // The frames of the last second (at least two): a steady number at any rate.
    m_times.push_back(now);
    while (m_times.size() > 2 && now - m_times.front() > std::chrono::seconds(1)) m_times.pop_front();
    if (m_times.size() < 2) return 0.0;
    const double span_s = std::chrono::duration<double>(m_times.back() - m_times.front()).count();
    return span_s > 0 ? static_cast<double>(m_times.size() - 1) / span_s : 0.0;
}

void CameraWorker::publish(CameraFrame frame) {
    bool wasEmpty = false;
    {
        const std::lock_guard lock(m_mutex);
        if (m_latest) ++m_dropped;
        wasEmpty = !m_latest;
        frame.dropped = m_dropped;
        m_latest = std::move(frame);
    }
    if (wasEmpty) emit frameReady();
}

void CameraWorker::run() {
    // An exception must not leave this thread (it would end the program): it ends the run.
    try {
        runSource();
    } catch (const std::exception& e) {
        emit finished(CameraEnd::Failed, tr("the camera stopped: %1").arg(QString::fromLocal8Bit(e.what())));
    }
}

void CameraWorker::runSource() {
    vision::FrameSource source;
    source.setExpectedSize(m_setup.camera.width, m_setup.camera.height);
    if (const std::optional<std::string> error = source.open(m_spec)) {
        emit finished(CameraEnd::Failed, QString::fromStdString(*error));
        return;
    }
    emit opened(QString::fromStdString(source.description()), source.frameCount(), source.nominalRate_hz());
    bool held = false;
    while (!m_stop) {
        if (m_paused) {
            if (!std::exchange(held, true)) emit holding();
            // Off the GUI thread: waiting here blocks nothing but this loop.
            QThread::msleep(20);
            continue;
        }
        held = false;
        vision::Frame f = source.read();
        if (f.status == vision::FrameStatus::End) {
            if (m_loop && source.rewind()) continue;
            emit finished(CameraEnd::Ended, QString::fromStdString(source.description() + ": no more frames"));
            return;
        }
        if (f.status == vision::FrameStatus::Failed) {
            emit finished(CameraEnd::Failed, QString::fromStdString(f.message));
            return;
        }
        CameraFrame frame;
        frame.grabbed = Clock::now();
        frame.measurement = vision::measureImage(m_setup, f.image);
        frame.image = std::move(f.image);
        frame.index = f.index;
        frame.name = QString::fromStdString(f.name);
        frame.rate_hz = rate(Clock::now());
        ++m_measured;
        publish(std::move(frame));
    }
    emit finished(CameraEnd::Stopped, {});
}

}  // namespace rrr
