#pragma once
//! The timeline of a path: plays its sampled trajectory on the robot model in real time
//! (scaled by a speed), pauses, steps, scrubs and loops. A QTimer ticks at 60 frames per
//! second and the time comes from a QElapsedTimer, so a late frame never slows the motion
//! down and nothing waits. QtCore only.

#include "path_model.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace rrr {

class PathPlayer : public QObject {
    Q_OBJECT
public:
    enum class Phase { Stopped, Playing, Paused };

    //! Plays `path`'s samples on its robot model; owns neither.
    explicit PathPlayer(PathModel* path, QObject* parent = nullptr);

    Phase phase() const { return m_phase; }
    bool playing() const { return m_phase == Phase::Playing; }
    //! Path time shown [s], in [0, duration].
    double time() const { return m_time; }
    double duration() const { return m_path->duration(); }
    //! The sample shown, or -1 before anything was shown.
    long sampleIndex() const { return m_index; }
    //! Playback speed, clamped to [kMinSpeed, kMaxSpeed].
    double speed() const { return m_speed; }
    bool loop() const { return m_loop; }
    //! The frame timer runs: only while playing, so that nothing moves the time otherwise.
    bool ticking() const { return m_timer.isActive(); }

    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 10.0;
    static constexpr int kFrameInterval_ms = 16;  //!< ≈ 60 frames per second
    //! What step() moves by, in path time [s]: one frame at ×1.
    static constexpr double kStep_s = 1.0 / 60.0;

public slots:
    //! Plays from the present time (from the start when at the end and not looping).
    void play();
    void pause();
    void togglePlay();
    //! Back to the start, stopped.
    void stop();
    //! One frame forwards (`frames` > 0) or backwards, paused.
    void step(int frames = 1);
    //! Shows the sample at time t (clamped); keeps playing from there when playing.
    void seek(double t);
    void setSpeed(double speed);
    void setLoop(bool on);

signals:
    void timeChanged(double t);
    void phaseChanged(Phase phase);
    void speedChanged(double speed);
    void loopChanged(bool on);

private:
    void tick();
    void show(double t);
    void setPhase(Phase phase);
    void restartClock();
    void pathChanged();

    PathModel* m_path;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_clockStart = 0.0;  // path time when m_clock was started [s]
    double m_time = 0.0;
    long m_index = -1;
    double m_speed = 1.0;
    bool m_loop = false;
    Phase m_phase = Phase::Stopped;
};

}  // namespace rrr
