#pragma once
//! GRBL 1.1 controller on a serial line (a real port or any path, e.g. a pty).
//! M1..M3 are the GRBL axes X, Y, Z; one GRBL "mm" is one crank degree (machine steps
//! divided by steps per degree, so inverted motors read negated).

#include "drive/clock_timer.h"
#include "drive/grbl_link.h"
#include "drive/grbl_protocol.h"
#include "drive/machine.h"

#include <memory>

namespace rrr::drive {

//! Serial speed and the timeouts of the GRBL link.
struct GrblOptions {
    qint32 baud = 115200;
    //! Wait for the banner after opening (an Arduino reboots on open); then a soft reset
    //! asks for it again, and a second silence means no GRBL there [ms].
    int bannerWait_ms = 2500;
    //! Connected and no valid answer (or nothing written) for this long: machine lost [ms].
    int answerTimeout_ms = 2000;
    //! Status query period; GRBL recommends at most 5 Hz [ms].
    int pollInterval_ms = 200;
    //! A move that makes no progress for this long (and longer than three step periods at
    //! its speed) while the controller reports Run or Jog is stuck [ms].
    int stallTimeout_ms = 3000;
    //! Keep DTR up when the port closes (clear HUPCL), so that later opens do not reboot
    //! an Arduino; the first open after plugging in still does.
    bool keepDtr = false;
    //! After each M3 / M5 the motion waits this long at rest (a `G4 P` dwell queued behind
    //! the M-code) for the pen's electromagnet to pull in or let go [s], 0 to 5. 0.15 s:
    //! a small solenoid or magnet moves in 20–50 ms and the pen then bounces for a few
    //! tens of ms more; three times that keeps the first and last millimetre of a stroke
    //! clean and costs little (the pen changes only where the path stops anyway).
    double penSettle_s = 0.15;
};

//! The largest pen settle time the drive takes [s].
constexpr double kMaxPenSettle_s = 5.0;

//! The GRBL backend: character-counting streaming (GrblLink), status polling, motion
//! supervision (a move is done only when GRBL is Idle at its target), loss detection.
class GrblMachine : public Machine {
    Q_OBJECT
public:
    //! `portPath`: a serial device or any path (e.g. a pty); nothing opens before connectMachine().
    //! Every timeout (banner, answers, status polls, stalls, the E-stop's waits) runs on
    //! `clock` (steadyClock() when none).
    GrblMachine(const QString& portPath, const GrblOptions& options, const MotorSet& motors,
                std::shared_ptr<const Clock> clock = nullptr, QObject* parent = nullptr);
    ~GrblMachine() override;

    QString description() const override;
    QString stateKey() const override;
    QString portName() const override;
    void connectMachine() override;
    void disconnectMachine() override;
    void cancelJog() override;
    void emergencyStop() override;
    void refresh() override;
    void hold() override;
    void resume() override;
    void reset() override;
    void home() override;
    void unlock() override;
    void setZero(const Steps& position) override;
    void configure() override;
    //! `$$`, idle or in alarm only.
    void readSettings() override;
    void cancelRun() override;
    double penSettle_s() const override { return m_options.penSettle_s; }

    //! The banner at connect came without our reset and the first report was at zero: the
    //! board has just booted (an Arduino reboots when its port opens) and its position is
    //! not the one it had.
    bool startedFresh() const override { return m_startedFresh; }
    //! Bytes of sent, not yet acknowledged lines: what GRBL's RX buffer holds by our count.
    int bufferedBytes() const { return m_link.bufferedBytes(); }
    //! Bytes handed to the port since connecting (tests check nothing follows a loss).
    qint64 bytesSent() const { return m_link.bytesSent(); }
    //! Lines read since connecting (tests wait on it for an answer to come in).
    qint64 linesRead() const { return m_link.linesRead(); }
    //! Sends one G-code or '$' line with character-counting flow control.
    void sendCommand(const QByteArray& line);

protected:
    //! PenTravel::Up sends M5 and the settle dwell first; the move goes out once GRBL has
    //! acknowledged them (an error there ends the move before anything turns).
    Refused startMove(const Steps& target, double speed_deg_s, PenTravel pen) override;
    Refused startJog(const Steps& target, double speed_deg_s, bool continuous) override;
    //! Streams the run as `G1` lines (absolute crank degrees, feed per segment) with
    //! character counting, then `G4 P0`: done when GRBL is idle at the last knot.
    Refused startRun(const CrankRun& run) override;
    void motionOverdue(const QString& why) override;

private:
    //! What a queued line is, so that its answer is understood.
    enum class Tag { Plain, Move, MoveSync, Jog, Setting, ReadSettings, SetZero, Home, Unlock, Offsets, RunLine, RunPen, RunDwell, PenUp, PenSettle };
    //! Where the connection is. Positions are reported only once the work offsets are
    //! known (`$#`, or a report carrying WCO): MPos alone is not the crank angle.
    enum class LinkPhase { Closed, AwaitBanner, AwaitBannerAfterReset, AwaitFirstStatus, AwaitOffsets, Up };
    //! Where the motion in progress is (one state machine instead of flags).
    enum class Motion {
        None,
        PenLift,         //!< M5 and its dwell sent before a travel move, which waits in m_heldMove
        Sent,            //!< motion line queued or sent, not acknowledged
        SentCancelled,   //!< a cancel came before the jog was acknowledged
        Running,         //!< acknowledged; moving (jog) or waiting for G4 P0 (move)
        Cancelling,      //!< jog cancel sent; waiting for Idle
        Settling,        //!< G4 P0 acknowledged: waiting for a report of Idle at the target
        RunStopping,     //!< a run is being stopped (feed hold, then soft reset)
    };
    //! The E-stop sequence.
    enum class Stop { None, Holding, Resetting };

    //! The lines of a run (dropped together when it stops).
    static bool isRunTag(int tag);
    [[nodiscard]] std::optional<QString> queue(const QByteArray& text, Tag tag, bool sync = false);
    void writeRealtime(char byte);
    void onAnswer(const GrblLink::Line& line, bool ok, int code);
    void onUnexpectedAnswer(bool ok, int code);
    void onLine(const QByteArray& line);
    void onStatus(const grbl::StatusReport& report);
    void onBanner();
    void onBannerTimeout();
    //! The E-stop's or the run stop's wait ran out (hold not stopped, reset not answered).
    void onStopTimeout();
    void onAlarm(int code);
    void askOffsets();
    void superviseMotion();
    void lose(const QString& why);
    void dropMotionState();
    void beginMotion(const Steps& target, double speed_deg_s);
    //! Stops the run with feed hold then soft reset (nothing can resume); it ends with
    //! `end` once GRBL has restarted.
    void stopRun(MotionEnd end, const QString& detail, int knot, bool penChange = false);
    void trackRun(const Steps& steps);
    QString runLineText(int knot) const;
    QByteArray axisWords(const std::array<double, 3>& deg) const;
    double feedFor(const Steps& target, double speed_deg_s) const;
    //! `G4 P<settle>`, or empty when the pen needs no settling.
    QByteArray settleLine() const;
    //! `G4 P<seconds>`: GRBL 1.1 reads a dwell's P in seconds (not milliseconds, as Marlin).
    static QByteArray dwellLine(double seconds);
    //! Queues the move's G1 and G4 P0 (after the pen went up, for a travel move).
    [[nodiscard]] std::optional<QString> sendMove(const QByteArray& line);
    //! The lines of a move, a jog, a run queued for the link (the link is up); the link's
    //! refusal otherwise, nothing left queued.
    [[nodiscard]] std::optional<QString> queueMove(const Steps& target, double speed_deg_s, PenTravel pen);
    [[nodiscard]] std::optional<QString> queueJog(const Steps& target, double speed_deg_s, bool continuous);
    [[nodiscard]] std::optional<QString> queueRun(const CrankRun& run);

    QString m_path;
    GrblOptions m_options;
    GrblLink m_link;
    ClockTimer m_pollTimer;
    ClockTimer m_bannerTimer;
    ClockTimer m_stopTimer;
    ClockStopwatch m_lastProgress;
    std::array<double, 3> m_wco{};
    bool m_wcoKnown = false;
    std::array<double, 3> m_g54{};
    std::array<double, 3> m_g92{};
    LinkPhase m_linkPhase = LinkPhase::Closed;
    Motion m_motion = Motion::None;
    //! What the motion in progress is.
    enum class Kind { Move, StepJog, HeldJog, Run };
    Kind m_kind = Kind::Move;
    Stop m_stop = Stop::None;
    //! The stop sequence in progress ends a run, not an E-stop.
    bool m_stopForRun = false;
    //! Run lines acknowledged `ok`; line k carries knot k (line 0 is the G90 before them).
    int m_runAcked = 0;
    //! Pen states of the run's M3/M5 lines not yet acknowledged, in order (GRBL answers an
    //! M3 or M5 once its planner has run empty: the pen then moves at rest).
    std::vector<std::pair<bool, int>> m_penLines;
    std::size_t m_penAcked = 0;
    //! A travel move's line, sent once the pen is up.
    QByteArray m_heldMove;
    struct RunEnd {
        MotionEnd end;
        QString detail;
        int knot;
        bool penChange = false;  //!< at the pen command before segment knot + 1
    };
    std::optional<RunEnd> m_runEnd;
    bool m_resetExpected = false;
    //! GRBL raised alarm 3 on the soft reset of the stop sequence in progress.
    bool m_resetAlarm = false;
    bool m_bootBanner = false;
    bool m_startedFresh = false;
    std::optional<Steps> m_zeroPending;
    bool m_zeroAcked = false;
    int m_stallLimit_ms = 3000;
    int m_unexpectedOks = 0;
    int m_badStatus = 0;
    int m_garbageLines = 0;
    int m_configLeft = 0;
    QString m_configError;
    std::optional<std::map<int, QString>> m_settingsRead;  //!< `$$` sent: the values so far
    QByteArray m_lastReport;  //!< the last status report passed on as traffic
};

}  // namespace rrr::drive
