#pragma once
//! GRBL 1.1 controller on a serial line (a real port or any path, e.g. a pty).
//! M1..M3 are the GRBL axes X, Y, Z; one GRBL "mm" is one crank degree (machine steps
//! divided by steps per degree, so inverted motors read negated).

#include "drive/grbl_protocol.h"
#include "drive/machine.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QSerialPort>
#include <QTimer>

#include <deque>

namespace rrr::drive {

//! Serial speed and the timeouts of the GRBL link.
struct GrblOptions {
    qint32 baud = 115200;
    //! Wait for the banner after opening (an Arduino reboots on open); then a soft reset
    //! asks for it again, and a second silence means no GRBL there [ms].
    int bannerWait_ms = 2500;
    //! Connected and nothing heard (or nothing written) for this long: machine lost [ms].
    int answerTimeout_ms = 2000;
    //! Status query period; GRBL recommends at most 5 Hz [ms].
    int pollInterval_ms = 200;
};

//! The GRBL backend: character-counting streaming, status polling, loss detection.
class GrblMachine : public Machine {
    Q_OBJECT
public:
    //! `portPath`: a serial device or any path (e.g. a pty); nothing opens before connectMachine().
    GrblMachine(const QString& portPath, const GrblOptions& options, const MotorSet& motors,
                QObject* parent = nullptr);
    ~GrblMachine() override;

    QString description() const override;
    void connectMachine() override;
    void disconnectMachine() override;
    void cancelJog() override;
    void emergencyStop() override;
    void hold() override;
    void resume() override;
    void reset() override;
    void home() override;
    void unlock() override;
    void setZero(const Steps& position) override;
    void configure() override;

    //! Bytes of sent, not yet acknowledged lines: what GRBL's RX buffer holds by our count.
    int bufferedBytes() const { return m_inflightBytes; }
    //! Bytes handed to the port since connecting (tests check nothing follows a loss).
    qint64 bytesSent() const { return m_bytesSent; }
    //! Sends one G-code or '$' line with character-counting flow control.
    void sendCommand(const QByteArray& line);

protected:
    void startMove(const Steps& target, double speed_deg_s) override;
    void startJog(const Steps& target, double speed_deg_s, bool continuous) override;

private:
    enum class Kind { Plain, Move, MoveSync, Jog, Setting, SetZero };
    struct Line {
        QByteArray text;
        Kind kind = Kind::Plain;
        bool sync = false;  //!< send only into an empty buffer (EEPROM writes)
    };

    void queue(QByteArray text, Kind kind, bool sync = false);
    void pump();
    void writeRaw(const QByteArray& bytes);
    void onReadyRead();
    void onPortError(QSerialPort::SerialPortError error);
    void handleLine(const QByteArray& line);
    void onAck(bool ok, int code);
    void onStatus(const grbl::StatusReport& report);
    void onBanner();
    void onBannerTimeout();
    void watchdog();
    void lose(const QString& why);
    void closePort();
    void clearQueues(const QString& reason);
    QByteArray axisWords(const std::array<double, 3>& deg) const;
    double feedFor(const Steps& target, double speed_deg_s) const;

    QString m_path;
    GrblOptions m_options;
    QSerialPort m_port;
    QTimer m_pollTimer;
    QTimer m_bannerTimer;
    QTimer m_watchdog;
    QElapsedTimer m_lastRx;
    QElapsedTimer m_writeStall;
    QByteArray m_rx;
    std::deque<Line> m_outbox;
    std::deque<Line> m_inflight;
    int m_inflightBytes = 0;
    qint64 m_bytesSent = 0;
    std::array<double, 3> m_wco{};
    bool m_bannerSeen = false;
    bool m_resetSent = false;
    bool m_jogAcked = false;
    bool m_jogActive = false;
    bool m_cancelPending = false;
    bool m_cancelled = false;
    bool m_awaitFinalStatus = false;
    int m_configLeft = 0;
    QString m_configError;
};

}  // namespace rrr::drive
