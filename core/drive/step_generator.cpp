#include "drive/step_generator.h"

#include "drive/profile.h"
#include "drive/run_clock.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <pthread.h>
#include <sched.h>
#include <limits>
#include <set>
#include <sys/prctl.h>

namespace rrr::drive {

namespace {
// Longest single sleep, so that cancel and halt are seen quickly.
constexpr std::int64_t kMaxSleep_ns = 1000000;
// Steps due within this window are pulsed together in one register write.
constexpr std::int64_t kCoincide_ns = 2000;
}  // namespace

std::int64_t monotonicNs() { return steadyClock()->now_ns(); }

const std::array<std::uint8_t, 4>& fullStepSequence() {
    // Bits: A1 = 1, A2 = 2, B1 = 4, B2 = 8. Two coils on: A+B+, A−B+, A−B−, A+B−.
    static const std::array<std::uint8_t, 4> seq{0b0101, 0b0110, 0b1010, 0b1001};
    return seq;
}

const std::array<std::uint8_t, 8>& halfStepSequence() {
    // A+, A+B+, B+, A−B+, A−, A−B−, B−, A+B−: the full-step states with one-coil states between.
    static const std::array<std::uint8_t, 8> seq{0b0001, 0b0101, 0b0100, 0b0110, 0b0010, 0b1010, 0b1000, 0b1001};
    return seq;
}

std::optional<ParportProblem> ParportConfig::problem() const {
    using K = ParportProblem::Kind;
    using R = ParportProblem::Role;
    const auto timing = [](K kind) {
        ParportProblem p;
        p.kind = kind;
        return p;
    };
    if (stepLength_ns < 0 || stepSpace_ns < 0 || dirSetup_ns < 0 || dirHold_ns < 0) return timing(K::NegativeTiming);
    if (stepLength_ns > 10000000 || stepSpace_ns > 10000000 || dirSetup_ns > 10000000 || dirHold_ns > 10000000)
        return timing(K::LongTiming);
    if (penSettle_ns < 0 || penSettle_ns > 5000000000LL) return timing(K::PenSettle);
    std::set<std::pair<int, int>> used;
    auto take = [&](const Pin& p, R role, int motor, int phase) -> std::optional<ParportProblem> {
        if (p.bit < 0 || p.bit > (p.port == Pin::Port::Data ? 7 : 3)) return ParportProblem{K::NoSuchPin, role, motor, phase, {}};
        if (!used.insert({static_cast<int>(p.port), p.bit}).second)
            return ParportProblem{K::PinTwice, role, motor, phase, pinName(Pin{p.port, p.bit, false})};
        return std::nullopt;
    };
    for (int i = 0; i < 3; ++i) {
        if (mode == DriveMode::StepDir) {
            if (auto e = take(step[i], R::Step, i + 1, 0)) return e;
            if (auto e = take(dir[i], R::Direction, i + 1, 0)) return e;
        } else {
            for (int k = 0; k < 4; ++k)
                if (auto e = take(phase[i][k], R::Phase, i + 1, k + 1)) return e;
        }
    }
    if (pen)
        if (auto e = take(*pen, R::Pen, 0, 0)) return e;
    return std::nullopt;
}

std::optional<std::string> ParportConfig::validate() const {
    const std::optional<ParportProblem> p = problem();
    if (!p) return std::nullopt;
    using K = ParportProblem::Kind;
    switch (p->kind) {
    case K::NegativeTiming: return "step timings must not be negative";
    case K::LongTiming: return "step timings must be at most 10 ms";
    case K::PenSettle: return "the pen's settle time must be 0 to 5 s";
    case K::NoSuchPin:
    case K::PinTwice: break;
    }
    // Built with append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string what;
    switch (p->role) {
    case ParportProblem::Role::Step: what.append("M").append(std::to_string(p->motor)).append(" step"); break;
    case ParportProblem::Role::Direction: what.append("M").append(std::to_string(p->motor)).append(" direction"); break;
    case ParportProblem::Role::Phase:
        what.append("M").append(std::to_string(p->motor)).append(" phase ").append(std::to_string(p->phase));
        break;
    case ParportProblem::Role::Pen: what = "pen"; break;
    }
    if (p->kind == K::NoSuchPin) return what.append(": no such pin");
    return what.append(": pin ").append(p->pin).append(" is used twice");
}

StepGenerator::StepGenerator(std::unique_ptr<ParportOutput> output, const ParportConfig& config, std::shared_ptr<Clock> clock)
    : m_out(std::move(output)), m_config(config), m_clock(clock ? std::move(clock) : steadyClock()) {
    for (auto& p : m_pos) p.store(0);
    m_samples.reserve(1 << 20);
}

StepGenerator::~StepGenerator() { stop(); }

std::optional<std::string> StepGenerator::start() {
    if (isRunning()) return std::nullopt;
    if (auto e = m_config.validate()) return *e;
    if (!m_out) return std::string("no output port");
    if (auto e = m_out->open(m_config.device)) return e;
    m_quit = false;
    m_halt = false;
    m_cancel = false;
    m_failed = false;
    {
        std::lock_guard lock(m_mutex);
        m_failure.clear();
    }
    m_writtenData = m_writtenControl = 0xFF;
    m_data = m_control = 0;
    m_dirLevel = {-1, -1, -1};
    m_phaseIndex = {0, 0, 0};
    idleOutputs();
    if (m_config.mode != DriveMode::StepDir)
        for (int i = 0; i < 3; ++i) writePhase(i);
    flush();
    m_thread = std::thread([this] { run(); });
    return std::nullopt;
}

void StepGenerator::stop() {
    if (!m_thread.joinable()) return;
    {
        std::lock_guard lock(m_mutex);
        m_quit = true;
        m_halt = true;
    }
    m_wake.notify_all();
    m_thread.join();
    idleOutputs();
    flush();
    m_out->close();
}

std::string StepGenerator::realtimeNote() const {
    std::lock_guard lock(m_mutex);
    return m_realtimeNote;
}

bool StepGenerator::move(const Steps& target, double leadSpeed_steps_s, const MotorSet& motors, bool penUp) {
    std::lock_guard lock(m_mutex);
    if (!isRunning() || m_busy.load() || m_request || m_failed.load()) return false;
    m_cancel = false;
    m_halt = false;
    m_busy = true;
    m_request = Request{target, leadSpeed_steps_s, motors, {}, penUp};
    m_wake.notify_all();
    return true;
}

bool StepGenerator::runTrajectory(std::vector<StepKnot> knots, const MotorSet& motors) {
    std::lock_guard lock(m_mutex);
    if (!isRunning() || m_busy.load() || m_request || knots.size() < 2 || m_failed.load()) return false;
    m_cancel = false;
    m_halt = false;
    m_holdRun = false;
    m_runHeld = false;
    m_runKnot = 0;
    m_busy = true;
    m_request = Request{knots.back().steps, 0.0, motors, std::move(knots)};
    m_wake.notify_all();
    return true;
}

void StepGenerator::holdRun() { m_holdRun = true; }

void StepGenerator::resumeRun() { m_holdRun = false; }

void StepGenerator::cancel() { m_cancel = true; }

void StepGenerator::halt() { m_halt = true; }

bool StepGenerator::setPosition(const Steps& steps) {
    std::lock_guard lock(m_mutex);
    if (m_busy.load() || m_request) return false;
    for (int i = 0; i < 3; ++i) m_pos[i].store(steps[i]);
    return true;
}

std::optional<std::string> StepGenerator::portFailure() const {
    if (!m_failed.load()) return std::nullopt;
    std::lock_guard lock(m_mutex);
    return m_failure;
}

Steps StepGenerator::position() const {
    return {m_pos[0].load(), m_pos[1].load(), m_pos[2].load()};
}

JitterStats StepGenerator::jitter() const {
    std::vector<std::int32_t> s;
    {
        std::lock_guard lock(m_mutex);
        s = m_published;
    }
    JitterStats j;
    j.count = s.size();
    if (s.empty()) return j;
    std::sort(s.begin(), s.end());
    auto at = [&](double q) { return s[std::min(s.size() - 1, static_cast<std::size_t>(q * static_cast<double>(s.size())))] * 1e-3; };
    j.median_us = at(0.5);
    j.p99_us = at(0.99);
    j.max_us = s.back() * 1e-3;
    return j;
}

void StepGenerator::resetJitter() {
    std::lock_guard lock(m_mutex);
    m_published.clear();
}

void StepGenerator::run() {
    std::string note;
    // Timer slack (50 µs by default) would add straight to the jitter.
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    if (m_config.realtime) {
        sched_param sp{};
        sp.sched_priority = std::min(80, sched_get_priority_max(SCHED_FIFO));
        const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
        if (err == 0) {
            m_realtime = true;
            note = "SCHED_FIFO priority " + std::to_string(sp.sched_priority);
        } else {
            note = std::string("normal priority (SCHED_FIFO refused: ") + std::strerror(err) +
                   "; allow it with a 'rtprio' limit in /etc/security/limits.conf)";
        }
    } else {
        note = "normal priority (real-time not requested)";
    }
    {
        std::lock_guard lock(m_mutex);
        m_realtimeNote = note;
    }
    for (;;) {
        Request req;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [this] { return m_quit || m_request.has_value(); });
            if (m_quit) break;
            req = *m_request;
            m_request.reset();
        }
        m_samples.clear();
        if (req.knots.empty())
            execute(req);
        else
            executeRun(req);
        {
            std::lock_guard lock(m_mutex);
            m_published.insert(m_published.end(), m_samples.begin(), m_samples.end());
            // Bounded memory on long runs: keep the most recent samples.
            constexpr std::size_t kKeep = 1u << 21;
            if (m_published.size() > kKeep)
                m_published.erase(m_published.begin(), m_published.end() - static_cast<std::ptrdiff_t>(kKeep / 2));
        }
        m_busy = false;
        ++m_finished;
    }
    idleOutputs();
    flush();
}

void StepGenerator::sleepUntil(std::int64_t t_ns) { m_clock->sleepUntil(t_ns); }

bool StepGenerator::waitUntil(std::int64_t t_ns, bool watchCancel) {
    // Sleeps in slices so that a halt or cancel request is seen within ~1 ms.
    for (;;) {
        if (m_halt.load() || (watchCancel && m_cancel.load())) return false;
        const std::int64_t now = m_clock->now_ns();
        if (t_ns - now <= kMaxSleep_ns) {
            sleepUntil(t_ns);
            return true;
        }
        sleepUntil(now + kMaxSleep_ns);
    }
}

void StepGenerator::setPin(const Pin& pin, bool level) {
    const bool out = level != pin.invert;
    std::uint8_t& reg = pin.port == Pin::Port::Data ? m_data : m_control;
    const auto mask = static_cast<std::uint8_t>(1u << pin.bit);
    reg = out ? static_cast<std::uint8_t>(reg | mask) : static_cast<std::uint8_t>(reg & ~mask);
}

void StepGenerator::flush() {
    if (m_data != m_writtenData) {
        m_out->writeData(m_data);
        m_writtenData = m_data;
    }
    if (m_control != m_writtenControl) {
        m_out->writeControl(m_control);
        m_writtenControl = m_control;
    }
    if (!m_failed.load()) {
        if (auto why = m_out->failure()) {
            // Nothing the port shows can be trusted now, the pen's level included.
            {
                std::lock_guard lock(m_mutex);
                m_failure = *why;
            }
            m_penState = -1;
            m_failed = true;
        }
    }
}

void StepGenerator::setPen(bool down) {
    if (!m_config.pen) return;
    setPin(*m_config.pen, down);
    m_penState = down ? 1 : 0;
}

void StepGenerator::idleOutputs() {
    // The pen up: nothing draws while the motors are not driven.
    if (m_config.pen) setPen(false);
    if (m_config.mode == DriveMode::StepDir)
        for (const Pin& p : m_config.step) setPin(p, false);
    // Phase outputs keep their coil pattern: the energised coils hold the crank in place.
}

void StepGenerator::writePhase(int motor) {
    std::uint8_t pattern;
    if (m_config.mode == DriveMode::FullStep)
        pattern = fullStepSequence()[static_cast<std::size_t>(m_phaseIndex[motor] & 3)];
    else
        pattern = halfStepSequence()[static_cast<std::size_t>(m_phaseIndex[motor] & 7)];
    for (int k = 0; k < 4; ++k) setPin(m_config.phase[motor][k], (pattern >> k) & 1);
}

void StepGenerator::execute(const Request& req) {
    m_lastHalted = false;
    if (req.penUp && m_config.pen && m_penState.load() != 0) {
        // A travel move: the pen up and settled before anything turns.
        setPen(false);
        flush();
        // A halt or cancel while it settles ends the move before any step.
        if (!waitUntil(m_clock->now_ns() + m_config.penSettle_ns, true) || m_failed.load()) {
            m_lastHalted = m_halt.load();
            return;
        }
    }
    const Steps start = position();
    CoordinatedMove mv(start, req.target, req.speed, req.motors);
    const bool stepDir = m_config.mode == DriveMode::StepDir;
    std::array<int, 3> sign{};
    std::array<std::int64_t, 3> total{};
    for (int i = 0; i < 3; ++i) {
        const std::int64_t d = req.target[i] - start[i];
        sign[i] = d >= 0 ? 1 : -1;
        total[i] = mv.stepsDoneAt(i, mv.leadDistance());
    }
    std::int64_t now = m_clock->now_ns();
    std::int64_t t0 = now;
    if (stepDir) {
        bool changed = false;
        for (int i = 0; i < 3; ++i) {
            if (total[i] == 0) continue;
            const int level = sign[i] > 0 ? 1 : 0;
            if (level != m_dirLevel[i]) changed = true;
        }
        if (changed) {
            // Direction hold after the last pulse, then setup before the first one.
            sleepUntil(m_lastStepFall + m_config.dirHold_ns);
            for (int i = 0; i < 3; ++i) {
                if (total[i] == 0) continue;
                m_dirLevel[i] = sign[i] > 0 ? 1 : 0;
                setPin(m_config.dir[i], m_dirLevel[i] == 1);
            }
            flush();
            now = m_clock->now_ns();
            t0 = now + m_config.dirSetup_ns;
        }
    }
    std::array<std::int64_t, 3> k{1, 1, 1};
    std::array<std::int64_t, 3> due{};
    auto schedule = [&](int i) {
        if (k[i] > total[i]) {
            due[i] = INT64_MAX;
            return;
        }
        const auto t = mv.profile().timeAt(mv.pathOfStep(i, k[i]));
        due[i] = t ? t0 + static_cast<std::int64_t>(std::llround(*t * 1e9)) : INT64_MAX;
    };
    for (int i = 0; i < 3; ++i) schedule(i);
    bool cancelled = false;
    for (;;) {
        if (m_halt.load() || m_failed.load()) {
            idleOutputs();
            flush();
            m_lastHalted = true;
            return;
        }
        if (m_cancel.load() && !cancelled) {
            cancelled = true;
            mv.stopAt(static_cast<double>(m_clock->now_ns() - t0) * 1e-9);
            for (int i = 0; i < 3; ++i) {
                total[i] = mv.stepsDoneAt(i, mv.profile().distance());
                schedule(i);
            }
        }
        const std::int64_t next = *std::min_element(due.begin(), due.end());
        if (next == INT64_MAX) break;
        std::int64_t when = next;
        if (stepDir) when = std::max(when, m_lastStepFall + m_config.stepSpace_ns);
        if (!waitUntil(when, !cancelled)) continue;
        std::array<bool, 3> fire{};
        for (int i = 0; i < 3; ++i) fire[i] = due[i] <= m_clock->now_ns() + kCoincide_ns;
        // The directions were set above, before the first step: pulse() only steps here.
        const std::int64_t rise = pulse(fire, sign);
        m_samples.push_back(static_cast<std::int32_t>(std::min<std::int64_t>(rise - next, INT32_MAX)));
        for (int i = 0; i < 3; ++i) {
            if (!fire[i]) continue;
            ++k[i];
            schedule(i);
        }
    }
}

std::int64_t StepGenerator::pulse(const std::array<bool, 3>& fire, const std::array<int, 3>& sign) {
    const bool stepDir = m_config.mode == DriveMode::StepDir;
    if (stepDir) {
        bool turn = false;
        for (int i = 0; i < 3; ++i) turn = turn || (fire[i] && (sign[i] > 0 ? 1 : 0) != m_dirLevel[i]);
        if (turn) {
            // Direction hold after the last pulse, then setup before this one.
            sleepUntil(m_lastStepFall + m_config.dirHold_ns);
            for (int i = 0; i < 3; ++i) {
                if (!fire[i]) continue;
                m_dirLevel[i] = sign[i] > 0 ? 1 : 0;
                setPin(m_config.dir[i], m_dirLevel[i] == 1);
            }
            flush();
            sleepUntil(m_clock->now_ns() + m_config.dirSetup_ns);
        }
    }
    const std::int64_t rise = m_clock->now_ns();
    for (int i = 0; i < 3; ++i) {
        if (!fire[i]) continue;
        if (stepDir) {
            setPin(m_config.step[i], true);
        } else {
            m_phaseIndex[i] += sign[i];
            writePhase(i);
        }
    }
    flush();
    if (stepDir) {
        sleepUntil(m_clock->now_ns() + m_config.stepLength_ns);
        for (int i = 0; i < 3; ++i)
            if (fire[i]) setPin(m_config.step[i], false);
        flush();
        m_lastStepFall = m_clock->now_ns();
    }
    for (int i = 0; i < 3; ++i)
        if (fire[i]) m_pos[i].fetch_add(sign[i]);
    return rise;
}

void StepGenerator::executeRun(const Request& req) {
    const std::vector<StepKnot>& knots = req.knots;
    const int segments = static_cast<int>(knots.size()) - 1;
    double ramp_s = 0.0;
    for (const MotorSettings& m : req.motors)
        if (m.maxSpeed_deg_s > 0.0 && m.accel_deg_s2 > 0.0) ramp_s = std::max(ramp_s, m.maxSpeed_deg_s / m.accel_deg_s2);
    RunClock clock(ramp_s);
    const Steps from = position();
    const double t0_s = knots.front().t_s;
    constexpr double kNever = std::numeric_limits<double>::infinity();

    // Each motor's next step: segment, index j (1-based) among its n steps there, and the
    // trajectory time it is due at.
    struct Cursor {
        int seg = 1;
        std::int64_t j = 1;
        int sign = 1;
        double tau = kNever;
    };
    auto place = [&](Cursor& c, int i) {
        for (; c.seg <= segments; ++c.seg, c.j = 1) {
            const std::int64_t a = c.seg == 1 ? from[i] : knots[static_cast<std::size_t>(c.seg - 1)].steps[i];
            const std::int64_t d = knots[static_cast<std::size_t>(c.seg)].steps[i] - a;
            const std::int64_t n = std::llabs(d);
            if (c.j > n) continue;
            c.sign = d >= 0 ? 1 : -1;
            const double ta = knots[static_cast<std::size_t>(c.seg - 1)].t_s - t0_s;
            const double tb = knots[static_cast<std::size_t>(c.seg)].t_s - t0_s;
            c.tau = ta + (static_cast<double>(c.j) - 0.5) / static_cast<double>(n) * (tb - ta);
            return;
        }
        c.tau = kNever;
    };
    std::array<Cursor, 3> cur{};
    for (int i = 0; i < 3; ++i) place(cur[i], i);
    // The next pen change: before leaving knot penKnot, at its time.
    int penKnot = 0;
    auto nextPen = [&](int from) {
        if (!m_config.pen) return segments + 1;
        for (int k = from; k < segments; ++k)
            if (knots[static_cast<std::size_t>(k)].pen >= 0) return k;
        return segments + 1;
    };
    penKnot = nextPen(0);
    auto penTau = [&] { return penKnot <= segments ? knots[static_cast<std::size_t>(penKnot)].t_s - t0_s : kNever; };

    const std::int64_t start_ns = m_clock->now_ns();
    auto secs = [&](std::int64_t ns) { return static_cast<double>(ns - start_ns) * 1e-9; };
    auto dueNs = [&](double tau) -> std::int64_t {
        if (tau == kNever) return INT64_MAX;
        const auto w = clock.wallTime(tau);
        return w ? start_ns + static_cast<std::int64_t>(std::llround(*w * 1e9)) : INT64_MAX;
    };
    // Knots reached: every motor has made its steps up to the knot and its time has come.
    auto reached = [&](double tau) {
        int done = segments;
        for (const Cursor& c : cur) done = std::min(done, c.seg - 1);
        int byTime = 0;
        while (byTime < segments && knots[static_cast<std::size_t>(byTime + 1)].t_s - t0_s <= tau + 1e-9) ++byTime;
        return std::min(done, byTime);
    };

    bool holding = false;
    bool stopping = false;
    m_lastHalted = false;
    for (;;) {
        if (m_halt.load() || m_failed.load()) {
            idleOutputs();
            flush();
            m_lastHalted = true;
            m_runHeld = false;
            return;
        }
        const std::int64_t now = m_clock->now_ns();
        if (m_cancel.load() && !stopping) {
            stopping = true;
            clock.rampTo(secs(now), 0.0);
        } else if (!stopping && m_holdRun.load() != holding) {
            holding = !holding;
            clock.rampTo(secs(now), holding ? 0.0 : 1.0);
        }
        const bool atRest = clock.stopped(secs(now));
        m_runHeld = holding && !stopping && atRest;
        m_runKnot = reached(clock.tau(secs(now)));
        if (stopping && atRest) break;
        double nextTau = kNever;
        for (const Cursor& c : cur) nextTau = std::min(nextTau, c.tau);
        if (nextTau == kNever) break;
        if (penTau() < nextTau) {
            // The pen moves at rest at its knot; the run's clock waits while it settles.
            const std::int64_t due = dueNs(penTau());
            if (due - now > kMaxSleep_ns) {
                sleepUntil(now + kMaxSleep_ns);
                continue;
            }
            sleepUntil(due);
            setPen(knots[static_cast<std::size_t>(penKnot)].pen == 1);
            flush();
            clock.pause(secs(m_clock->now_ns()), static_cast<double>(m_config.penSettle_ns) * 1e-9);
            penKnot = nextPen(penKnot + 1);
            continue;
        }
        const std::int64_t next = dueNs(nextTau);
        std::int64_t when = next;
        if (m_config.mode == DriveMode::StepDir && when != INT64_MAX) when = std::max(when, m_lastStepFall + m_config.stepSpace_ns);
        if (when - now > kMaxSleep_ns) {
            // Asleep in slices: a hold, a stop or a halt is seen within a millisecond.
            sleepUntil(now + kMaxSleep_ns);
            continue;
        }
        sleepUntil(when);
        const std::int64_t at = m_clock->now_ns();
        std::array<bool, 3> fire{};
        std::array<int, 3> sign{};
        for (int i = 0; i < 3; ++i) {
            fire[i] = dueNs(cur[i].tau) <= at + kCoincide_ns;
            sign[i] = cur[i].sign;
        }
        const std::int64_t rise = pulse(fire, sign);
        m_samples.push_back(static_cast<std::int32_t>(std::clamp<std::int64_t>(rise - next, 0, INT32_MAX)));
        for (int i = 0; i < 3; ++i) {
            if (!fire[i]) continue;
            ++cur[i].j;
            place(cur[i], i);
        }
    }
    m_runHeld = false;
    m_runKnot = reached(kNever);
    if (m_config.pen && m_penState.load() == 1) {
        setPen(false);
        flush();
    }
}

}  // namespace rrr::drive
