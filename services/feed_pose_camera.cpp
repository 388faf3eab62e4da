#include "feed_pose_camera.h"

#include "camera_feed.h"

namespace rrr {

using Clock = std::chrono::steady_clock;

control::PoseReading poseReadingOf(const vision::Measurement& m) {
    control::PoseReading r;
    r.ok = m.status == vision::MeasureStatus::Ok;
    r.message = m.message;
    if (!r.ok) {
        if (r.message.empty()) r.message = std::string(vision::toString(m.status));
        return r;
    }
    r.pose = m.platform.pose;
    const Eigen::Matrix3d& c = m.platform.error.covariance;
    // A fit without residuals (too few corners, a perfect frame) gives no covariance worth using.
    if (c.allFinite() && c(0, 0) > 0 && c(1, 1) > 0 && c(2, 2) > 0) r.covariance = c;
    return r;
}

control::PoseReading poseReadingOf(const vision::AveragedPose& a) {
    control::PoseReading r;
    r.ok = true;
    r.pose = a.pose;
    const Eigen::Matrix3d& c = a.covariance;
    if (c.allFinite() && c(0, 0) > 0 && c(1, 1) > 0 && c(2, 2) > 0) r.covariance = c;
    return r;
}

FeedPoseCamera::FeedPoseCamera(CameraFeed* feed, QObject* parent) : QObject(parent), m_feed(feed) {
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, &FeedPoseCamera::onTimer);
    connect(m_feed, &CameraFeed::frameChanged, this, &FeedPoseCamera::onFrame);
    connect(m_feed, &CameraFeed::phaseChanged, this, &FeedPoseCamera::onPhase);
    connect(m_feed, &QObject::destroyed, this, [this] {
        failAll(tr("the camera was closed"));
        m_feed = nullptr;
    });
}

FeedPoseCamera::~FeedPoseCamera() { failAll(tr("the camera was closed")); }

std::optional<QString> FeedPoseCamera::unavailable() const {
    if (!m_feed) return tr("the camera was closed");
    using Phase = CameraFeed::Phase;
    switch (m_feed->phase()) {
    case Phase::Starting:
    case Phase::Running:
    case Phase::Paused: return std::nullopt;
    case Phase::Idle: return tr("the camera is not running: start it in the Camera dock");
    case Phase::Stopped: return tr("the camera is stopped: start it in the Camera dock");
    case Phase::Ended: return tr("the camera source has ended (%1)").arg(m_feed->message());
    case Phase::Failed: return tr("the camera failed: %1").arg(m_feed->message());
    }
    return std::nullopt;
}

void FeedPoseCamera::measure(std::function<void(const control::PoseReading&)> done) {
    if (const std::optional<QString> why = unavailable()) {
        control::PoseReading r;
        r.message = why->toStdString();
        done(r);
        return;
    }
    Request q;
    q.done = std::move(done);
    q.since = Clock::now();
    q.deadline = q.since + m_timeout;
    q.skip = m_feed->live() ? 1 : 0;
    m_pending.push_back(std::move(q));
    m_feed->restartAverage();
    armTimer();
}

void FeedPoseCamera::onFrame() {
    if (!m_feed || m_pending.empty() || !m_feed->latest()) return;
    const CameraFrame& frame = *m_feed->latest();
    const bool measured = frame.measurement.status == vision::MeasureStatus::Ok;
    std::vector<std::pair<Request, control::PoseReading>> answered;
    bool restart = false;
    for (auto it = m_pending.begin(); it != m_pending.end();) {
        // Only frames grabbed after the request: the one on display may predate the move's end.
        if (frame.grabbed <= it->since) {
            ++it;
            continue;
        }
        if (it->skip > 0) {
            --it->skip;
            restart = true;  // a buffered frame: the average starts after it
            ++it;
            continue;
        }
        std::optional<control::PoseReading> reading;
        if (!measured && !it->counted) {
            reading = poseReadingOf(frame.measurement);  // why this frame gives no pose
        } else if (measured) {
            it->counted = true;
            const std::optional<vision::AveragedPose> average = m_feed->averagedPose();
            if (average && average->frames >= m_feed->averageFrames()) {
                const vision::AverageCheck check =
                    m_robotSize > 0 ? vision::checkAverage(average, m_feed->averageFrames(), m_robotSize, m_units) : vision::AverageCheck{};
                if (check.verdict == vision::AverageVerdict::Ok) {
                    reading = poseReadingOf(*average);
                } else {
                    reading = control::PoseReading{};
                    reading->message = check.message;
                }
            }
        }
        if (reading) {
            answered.emplace_back(std::move(*it), std::move(*reading));
            it = m_pending.erase(it);
        } else {
            ++it;
        }
    }
    if (restart) m_feed->restartAverage();
    if (answered.empty()) return;
    armTimer();
    for (const auto& [q, reading] : answered) q.done(reading);
}

void FeedPoseCamera::onPhase() {
    if (m_pending.empty()) return;
    // Still running (paused, say): the frame may yet come before the deadline.
    if (const std::optional<QString> why = unavailable()) failAll(*why);
}

void FeedPoseCamera::onTimer() {
    const Clock::time_point now = Clock::now();
    std::vector<Request> late;
    for (auto it = m_pending.begin(); it != m_pending.end();) {
        if (it->deadline <= now) {
            late.push_back(std::move(*it));
            it = m_pending.erase(it);
        } else {
            ++it;
        }
    }
    armTimer();
    if (late.empty()) return;
    const double seconds = std::chrono::duration<double>(m_timeout).count();
    QString why = tr("no frame from the camera in %1 s").arg(QString::number(seconds, 'g', 3));
    if (m_feed && m_feed->averagedPose())
        why = tr("only %1 of the %2 frames to average came from the camera in %3 s")
                  .arg(m_feed->averagedPose()->frames)
                  .arg(m_feed->averageFrames())
                  .arg(QString::number(seconds, 'g', 3));
    if (m_feed && m_feed->phase() == CameraFeed::Phase::Paused) why += tr(" (it is paused)");
    control::PoseReading r;
    r.message = why.toStdString();
    for (const Request& q : late) q.done(r);
}

void FeedPoseCamera::failAll(const QString& why) {
    std::vector<Request> all = std::move(m_pending);
    m_pending.clear();
    m_timer.stop();
    control::PoseReading r;
    r.message = why.toStdString();
    for (const Request& q : all) q.done(r);
}

void FeedPoseCamera::armTimer() {
    if (m_pending.empty()) {
        m_timer.stop();
        return;
    }
    Clock::time_point first = m_pending.front().deadline;
    for (const Request& q : m_pending) first = std::min(first, q.deadline);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(first - Clock::now());
    // A timer may fire a little early: onTimer() re-arms for what is not yet due.
    m_timer.start(std::max(left, std::chrono::milliseconds(0)) + std::chrono::milliseconds(1));
}

}  // namespace rrr
