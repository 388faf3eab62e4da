#include "grbl_emulator.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <stdexcept>
#include <string_view>
#include <termios.h>
#include <unistd.h>

namespace rrr::test {

namespace {

constexpr int kRxSize = 128;
constexpr const char* kBanner = "Grbl 1.1h ['$' for help]";

std::int64_t nowNs() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// Joined with append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
std::string cat(std::initializer_list<std::string_view> parts) {
    std::string s;
    for (std::string_view p : parts) s.append(p);
    return s;
}

struct Words {
    std::map<char, double> values;
    std::vector<int> gcodes;  // G numbers ×10 (G53 → 530)
    bool ok = true;
};

Words parseWords(const std::string& text);

//! A line that asks for motion: a jog, or G0/G1 (a modal G1 without the word is not seen).
bool isMotionLine(const std::string& line) {
    if (line.rfind("$J=", 0) == 0) return true;
    if (line.empty() || line[0] == '$') return false;
    const Words w = parseWords(line);
    return std::any_of(w.gcodes.begin(), w.gcodes.end(), [](int g) { return g == 0 || g == 10; });
}

//! Bytes that start no GRBL line ("ok", "error:", "ALARM:", "Grbl ", "<", "[", "$"), so that
//! garbage can never be read as an answer.
bool startsAnswer(unsigned char c) {
    return c == 'o' || c == 'e' || c == 'A' || c == 'G' || c == '<' || c == '[' || c == '$';
}

Words parseWords(const std::string& text) {
    Words w;
    std::size_t i = 0;
    while (i < text.size()) {
        const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
        if (letter == ' ') {
            ++i;
            continue;
        }
        if (letter < 'A' || letter > 'Z') {
            w.ok = false;
            return w;
        }
        ++i;
        char* end = nullptr;
        const double v = std::strtod(text.c_str() + i, &end);
        if (end == text.c_str() + i || !std::isfinite(v)) {
            w.ok = false;
            return w;
        }
        i = static_cast<std::size_t>(end - text.c_str());
        if (letter == 'G')
            w.gcodes.push_back(static_cast<int>(std::lround(v * 10.0)));
        else
            w.values[letter] = v;
    }
    return w;
}

}  // namespace

GrblEmulator::GrblEmulator(const Options& options) : m_options(options), m_rng(options.seed) {
    termios raw{};
    cfmakeraw(&raw);
    char name[256] = {};
    int master = -1;
    int slave = -1;
    if (openpty(&master, &slave, name, &raw, nullptr) != 0) throw std::runtime_error("openpty failed");
    m_master = master;
    if (options.autoResetOnOpen) {
        // No fd of ours on the slave: the master sees a hang-up until someone opens it.
        ::close(slave);
        m_slaveOpen = false;
    } else {
        // Holding the slave open keeps the master readable before the driver opens it.
        m_slaveKeep = slave;
    }
    m_slavePath = name;
    fcntl(m_master, F_SETFL, fcntl(m_master, F_GETFL) | O_NONBLOCK);
    for (int i = 0; i < 3; ++i) {
        m_settings[100 + i] = options.stepsPerDegree;
        m_settings[110 + i] = 1800.0;
        m_settings[120 + i] = 90.0;
        m_settings[130 + i] = 360.0;
    }
    m_settings[10] = 1;
    m_settings[22] = 0;
    m_linkRate_Bps = std::max(0, options.linkRate_Bps);
    m_throttleInput = options.throttleInput;
    m_lastLink = nowNs();
    if (options.fault != Fault::None) {
        if (options.faultAfterMotion_ms < 0) {
            activate(options.fault, nowNs());
        } else {
            m_armed = options.fault;
            m_armDelay_ms = options.faultAfterMotion_ms;
        }
    }
    if (options.bannerOnStart && !options.mute && !options.autoResetOnOpen) send(cat({"\r\n", kBanner, "\r\n"}));
    m_thread = std::thread([this] { run(); });
}

GrblEmulator::~GrblEmulator() {
    m_quit = true;
    if (m_thread.joinable()) m_thread.join();
    if (m_master >= 0) ::close(m_master);
    if (m_slaveKeep >= 0) ::close(m_slaveKeep);
}

void GrblEmulator::unplug() {
    std::lock_guard lock(m_mutex);
    unplugLocked();
}

void GrblEmulator::unplugLocked() {
    if (m_unplugged) return;
    m_unplugged = true;
    // Both ends go: the driver's slave fd sees a hang-up, as with a USB adapter pulled out.
    ::close(m_master);
    m_master = -1;
    if (m_slaveKeep >= 0) ::close(m_slaveKeep);
    m_slaveKeep = -1;
}

void GrblEmulator::raiseAlarm(int code) {
    std::lock_guard lock(m_mutex);
    m_pendingAlarm = code;
}

void GrblEmulator::reboot(bool keepPosition) {
    std::lock_guard lock(m_mutex);
    rebootLocked(keepPosition);
}

void GrblEmulator::rebootLocked(bool keepPosition) {
    if (m_moving) {
        advance(nowNs());
        m_moving = false;
    }
    m_planner.clear();
    m_rx.clear();
    m_pendingAlarm = 0;
    m_dwellUntil = 0;
    spindleOff();
    m_absolute = true;
    m_feed = 0.0;
    m_wcoCounter = 0;
    if (!keepPosition) {
        m_steps = {0, 0, 0};
        m_wco = {0, 0, 0};
    }
    for (int i = 0; i < 3; ++i) m_gcPos[i] = m_steps[i] / spd(i);
    ++m_boots;
    send(cat({"\r\n", kBanner, "\r\n"}));
    // With homing enabled GRBL starts locked.
    if (m_settings[22] != 0) {
        m_state = State::Alarm;
        send("[MSG:'$H'|'$X' to unlock]\r\n");
    } else {
        m_state = State::Idle;
    }
}

void GrblEmulator::trackSlave(bool open, std::int64_t now) {
    if (open == m_slaveOpen) return;
    m_slaveOpen = open;
    if (!open) {
        m_tx.clear();
        return;
    }
    ++m_opens;
    // DTR pulses the reset line: everything stops now; the banner comes after the bootloader.
    if (m_moving) {
        advance(now);
        m_moving = false;
    }
    m_planner.clear();
    m_rx.clear();
    m_steps = {0, 0, 0};
    m_wco = {0, 0, 0};
    m_gcPos = {0, 0, 0};
    m_pendingAlarm = 0;
    m_state = State::Idle;
    m_bootUntil = now + std::max<std::int64_t>(1, static_cast<std::int64_t>(m_options.bootDelay_ms) * 1000000);
}

int GrblEmulator::opens() const {
    std::lock_guard lock(m_mutex);
    return m_opens;
}

bool GrblEmulator::slaveOpen() const {
    std::lock_guard lock(m_mutex);
    return m_slaveOpen;
}

bool GrblEmulator::booting() const {
    std::lock_guard lock(m_mutex);
    return m_bootUntil != 0;
}

int GrblEmulator::boots() const {
    std::lock_guard lock(m_mutex);
    return m_boots;
}

void GrblEmulator::setFault(Fault fault) {
    std::lock_guard lock(m_mutex);
    m_armed = Fault::None;
    m_fireAt = 0;
    activate(fault, nowNs());
}

void GrblEmulator::armFault(Fault fault, int delay_ms) {
    std::lock_guard lock(m_mutex);
    m_armed = fault;
    m_armDelay_ms = std::max(0, delay_ms);
    m_fireAt = 0;
    m_armOnSpindle = false;
}

void GrblEmulator::armFaultOnSpindle(Fault fault, int delay_ms) {
    std::lock_guard lock(m_mutex);
    m_armed = fault;
    m_armDelay_ms = std::max(0, delay_ms);
    m_fireAt = 0;
    m_armOnSpindle = true;
}

void GrblEmulator::armOnSpindle(std::int64_t now) {
    if (m_armed == Fault::None || !m_armOnSpindle || m_fireAt != 0) return;
    m_fireAt = now + std::max<std::int64_t>(1, static_cast<std::int64_t>(m_armDelay_ms) * 1000000);
    m_armOnSpindle = false;
}

std::vector<double> GrblEmulator::dwells() const {
    std::lock_guard lock(m_mutex);
    return m_dwells;
}

void GrblEmulator::spindleOff() {
    // GRBL's reset (a soft reset, an alarm's mc_reset, a reboot) turns the spindle off.
    if (!m_spindle) return;
    m_spindle = false;
    m_spindleEvents.push_back({false, m_steps, m_motionLines, nowNs(), 0});
}

void GrblEmulator::activate(Fault fault, std::int64_t now) {
    if (fault != Fault::None) ++m_faultsFired;
    switch (fault) {
    case Fault::Reboot: rebootLocked(m_options.rebootKeepsPosition); return;
    case Fault::Alarm: m_pendingAlarm = m_options.alarmCode; return;
    case Fault::Unplug: unplugLocked(); return;
    default: break;
    }
    if (fault == Fault::Stuck && m_fault != Fault::Stuck) m_stuckSince = now;
    if (m_fault == Fault::Stuck && fault != Fault::Stuck && m_moving && !m_options.stuckReachesTarget) {
        // Frozen motion goes on from where it stopped, not from where time would have put it.
        m_t0 += now - std::max(m_stuckSince, m_t0);
    }
    m_fault = fault;
    m_lastSpontaneous = now;
    m_garbageCredit = 0.0;
    m_okCredit = 0.0;
}

GrblEmulator::Fault GrblEmulator::fault() const {
    std::lock_guard lock(m_mutex);
    return m_fault;
}

int GrblEmulator::faultsFired() const {
    std::lock_guard lock(m_mutex);
    return m_faultsFired;
}

std::size_t GrblEmulator::bytesReceived() const {
    std::lock_guard lock(m_mutex);
    return m_bytesReceived;
}

std::size_t GrblEmulator::bytesSent() const {
    std::lock_guard lock(m_mutex);
    return m_bytesSent;
}

std::size_t GrblEmulator::garbageBytesSent() const {
    std::lock_guard lock(m_mutex);
    return m_garbageSent;
}

int GrblEmulator::unsolicitedOksSent() const {
    std::lock_guard lock(m_mutex);
    return m_unsolicitedOks;
}

int GrblEmulator::statusReportsSent() const {
    std::lock_guard lock(m_mutex);
    return m_statusSent;
}

std::vector<GrblEmulator::SpindleEvent> GrblEmulator::spindleEvents() const {
    std::lock_guard lock(m_mutex);
    return m_spindleEvents;
}

bool GrblEmulator::spindleOn() const {
    std::lock_guard lock(m_mutex);
    return m_spindle;
}

int GrblEmulator::plannerStarvations() const {
    std::lock_guard lock(m_mutex);
    return m_starvations;
}

int GrblEmulator::motionLineCount() const {
    std::lock_guard lock(m_mutex);
    return m_motionLines;
}

std::array<std::int64_t, 3> GrblEmulator::positionSteps() const {
    std::lock_guard lock(m_mutex);
    return m_steps;
}

std::string GrblEmulator::stateName() const {
    std::lock_guard lock(m_mutex);
    switch (m_state) {
    case State::Idle: return "Idle";
    case State::Run: return "Run";
    case State::Jog: return "Jog";
    case State::Hold: return "Hold";
    case State::Alarm: return "Alarm";
    case State::Home: return "Home";
    }
    return "?";
}

std::vector<std::string> GrblEmulator::lines() const {
    std::lock_guard lock(m_mutex);
    return m_lines;
}

int GrblEmulator::realtimeCount(unsigned char byte) const {
    std::lock_guard lock(m_mutex);
    auto it = m_realtime.find(byte);
    return it == m_realtime.end() ? 0 : it->second;
}

double GrblEmulator::setting(int number) const {
    std::lock_guard lock(m_mutex);
    auto it = m_settings.find(number);
    return it == m_settings.end() ? NAN : it->second;
}

double GrblEmulator::spd(int axis) const { return m_settings.at(100 + axis); }

std::array<double, 3> GrblEmulator::mposDeg() const {
    return {m_steps[0] / spd(0), m_steps[1] / spd(1), m_steps[2] / spd(2)};
}

std::string GrblEmulator::format(double v) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

void GrblEmulator::send(const std::string& text) {
    if (m_options.mute || m_fault == Fault::Silent) return;
    if (m_fault == Fault::Garbage && !m_options.garbageKeepsAnswers) return;
    if (m_bootUntil != 0) return;
    write(text);
}

void GrblEmulator::write(const std::string& text) {
    // A pty keeps what is written while no one has the slave open; a USB adapter does not.
    if (m_master < 0 || !m_slaveOpen) return;
    if (m_linkRate_Bps > 0 || !m_tx.empty()) {
        m_tx += text;
        flushTx();
        return;
    }
    writeNow(text);
}

void GrblEmulator::updateLinkCredit(std::int64_t now) {
    const double dt_s = static_cast<double>(now - m_lastLink) * 1e-9;
    m_lastLink = now;
    if (m_linkRate_Bps <= 0) return;
    // At most 20 ms of credit: an idle link does not save up for a burst.
    const double cap = std::max(1.0, m_linkRate_Bps / 50.0);
    m_outCredit = std::min(cap, m_outCredit + m_linkRate_Bps * dt_s);
    m_inCredit = std::min(cap, m_inCredit + m_linkRate_Bps * dt_s);
}

void GrblEmulator::flushTx() {
    if (m_tx.empty() || m_master < 0) return;
    if (m_linkRate_Bps <= 0) {
        std::string all;
        all.swap(m_tx);
        writeNow(all);
        return;
    }
    const auto allowed = std::min(m_tx.size(), static_cast<std::size_t>(m_outCredit));
    if (allowed == 0) return;
    const ssize_t n = ::write(m_master, m_tx.data(), allowed);
    if (n <= 0) return;
    m_tx.erase(0, static_cast<std::size_t>(n));
    m_outCredit -= static_cast<double>(n);
    m_bytesSent += static_cast<std::size_t>(n);
}

void GrblEmulator::setLinkRate(int bytesPerSecond, bool throttleInput) {
    std::lock_guard lock(m_mutex);
    m_linkRate_Bps = std::max(0, bytesPerSecond);
    m_throttleInput = throttleInput;
    m_outCredit = m_inCredit = 0.0;
    m_lastLink = nowNs();
    flushTx();
}

void GrblEmulator::writeNow(const std::string& text) {
    if (m_master < 0) return;
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(m_master, text.data() + done, text.size() - done);
        if (n > 0) {
            done += static_cast<std::size_t>(n);
            m_bytesSent += static_cast<std::size_t>(n);
        } else if (n < 0 && errno == EAGAIN) {
            pollfd p{m_master, POLLOUT, 0};
            ::poll(&p, 1, 10);
        } else {
            return;
        }
    }
}

void GrblEmulator::run() {
    std::vector<unsigned char> buf(4096);
    while (!m_quit) {
        int fd;
        short events = POLLIN;
        {
            std::lock_guard lock(m_mutex);
            fd = m_master;
            updateLinkCredit(nowNs());
            // Out of input credit: leave the bytes in the line (poll would return at once).
            if (m_linkRate_Bps > 0 && m_throttleInput && m_inCredit < 1.0) events = 0;
        }
        if (fd < 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            continue;
        }
        pollfd p{fd, events, 0};
        ::poll(&p, 1, 1);
        // No slave open: poll does not wait.
        const bool hungUp = (p.revents & POLLHUP) != 0;
        if (hungUp) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        std::lock_guard lock(m_mutex);
        if (m_master < 0) continue;
        const std::int64_t now = nowNs();
        updateLinkCredit(now);
        if (m_options.autoResetOnOpen) trackSlave(!hungUp, now);
        const bool throttled = m_linkRate_Bps > 0 && m_throttleInput;
        for (;;) {
            const std::size_t room = throttled ? std::min(buf.size(), static_cast<std::size_t>(m_inCredit)) : buf.size();
            if (room == 0) break;
            const ssize_t n = ::read(m_master, buf.data(), room);
            if (n <= 0) break;
            if (throttled) m_inCredit -= static_cast<double>(n);
            // Bytes come only from an open slave, even if it was opened after the poll.
            if (m_options.autoResetOnOpen) trackSlave(true, now);
            m_bytesReceived += static_cast<std::size_t>(n);
            // A hung controller or the bootloader: the bytes arrive and are lost.
            if (m_fault == Fault::Silent || m_bootUntil != 0) continue;
            for (ssize_t i = 0; i < n; ++i) onByte(buf[static_cast<std::size_t>(i)], now);
        }
        if (m_bootUntil != 0) {
            if (now < m_bootUntil) continue;
            m_bootUntil = 0;
            rebootLocked(false);
        }
        if (m_armed != Fault::None && m_fireAt != 0 && now >= m_fireAt) {
            const Fault f = m_armed;
            m_armed = Fault::None;
            m_fireAt = 0;
            activate(f, now);
        }
        if (m_pendingAlarm) {
            stopMotion();
            m_dwellUntil = 0;
            spindleOff();
            m_state = State::Alarm;
            send(cat({"ALARM:", std::to_string(m_pendingAlarm), "\r\n"}));
            m_pendingAlarm = 0;
        }
        if (m_dwellUntil != 0 && nowNs() >= m_dwellUntil) {
            m_dwellUntil = 0;
            send("ok\r\n");
        }
        advance(nowNs());
        processLines();
        emitSpontaneous(nowNs());
        flushTx();
    }
}

void GrblEmulator::emitSpontaneous(std::int64_t now) {
    const double dt_s = static_cast<double>(now - m_lastSpontaneous) * 1e-9;
    m_lastSpontaneous = now;
    if (m_master < 0 || m_options.mute || !m_slaveOpen) return;
    if (m_fault == Fault::Garbage) {
        m_garbageCredit += m_options.garbageRate_Bps * dt_s;
        const int n = static_cast<int>(m_garbageCredit);
        m_garbageCredit -= n;
        std::uniform_int_distribution<int> byte(0, 255);
        std::string noise;
        while (static_cast<int>(noise.size()) < n) {
            const auto c = static_cast<unsigned char>(byte(m_rng));
            if (startsAnswer(c) || c == '\n' || c == '\r') continue;
            // With newlines: lines of about 16 bytes.
            noise += m_options.garbageNewlines && byte(m_rng) < 16 ? '\n' : static_cast<char>(c);
        }
        m_garbageSent += noise.size();
        write(noise);
    } else if (m_fault == Fault::UnsolicitedOk) {
        m_okCredit += m_options.unsolicitedOk_Hz * dt_s;
        while (m_okCredit >= 1.0) {
            m_okCredit -= 1.0;
            ++m_unsolicitedOks;
            send("ok\r\n");
        }
    }
}

void GrblEmulator::onByte(unsigned char c, std::int64_t now) {
    // Real-time commands are picked out of the stream on arrival, as GRBL's serial ISR does.
    if (c == '?' || c == '!' || c == '~' || c == 0x18 || c >= 0x80) {
        ++m_realtime[c];
        if (c == 0x85) m_lastCancelTime = now;
        if (m_fault == Fault::Stuck && m_moving && (c == '!' || c == 0x85)) return;
        if (c == '?') {
            advance(now);
            sendStatus();
        } else if (c == '!') {
            if (m_state == State::Jog) {
                stopMotion();
                m_planner.clear();
                m_state = State::Idle;
            } else if (m_state == State::Run) {
                m_holdAt = now;
                m_state = State::Hold;
            }
        } else if (c == '~') {
            if (m_state == State::Hold) {
                // Restart the interrupted block from where it stopped.
                m_t0 += now - m_holdAt;
                m_state = State::Run;
            }
        } else if (c == 0x85) {
            if (m_state == State::Jog) {
                stopMotion();
                for (auto it = m_planner.begin(); it != m_planner.end();)
                    it = it->jog ? m_planner.erase(it) : std::next(it);
                m_state = State::Idle;
            }
        } else if (c == 0x18) {
            softReset();
        }
        return;
    }
    if (m_rx.empty()) m_lineStart = now;
    m_rx.push_back(static_cast<char>(c));
    const int fill = static_cast<int>(m_rx.size());
    if (fill > m_maxFill) m_maxFill = fill;
    if (fill > kRxSize) m_overrun = true;
}

void GrblEmulator::softReset() {
    const bool moving = m_moving && (m_state == State::Run || m_state == State::Jog);
    if (m_spindle) {
        // A reset turns the spindle off where the motors stopped.
        advance(nowNs());
        spindleOff();
    }
    m_dwellUntil = 0;
    stopMotion();
    m_planner.clear();
    m_rx.clear();
    m_drained = false;
    m_wcoCounter = 0;
    if (moving) send("ALARM:3\r\n");
    send(cat({"\r\n", kBanner, "\r\n"}));
    if (moving || m_state == State::Alarm) {
        m_state = State::Alarm;
        send("[MSG:'$H'|'$X' to unlock]\r\n");
    } else {
        m_state = State::Idle;
    }
}

void GrblEmulator::sendStatus() {
    std::string name = "Idle";
    switch (m_state) {
    case State::Idle: name = "Idle"; break;
    case State::Run: name = "Run"; break;
    case State::Jog: name = "Jog"; break;
    case State::Hold: name = "Hold:0"; break;
    case State::Alarm: name = "Alarm"; break;
    case State::Home: name = "Home"; break;
    }
    const auto m = mposDeg();
    std::string posField = "MPos:";
    std::array<std::string, 3> pos{format(m[0]), format(m[1]), format(m[2])};
    std::array<std::string, 3> wco{format(m_wco[0]), format(m_wco[1]), format(m_wco[2])};
    bool withWco = m_wcoCounter <= 0;
    if (withWco)
        m_wcoCounter = 10;
    else
        --m_wcoCounter;
    if (m_fault == Fault::HugeStatus) {
        if (m_options.hugeField == HugeField::WPos) {
            posField = "WPos:";
            for (int i = 0; i < 3; ++i) pos[i] = format(m[i] - m_wco[i]);
        }
        auto& field = m_options.hugeField == HugeField::WCO ? wco : pos;
        for (int i = 0; i < 3; ++i)
            if (m_options.hugeAxis < 0 || m_options.hugeAxis == i) field[i] = m_options.hugeNumber;
        withWco = withWco || m_options.hugeField == HugeField::WCO;
    }
    Malformation broken = Malformation::Rotate;  // Rotate here: not broken
    if (m_fault == Fault::MalformedStatus) {
        broken = m_options.malformation;
        if (broken == Malformation::Rotate) broken = static_cast<Malformation>(m_malformed % 5);
        ++m_malformed;
    }
    if (broken == Malformation::UnknownState) name = "Flying";
    if (broken == Malformation::LetterInNumber) pos[0][pos[0].size() - 2] = 'O';
    std::string r = cat({"<", name});
    if (broken != Malformation::NoPosition) {
        r += cat({"|", posField, pos[0], ",", pos[1]});
        if (broken != Malformation::TwoAxes) r += cat({",", pos[2]});
    }
    const int planned = static_cast<int>(m_planner.size()) + (m_moving ? 1 : 0);
    r += cat({"|Bf:", std::to_string(m_options.plannerBlocks - planned), ",", std::to_string(kRxSize - static_cast<int>(m_rx.size()))});
    r += cat({"|FS:", format(m_moving ? m_current.feed : 0.0), ",0"});
    if (withWco) r += cat({"|WCO:", wco[0], ",", wco[1], ",", wco[2]});
    r += ">";
    if (broken == Malformation::Truncated) r.resize(r.find(',') + 3);  // "<Idle|MPos:0.000,0."
    ++m_statusSent;
    send(r + "\r\n");
}

void GrblEmulator::stopMotion() {
    if (m_moving) {
        // Ends where the interpolation has got to, on a whole step, as the steppers do.
        advance(nowNs());
        m_moving = false;
    }
    for (int i = 0; i < 3; ++i) m_gcPos[i] = m_steps[i] / spd(i);
}

void GrblEmulator::startNextBlock(std::int64_t now) {
    if (m_moving || m_planner.empty() || m_state == State::Hold || m_state == State::Alarm) return;
    m_current = m_planner.front();
    m_planner.pop_front();
    m_from = m_steps;
    double len2 = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double d = (m_current.target[i] - m_from[i]) / spd(i);
        len2 += d * d;
    }
    m_duration_ns = std::sqrt(len2) / std::max(1e-9, m_current.feed) * 60.0 * 1e9 / m_options.timeScale;
    m_t0 = now;
    m_moving = true;
    m_state = m_current.jog ? State::Jog : State::Run;
    if (!m_spindleEvents.empty() && m_spindleEvents.back().nextMotion_ns == 0) m_spindleEvents.back().nextMotion_ns = now;
}

void GrblEmulator::advance(std::int64_t now) {
    if (m_state == State::Home) {
        if (now >= m_homeUntil) {
            m_steps = {0, 0, 0};
            m_gcPos = {0, 0, 0};
            m_state = State::Idle;
            send("ok\r\n");
        }
        return;
    }
    if (m_state == State::Hold || m_state == State::Alarm) return;
    const bool stuck = m_fault == Fault::Stuck;
    while (true) {
        if (!m_moving) {
            startNextBlock(now);
            if (!m_moving) {
                if (m_state == State::Run || m_state == State::Jog) m_state = State::Idle;
                return;
            }
        }
        if (stuck && !m_options.stuckReachesTarget) return;
        const double f = m_duration_ns <= 0.0 ? 1.0 : std::min(1.0, static_cast<double>(now - m_t0) / m_duration_ns);
        for (int i = 0; i < 3; ++i)
            m_steps[i] = m_from[i] + std::llround(f * static_cast<double>(m_current.target[i] - m_from[i]));
        if (f < 1.0 || stuck) return;
        m_moving = false;
        if (!m_current.jog && m_planner.empty()) m_drained = true;
    }
}

void GrblEmulator::noteMotion(std::int64_t now) {
    ++m_motionLines;
    if (m_armed != Fault::None && m_fireAt == 0 && !m_armOnSpindle)
        m_fireAt = now + std::max<std::int64_t>(1, static_cast<std::int64_t>(m_armDelay_ms) * 1000000);
}

void GrblEmulator::processLines() {
    while (true) {
        auto nl = std::find(m_rx.begin(), m_rx.end(), '\n');
        if (nl == m_rx.end()) return;
        std::string line(m_rx.begin(), nl);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!execute(line)) return;
        m_rx.erase(m_rx.begin(), nl + 1);
        if (m_unplugged) return;
        if (!m_rx.empty()) m_lineStart = nowNs();
    }
}

bool GrblEmulator::execute(const std::string& raw) {
    std::string line;
    for (char c : raw)
        if (c != ' ' || !line.empty()) line += c;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if ((m_fault == Fault::ErrorOnMotion || m_fault == Fault::AckWithoutMotion) && m_state != State::Home &&
        isMotionLine(line)) {
        m_lines.push_back(line);
        if (line.rfind("$J=", 0) == 0) m_lastJogTime = m_lineStart;
        noteMotion(nowNs());
        send(m_fault == Fault::AckWithoutMotion ? std::string("ok\r\n")
                                                : cat({"error:", std::to_string(m_options.motionErrorCode), "\r\n"}));
        return true;
    }
    const bool motion = line.rfind("$J=", 0) == 0 || line.rfind("G1", 0) == 0 || line.rfind("G90 G1", 0) == 0;
    if (motion && static_cast<int>(m_planner.size()) >= m_options.plannerBlocks) return false;
    // A dwell in progress holds every line behind it.
    if (m_dwellUntil != 0) return false;
    const bool dwellAcked = m_fault == Fault::Stuck && m_options.stuckAcksDwell;
    // G4 waits for the planner to run empty, as GRBL's dwell synchronises.
    if (line.rfind("G4 ", 0) == 0 && (m_moving || !m_planner.empty()) && m_state != State::Alarm && !dwellAcked) return false;
    // M3 / M5 synchronise with the planner as GRBL's spindle commands do: they run once the
    // motion before them has ended.
    const bool spindle = line == "M3" || line == "M5" || line.rfind("M3 ", 0) == 0 || line.rfind("M5 ", 0) == 0;
    if (spindle && (m_moving || !m_planner.empty()) && m_state != State::Alarm) return false;
    if (m_state == State::Home) return false;
    m_lines.push_back(line);
    if (line.rfind("$J=", 0) == 0) m_lastJogTime = m_lineStart;
    if (isMotionLine(line)) {
        // The program goes on after the planner had run dry: a starvation.
        if (m_drained && line.rfind("$J=", 0) != 0) ++m_starvations;
        noteMotion(nowNs());
    }
    if (!isMotionLine(line) && !line.empty() && line != "G90" && line != "G91") m_drained = false;
    auto reply = [this](int code) { send(code == 0 ? std::string("ok\r\n") : cat({"error:", std::to_string(code), "\r\n"})); };

    if (line.empty()) {
        reply(0);
        return true;
    }
    if (line[0] == '$') {
        if (line == "$$") {
            if (m_state != State::Idle && m_state != State::Alarm) return reply(8), true;
            for (const auto& [n, v] : m_settings) send(cat({"$", std::to_string(n), "=", format(v), "\r\n"}));
            return reply(0), true;
        }
        if (line == "$#") {
            // Coordinate offsets: G54 is the work offset set by G10 L20; no G92 here.
            send(cat({"[G54:", format(m_wco[0]), ",", format(m_wco[1]), ",", format(m_wco[2]), "]\r\n"}));
            send("[G92:0.000,0.000,0.000]\r\n");
            return reply(0), true;
        }
        if (line == "$X") {
            if (m_state == State::Alarm) {
                m_state = State::Idle;
                send("[MSG:Caution: Unlocked]\r\n");
            }
            return reply(0), true;
        }
        if (line == "$H") {
            if (m_settings[22] == 0) return reply(5), true;
            m_state = State::Home;
            m_homeUntil = nowNs() + static_cast<std::int64_t>(2e8 / m_options.timeScale);
            return true;  // "ok" when homing completes
        }
        if (line.rfind("$J=", 0) == 0) {
            if (m_state == State::Alarm) return reply(9), true;
            if (m_state != State::Idle && m_state != State::Jog) return reply(8), true;
            Words w = parseWords(line.substr(3));
            if (!w.ok) return reply(2), true;
            bool absolute = m_absolute;
            bool machine = false;
            for (int g : w.gcodes) {
                if (g == 900) absolute = true;
                else if (g == 910) absolute = false;
                else if (g == 530) machine = true;
                else if (g == 200 || g == 210) {
                } else return reply(16), true;
            }
            if (!w.values.count('F')) return reply(22), true;
            const double feed = w.values['F'];
            if (feed <= 0.0) return reply(4), true;
            static const char axes[3] = {'X', 'Y', 'Z'};
            std::array<double, 3> target = m_gcPos;
            for (int i = 0; i < 3; ++i) {
                auto it = w.values.find(axes[i]);
                if (it == w.values.end()) continue;
                if (absolute)
                    target[i] = it->second + (machine ? 0.0 : m_wco[i]);
                else
                    target[i] = m_gcPos[i] + it->second;
            }
            for (auto& [k, v] : w.values)
                if (k != 'X' && k != 'Y' && k != 'Z' && k != 'F') return reply(16), true;
            Block b;
            b.jog = true;
            b.feed = feed;
            for (int i = 0; i < 3; ++i) b.target[i] = std::llround(target[i] * spd(i));
            m_gcPos = target;
            m_planner.push_back(b);
            if (m_state == State::Idle) startNextBlock(nowNs());
            return reply(0), true;
        }
        // $N=value
        const auto eq = line.find('=');
        if (eq == std::string::npos) return reply(3), true;
        char* end = nullptr;
        const long n = std::strtol(line.c_str() + 1, &end, 10);
        if (end != line.c_str() + eq) return reply(3), true;
        const double v = std::strtod(line.c_str() + eq + 1, &end);
        if (*end != '\0' || !std::isfinite(v)) return reply(2), true;
        if (!m_settings.count(static_cast<int>(n))) return reply(3), true;
        if (v < 0) return reply(4), true;
        if (m_state != State::Idle && m_state != State::Alarm) return reply(8), true;
        m_settings[static_cast<int>(n)] = v;
        return reply(0), true;
    }
    if (m_state == State::Alarm || m_state == State::Jog) return reply(9), true;
    if (spindle) {
        if (m_fault == Fault::ErrorOnSpindle && line[1] == '3') return reply(m_options.spindleErrorCode), true;
        const bool was = m_spindle;
        m_spindle = line[1] == '3';
        m_spindleEvents.push_back({m_spindle, m_steps, m_motionLines, nowNs(), 0});
        if (m_spindle && !was) armOnSpindle(nowNs());
        return reply(0), true;
    }
    Words w = parseWords(line);
    if (!w.ok) return reply(1), true;
    bool g10 = false;
    bool g4 = false;
    bool move = false;
    for (int g : w.gcodes) {
        switch (g) {
        case 900: m_absolute = true; break;
        case 910: m_absolute = false; break;
        case 0: case 10: move = true; break;
        case 40: g4 = true; break;
        case 100: g10 = true; break;
        case 200: case 210: case 540: break;
        default: return reply(20), true;
        }
    }
    if (g4) {
        // The planner is empty here (see above); the answer comes once the dwell is over.
        const double p = w.values.count('P') ? w.values['P'] : 0.0;
        if (!(p >= 0.0) || !std::isfinite(p)) return reply(3), true;
        if (p == 0.0) return reply(0), true;
        m_dwells.push_back(p);
        m_dwellUntil = nowNs() + std::max<std::int64_t>(1, static_cast<std::int64_t>(p * 1e9 / m_options.timeScale));
        return true;
    }
    static const char axes[3] = {'X', 'Y', 'Z'};
    if (g10) {
        if (w.values['L'] != 20 || w.values['P'] != 1) return reply(20), true;
        // G10 L20: offsets such that the current position reads as the given values.
        for (int i = 0; i < 3; ++i) {
            auto it = w.values.find(axes[i]);
            if (it != w.values.end()) m_wco[i] = m_steps[i] / spd(i) - it->second;
        }
        m_wcoCounter = 0;
        return reply(0), true;
    }
    if (w.values.count('F')) m_feed = w.values['F'];
    bool hasAxis = false;
    std::array<double, 3> target = m_gcPos;
    for (int i = 0; i < 3; ++i) {
        auto it = w.values.find(axes[i]);
        if (it == w.values.end()) continue;
        hasAxis = true;
        target[i] = m_absolute ? it->second + m_wco[i] : m_gcPos[i] + it->second;
    }
    if (move && hasAxis) {
        if (m_feed <= 0.0) return reply(22), true;
        Block b;
        b.feed = m_feed;
        for (int i = 0; i < 3; ++i) b.target[i] = std::llround(target[i] * spd(i));
        m_gcPos = target;
        m_planner.push_back(b);
        advance(nowNs());
    }
    return reply(0), true;
}

}  // namespace rrr::test
