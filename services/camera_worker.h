#pragma once
//! Grabs and measures camera frames on its own thread (QtCore only): opens the source, reads
//! frames as fast as it gives them (a camera at its rate, a file or folder as fast as it is
//! read), measures each one and keeps only the latest for the GUI. A frame the GUI has not
//! taken when the next one is measured is dropped, so nothing queues up: at most one
//! frameReady() is pending at any time.

#include "vision/camera_setup.h"
#include "vision/frame_source.h"
#include "vision/image.h"
#include "vision/measure.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>

namespace rrr {

//! One measured frame, as the GUI gets it.
struct CameraFrame {
    vision::Image image;  //!< 8-bit BGR or grey, as grabbed
    vision::Measurement measurement;
    int index = -1;  //!< 0 for the source's first frame
    QString name;    //!< the image file of a folder's frame
    std::chrono::steady_clock::time_point grabbed;
    double rate_hz = 0.0;  //!< frames measured per second, over the last second or so
    qint64 dropped = 0;    //!< frames measured since the start that the GUI never took
};

//! How a worker's run ended.
enum class CameraEnd {
    Stopped,  //!< requestStop()
    Ended,    //!< a file or folder ran out of frames (and was not looped)
    Failed,   //!< the source could not be opened or died; the message says why
};

class CameraWorker : public QObject {
    Q_OBJECT
public:
    //! `loop`: a file or folder starts again from its first frame at its end.
    CameraWorker(vision::CameraSetup setup, vision::SourceSpec spec, bool loop);

    //! From any thread: run() returns after the frame in hand.
    void requestStop() { m_stop = true; }
    //! From any thread: no frames are read while paused.
    void setPaused(bool paused) { m_paused = paused; }
    //! From any thread: the latest measured frame, once (then nothing until the next).
    std::optional<CameraFrame> take();
    //! From any thread: frames measured since run() began, taken or dropped.
    qint64 measured() const { return m_measured.load(); }

public slots:
    //! Opens the source and runs until stopped, ended or failed (then finished()).
    void run();

signals:
    //! The source is open: its description, its frames (-1 unknown) and declared rate [Hz].
    void opened(const QString& description, int frames, double rate_hz);
    //! A frame waits in take() (emitted when there was none waiting).
    void frameReady();
    //! Paused, with the frame that was in hand already published (its frameReady() emitted
    //! before this): no frame comes until resumed. Once each time the worker pauses.
    void holding();
    void finished(rrr::CameraEnd end, const QString& message);

private:
    void runSource();
    void publish(CameraFrame frame);
    double rate(std::chrono::steady_clock::time_point now);

    const vision::CameraSetup m_setup;
    const vision::SourceSpec m_spec;
    const bool m_loop;
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_paused{false};
    std::atomic<qint64> m_measured{0};
    std::mutex m_mutex;
    std::optional<CameraFrame> m_latest;  // guarded by m_mutex
    qint64 m_dropped = 0;                 // guarded by m_mutex
    std::deque<std::chrono::steady_clock::time_point> m_times;  // worker thread only
};

}  // namespace rrr

Q_DECLARE_METATYPE(rrr::CameraEnd)
