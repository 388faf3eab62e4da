#pragma once
//! A GRBL 1.1 controller emulated on a pty pair, for tests and benchmarks: the driver
//! opens slavePath() with a real QSerialPort. Motion advances in (optionally scaled) real
//! time; the 128-byte receive buffer is modelled and overruns are recorded.
//! By default it is a polite GRBL 1.1h; a Fault makes it misbehave from the start, from a
//! given moment (setFault), or some time after the next motion line (armFault), so that a
//! driver can be tested against controllers that fail mid-move.

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace rrr::test {

class GrblEmulator {
public:
    //! Ways to misbehave. A persistent fault lasts until setFault() replaces it.
    enum class Fault {
        None,          //!< a polite GRBL 1.1h
        Silent,        //!< hung: input read and dropped, nothing sent; planned motion runs on
        Garbage,       //!< random bytes at garbageRate_Bps that never form a GRBL line
        UnsolicitedOk, //!< `ok` lines nobody asked for at unsolicitedOk_Hz, besides the answers
        MalformedStatus, //!< status reports broken as `malformation` says
        HugeStatus,    //!< status coordinates written as `hugeNumber` (see hugeField, hugeAxis)
        ErrorOnMotion, //!< motion lines answered `error:<motionErrorCode>`, nothing moves
        AckWithoutMotion, //!< motion lines answered `ok`, nothing moves: Idle where it was
        ErrorOnSpindle, //!< M3 answered `error:<spindleErrorCode>` (a build without spindle control)
        //! Run or Jog for ever: the motors stop where they are (or, stuckReachesTarget, at the
        //! target) and the state never returns to Idle; jog cancel and feed hold are ignored,
        //! a soft reset ends it (the fault stays for the next motion).
        Stuck,
        // One-shot faults: they act once, when they fire, and leave the persistent one as is.
        Reboot,        //!< reboot() with rebootKeepsPosition
        Alarm,         //!< raiseAlarm(alarmCode)
        Unplug,        //!< unplug()
    };
    //! How MalformedStatus breaks a report.
    enum class Malformation {
        NoPosition,     //!< `<Idle|Bf:15,128|FS:0,0>`: neither MPos nor WPos
        LetterInNumber, //!< `MPos:0.0O0,…`: a letter O in the first coordinate
        TwoAxes,        //!< `MPos:0.000,0.000`: a field short of a value
        UnknownState,   //!< `<Flying|MPos:…>`
        Truncated,      //!< the line cut in the middle, no closing '>'
        Rotate,         //!< each report the next of the five above, in that order
    };
    //! Where HugeStatus puts its number.
    enum class HugeField {
        MPos,  //!< in MPos
        WPos,  //!< reports WPos instead of MPos (as with $10=0), holding the number
        WCO,   //!< in WCO, sent with every report
    };

    struct Options {
        //! Motion runs this many times faster than its feed (fast mode for long tests).
        double timeScale = 1.0;
        //! Print the banner as soon as the emulator starts (like a board already booted).
        bool bannerOnStart = false;
        //! Planner blocks (GRBL: 15 usable on an Uno).
        int plannerBlocks = 15;
        //! Steps per degree ($100..$102) at start.
        double stepsPerDegree = 200.0 * 122.0 / 28.0 / 360.0;
        //! Answer nothing at all (a dead or wrong device).
        bool mute = false;

        //! Misbehaviour in force from the start or, with faultAfterMotion_ms >= 0, armed to
        //! fire that long [ms] after the first motion line ($J=, G0, G1) arrives. Faults
        //! combine with the slow link and the auto-reset, not with each other.
        Fault fault = Fault::None;
        int faultAfterMotion_ms = -1;
        //! Garbage: its rate [bytes/s], whether '\n' occurs among the bytes, and whether the
        //! real answers still go out between them (line noise) or not (a babbling device).
        int garbageRate_Bps = 2000;
        bool garbageNewlines = true;
        bool garbageKeepsAnswers = false;
        //! Seed of the garbage bytes: runs are reproducible.
        unsigned seed = 8;
        //! UnsolicitedOk: `ok` lines per second.
        double unsolicitedOk_Hz = 50.0;
        //! MalformedStatus: which break.
        Malformation malformation = Malformation::Rotate;
        //! HugeStatus: the text written for a coordinate, in the field and on the axis
        //! (0..2; -1: all three) chosen. Any text: "1e300", "-999999999999999999999.000"…
        std::string hugeNumber = "1e300";
        HugeField hugeField = HugeField::MPos;
        int hugeAxis = -1;
        //! ErrorOnMotion: the code (15: jog target exceeds machine travel).
        int motionErrorCode = 15;
        //! ErrorOnSpindle: the code (20: unsupported command).
        int spindleErrorCode = 20;
        //! Stuck: reach the target, yet still report Run/Jog; acknowledge G4 P0 anyway (a
        //! real dwell waits for the planner to run empty, so by default it never comes).
        bool stuckReachesTarget = false;
        bool stuckAcksDwell = false;
        //! Reboot: keep the position and work offsets (false: all zero, as after a power cycle).
        bool rebootKeepsPosition = false;
        //! Alarm: the code (1: hard limit).
        int alarmCode = 1;

        //! A slow link: output limited to this many bytes/s (0: as fast as the pty goes), and
        //! with throttleInput the bytes are taken from the line no faster either.
        int linkRate_Bps = 0;
        bool throttleInput = false;

        //! An Arduino that resets when the port is opened (DTR): the emulator does not hold
        //! the slave open, notices each open, drops what arrives while the bootloader runs
        //! (bootDelay_ms; a real Uno takes about 1.5 s) and then sends the banner with MPos
        //! and WCO zero. Nothing is sent while no one has the port open. bannerOnStart is
        //! ignored. Off: the slave is held open and the position survives a reopen.
        bool autoResetOnOpen = false;
        int bootDelay_ms = 150;
    };

    explicit GrblEmulator(const Options& options);
    ~GrblEmulator();
    GrblEmulator(const GrblEmulator&) = delete;
    GrblEmulator& operator=(const GrblEmulator&) = delete;

    //! Path of the pty slave for the driver to open.
    const std::string& slavePath() const { return m_slavePath; }

    //! Pulls the cable: the master side closes and the emulator stops.
    void unplug();
    //! Raises `ALARM:code` as a limit switch would (motion stops).
    void raiseAlarm(int code);
    //! Restarts spontaneously, as a brown-out or watchdog would: motion stops at once (no
    //! ALARM:3), queues and parser state go, the banner is sent; settings survive. Without
    //! `keepPosition` MPos and WCO read zero afterwards.
    void reboot(bool keepPosition);
    //! Slows the link from now on (see Options::linkRate_Bps; 0: full speed again).
    void setLinkRate(int bytesPerSecond, bool throttleInput);
    //! Misbehaves from now on (Fault::None: polite again); cancels an armed fault. A one-shot
    //! fault acts at once and leaves the persistent one in force.
    void setFault(Fault fault);
    //! Arms `fault` to fire `delay_ms` after the next motion line arrives (e.g. mid-move);
    //! replaces an armed fault that has not fired yet.
    void armFault(Fault fault, int delay_ms);
    //! Arms `fault` to fire `delay_ms` after the next M3 is carried out (the pen just went
    //! down); replaces an armed fault that has not fired yet.
    void armFaultOnSpindle(Fault fault, int delay_ms);

    // Observations (thread-safe).
    std::array<std::int64_t, 3> positionSteps() const;
    std::string stateName() const;
    bool rxOverrun() const { return m_overrun.load(); }
    int maxRxFill() const { return m_maxFill.load(); }
    std::vector<std::string> lines() const;
    int realtimeCount(unsigned char byte) const;
    double setting(int number) const;
    std::size_t bytesReceivedAfterUnplug() const { return m_afterUnplug.load(); }
    //! Monotonic time [ns] of the first byte of the most recent line starting with "$J=".
    std::int64_t lastJogLineTime() const { return m_lastJogTime.load(); }
    //! Monotonic time [ns] of the most recent jog-cancel byte.
    std::int64_t lastCancelTime() const { return m_lastCancelTime.load(); }
    //! The persistent fault in force (an armed one counts once it has fired).
    Fault fault() const;
    //! How many times a fault took effect (setFault, or an armed fault firing).
    int faultsFired() const;
    //! Bytes read from the line, including those a fault dropped.
    std::size_t bytesReceived() const;
    //! Bytes written to the line (answers, garbage and all).
    std::size_t bytesSent() const;
    //! Garbage bytes made (on a slow link some may still be queued).
    std::size_t garbageBytesSent() const;
    int unsolicitedOksSent() const;
    //! Reboots so far (reboot(), Fault::Reboot, a reset on open once its banner is out).
    int boots() const;
    //! autoResetOnOpen: opens of the slave seen so far, whether it is open now, and whether
    //! the bootloader is still running (input dropped, banner not yet sent).
    int opens() const;
    bool slaveOpen() const;
    bool booting() const;
    //! Status reports made, well formed or not (a silencing fault may have dropped them).
    int statusReportsSent() const;
    //! Motion lines ($J=, G0, G1) received, whatever became of them.
    int motionLineCount() const;
    //! Moments the planner ran empty while a program was streaming: a G0/G1 block ended with
    //! nothing queued behind it, and the next line was another motion line (not the G4 P0, a
    //! reset or a '$' command that ends a program). A driver that keeps the planner fed
    //! scores 0.
    int plannerStarvations() const;
    //! A change of the spindle enable (M3 on; M5, a reset, an alarm or a reboot off), in
    //! order with the motion: where the motors were, how many motion lines had come before
    //! it, when it happened and when the motors next started to move [monotonic ns; 0: not
    //! yet].
    struct SpindleEvent {
        bool on = false;
        std::array<std::int64_t, 3> steps{};
        int motionLines = 0;
        std::int64_t t_ns = 0;
        std::int64_t nextMotion_ns = 0;
    };
    //! Dwells (`G4 P<s>` with s > 0) carried out: their length [s] as asked.
    std::vector<double> dwells() const;
    std::vector<SpindleEvent> spindleEvents() const;
    bool spindleOn() const;

private:
    enum class State { Idle, Run, Jog, Hold, Alarm, Home };
    struct Block {
        std::array<std::int64_t, 3> target{};
        double feed = 0.0;  // [deg/min]
        bool jog = false;
    };

    void run();
    void activate(Fault fault, std::int64_t now);
    void emitSpontaneous(std::int64_t now);
    void noteMotion(std::int64_t now);
    void rebootLocked(bool keepPosition);
    void unplugLocked();
    void trackSlave(bool open, std::int64_t now);
    void write(const std::string& bytes);
    void writeNow(const std::string& bytes);
    void updateLinkCredit(std::int64_t now);
    void flushTx();
    void onByte(unsigned char c, std::int64_t now);
    void processLines();
    bool execute(const std::string& line);  // false: cannot run yet (planner full, sync)
    void advance(std::int64_t now);
    void startNextBlock(std::int64_t now);
    void stopMotion();
    void spindleOff();
    void armOnSpindle(std::int64_t now);
    void send(const std::string& text);
    void sendStatus();
    void softReset();
    std::string format(double v) const;
    double spd(int axis) const;
    std::array<double, 3> mposDeg() const;

    Options m_options;
    int m_master = -1;
    int m_slaveKeep = -1;
    std::string m_slavePath;
    std::thread m_thread;
    std::atomic<bool> m_quit{false};
    std::atomic<bool> m_unplugged{false};
    std::atomic<bool> m_overrun{false};
    std::atomic<int> m_maxFill{0};
    std::atomic<std::size_t> m_afterUnplug{0};
    std::atomic<std::int64_t> m_lastJogTime{0};
    std::atomic<std::int64_t> m_lastCancelTime{0};

    mutable std::mutex m_mutex;  // guards everything below
    State m_state = State::Idle;
    std::deque<char> m_rx;
    std::int64_t m_lineStart = 0;
    std::vector<std::string> m_lines;
    std::map<unsigned char, int> m_realtime;
    std::map<int, double> m_settings;
    std::deque<Block> m_planner;
    bool m_moving = false;
    Block m_current;
    std::array<std::int64_t, 3> m_from{};
    std::int64_t m_t0 = 0;
    double m_duration_ns = 0.0;
    std::int64_t m_holdAt = 0;
    std::array<std::int64_t, 3> m_steps{};
    std::array<double, 3> m_wco{};
    std::array<double, 3> m_gcPos{};  // commanded position [deg, machine coordinates]
    bool m_absolute = true;
    double m_feed = 0.0;
    int m_wcoCounter = 0;
    std::int64_t m_homeUntil = 0;
    int m_pendingAlarm = 0;

    Fault m_fault = Fault::None;
    Fault m_armed = Fault::None;
    int m_armDelay_ms = 0;
    std::int64_t m_fireAt = 0;  // 0: the armed fault waits for a motion line (or an M3)
    bool m_armOnSpindle = false;
    std::int64_t m_dwellUntil = 0;  // a G4 P dwell in progress: its "ok" then
    std::vector<double> m_dwells;
    int m_faultsFired = 0;
    std::size_t m_bytesReceived = 0;
    std::size_t m_bytesSent = 0;
    std::size_t m_garbageSent = 0;
    int m_unsolicitedOks = 0;
    int m_motionLines = 0;
    bool m_drained = false;  // a G0/G1 block ended with the planner empty
    int m_starvations = 0;
    bool m_spindle = false;
    std::vector<SpindleEvent> m_spindleEvents;
    int m_statusSent = 0;
    int m_malformed = 0;  // reports broken so far (Rotate picks the next break)
    std::int64_t m_stuckSince = 0;
    int m_boots = 0;
    int m_linkRate_Bps = 0;
    bool m_throttleInput = false;
    std::string m_tx;            // output waiting for the slow link
    double m_outCredit = 0.0;    // [bytes]
    double m_inCredit = 0.0;     // [bytes]
    std::int64_t m_lastLink = 0;
    bool m_slaveOpen = true;
    int m_opens = 0;
    std::int64_t m_bootUntil = 0;  // 0: not booting
    std::int64_t m_lastSpontaneous = 0;
    double m_garbageCredit = 0.0;  // [bytes]
    double m_okCredit = 0.0;       // [lines]
    std::mt19937 m_rng;
};

}  // namespace rrr::test
