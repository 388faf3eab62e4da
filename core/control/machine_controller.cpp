#include "control/machine_controller.h"

#include "drive/path_limits.h"

#include "kinematics/forward.h"
#include "motion/crank_move.h"
#include "motion/pose_move.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace rrr::control {

namespace {
// Follow sends at most this often; in between the latest target wins.
constexpr int kFollowInterval_ms = 100;

// Where along a checked move it was refused, in words.
QString where(const CrankMoveCheck& c) {
    const double p = 100.0 * c.fraction;
    const auto& t = c.configuration.angles.crank;
    return QCoreApplication::translate("rrr::control::MachineController", "%1 % of the way (cranks %2°, %3°, %4°)")
        .arg(p, 0, 'f', 1)
        .arg(t[0] * 180.0 / M_PI, 0, 'f', 2).arg(t[1] * 180.0 / M_PI, 0, 'f', 2).arg(t[2] * 180.0 / M_PI, 0, 'f', 2);
}

//! The refusal of a checked move, or nullopt when it may go.
drive::Refused refusalOf(const CrankMoveCheck& c) {
    // The context spelled out as a string: lupdate then files the texts under the context
    // that MachineController::tr looks up at run time (it cannot resolve a class's tr from
    // an anonymous namespace).
    QString why;
    switch (c.status) {
    case MoveStatus::Ok:
    case MoveStatus::Degraded: return std::nullopt;
    case MoveStatus::LosesBranch: why = QCoreApplication::translate("rrr::control::MachineController", "the platform would lose its assembly branch at %1"); break;
    case MoveStatus::TypeIISingularity: why = QCoreApplication::translate("rrr::control::MachineController", "it would come within the type II (platform) singularity threshold at %1"); break;
    case MoveStatus::ChangesWorkingMode:
        why = QCoreApplication::translate("rrr::control::MachineController", "chain %1 would pass a type I singularity (change working mode) at %2").arg(c.chain + 1).arg("%1");
        break;
    case MoveStatus::OutsideLimits: why = QCoreApplication::translate("rrr::control::MachineController", "crank %1 would leave its soft limits at %2").arg(c.chain + 1).arg("%1"); break;
    case MoveStatus::Unreachable: return drive::Refusal{drive::Refusal::Reason::PathRefused, QCoreApplication::translate("rrr::control::MachineController", "the target pose is out of reach in the present working mode")};
    case MoveStatus::EndsElsewhere:
        return drive::Refusal{drive::Refusal::Reason::PathRefused, QCoreApplication::translate("rrr::control::MachineController", "the crank path would arrive in another assembly mode, not at the target pose")};
    case MoveStatus::InvalidInput:
        return drive::Refusal{drive::Refusal::Reason::PathRefused, QCoreApplication::translate("rrr::control::MachineController", "the machine's cranks and the target do not make a valid move")};
    }
    return drive::Refusal{drive::Refusal::Reason::PathRefused, why.arg(where(c))};
}

double poseDistance(const Pose& a, const Pose& b, double size) {
    return std::hypot(a.x - b.x, a.y - b.y) / size + std::abs(std::remainder(a.phi - b.phi, 2.0 * M_PI));
}

bool validSpeed(double v) { return std::isfinite(v) && v > 0.0; }

bool isFiniteDegrees(const drive::CrankDegrees& d) { return isFinite(d); }
}  // namespace

MachineController::MachineController(MachineSession* session, std::optional<MachineMemoryStore> memory, QObject* parent)
    : QObject(parent), m_session(session), m_memory(std::move(memory)) {
    qRegisterMetaType<rrr::drive::Refusal>();
    m_followTimer.setInterval(kFollowInterval_ms);
    m_followTimer.setSingleShot(true);
    m_followTimer.setClock(m_session->clock());
    connect(&m_followTimer, &drive::ClockTimer::timeout, this, &MachineController::followTick);
    connect(m_session, &MachineSession::clockChanged, this, [this] { m_followTimer.setClock(m_session->clock()); });
    connect(m_session, &MachineSession::machineChanged, this, &MachineController::attach);
    attach();
}

MachineController::~MachineController() = default;

template <class Body>
drive::Refused MachineController::reported(const char* request, Body&& body) {
    ++m_requestDepth;
    drive::Refused r = body();
    --m_requestDepth;
    if (r && m_requestDepth == 0) emit refused(QString::fromLatin1(request), *r);
    return r;
}

drive::Refused MachineController::jogBy(int motor, double delta_deg, double speed_deg_s) {
    return reported("jog", [&] { return jogByNow(motor, delta_deg, speed_deg_s); });
}

drive::Refused MachineController::jogOneStep(int motor, int direction, double speed_deg_s) {
    return reported("jog", [&] { return jogOneStepNow(motor, direction, speed_deg_s); });
}

drive::Refused MachineController::startHeldJog(int motor, int direction, double speed_deg_s) {
    return reported("held jog", [&] { return startHeldJogNow(motor, direction, speed_deg_s); });
}

drive::Refused MachineController::moveToCranks(const Cranks& cranks, double speed_deg_s) {
    return reported("move", [&] { return moveToCranksNow(cranks, speed_deg_s); });
}

drive::Refused MachineController::moveAlong(const Robot& robot, const Pose& hint, const Cranks& cranks, double speed_deg_s,
                                     Configuration* ends) {
    return reported("checked move", [&] { return moveAlongNow(robot, hint, cranks, speed_deg_s, ends); });
}

drive::Refused MachineController::movePlatform(const Robot& robot, const Pose& hint, const Pose& target, double speed_deg_s) {
    return reported("platform move", [&] { return movePlatformNow(robot, hint, target, speed_deg_s); });
}

drive::Refused MachineController::runPath(const Robot& robot, const Path& path, const std::vector<TrajectorySample>& samples,
                                   const RunOptions& options) {
    return reported("run", [&] { return runPathNow(robot, path, samples, options); });
}

drive::Refused MachineController::setZero(const drive::CrankDegrees& deg) {
    return reported("set zero", [&] { return setZeroNow(deg); });
}

drive::Refused MachineController::startAfresh() {
    return reported("start afresh", [&] { return startAfreshNow(); });
}

void MachineController::attach() {
    drive::Machine* m = machine();
    m_connected = false;
    m_request = Request::None;
    m_heldRestart.reset();
    connect(m, &drive::Machine::stateChanged, this, &MachineController::onStateChanged);
    connect(m, &drive::Machine::positionChanged, this, &MachineController::onPositionChanged);
    connect(m, &drive::Machine::motionFinished, this, &MachineController::onMotionFinished);
    connect(m, &drive::Machine::positionLost, this, &MachineController::onPositionLost);
    connect(m, &drive::Machine::homed, this, [this] {
        // A cycle that ends at the home cranks (the simulation's switches) stands there exactly.
        if (machine()->position() == drive::stepsFor(m_session->motors(), homeCranks())) setCommanded(homeCranks());
        setZeroed(true);
        remember();
    });
    connect(m, &drive::Machine::emergencyStopFinished, this, &MachineController::emergencyStopFinished);
    connect(m, &drive::Machine::runProgress, this, &MachineController::onRunProgress);
    connect(m, &drive::Machine::zeroFinished, this, [this](const drive::RequestOutcome& outcome) {
        if (outcome.confirmed() && m_zeroPending) {
            setCommanded(*m_zeroPending);
            setZeroed(true);
            remember();
        }
        m_zeroPending.reset();
        emit zeroFinished(outcome);
    });
    onStateChanged(m->state());
}

drive::Steps MachineController::commandedSteps() const { return drive::stepsFor(m_session->motors(), m_commanded); }

bool MachineController::busy() const { return m_request != Request::None || machine()->isMoving(); }

bool MachineController::driving() const {
    if (busy() || running() || m_follow || !m_claims.empty()) return true;
    switch (machine()->state()) {
    case drive::MachineState::Run:
    case drive::MachineState::Jog:
    case drive::MachineState::Hold:
    case drive::MachineState::Home: return true;
    default: return false;
    }
}

void MachineController::claim(const QObject* procedure) {
    if (std::find(m_claims.begin(), m_claims.end(), procedure) == m_claims.end()) m_claims.push_back(procedure);
}

void MachineController::release(const QObject* procedure) { std::erase(m_claims, procedure); }

void MachineController::onStateChanged(drive::MachineState state) {
    const bool connected = state != drive::MachineState::Disconnected && state != drive::MachineState::Connecting;
    if (connected && !m_connected) {
        m_connected = true;
        onConnected();
    } else if (!connected && m_connected) {
        m_connected = false;
        m_request = Request::None;
        m_heldRestart.reset();
        if (m_run) finishRun(drive::MotionOutcome{drive::MotionEnd::Lost, tr("the machine is not connected")});
        if (m_follow) {
            m_follow = false;
            emit followChanged(FollowChange{FollowChange::Kind::Ended, tr("the machine is not connected")});
        }
    }
    // Out of a homing cycle (done or interrupted): where the machine now stands counts.
    if (m_connected && state != drive::MachineState::Home && !busy() && !m_zeroPending) syncToReported();
}

void MachineController::onConnected() {
    drive::Machine* m = machine();
    drive::Steps reported = m->position();
    drive::CrankDegrees commanded = drive::degreesOf(m_session->motors(), reported);
    bool zeroed = true;
    bool estop = m_estop;
    const QString key = m->stateKey();
    if (m_memory && !key.isEmpty()) {
        QString problem;
        if (auto saved = m_memory->load(key, &problem)) {
            // An open-loop machine starts from the steps it had counted when it was saved.
            if (saved->reported != reported && m->restorePosition(saved->reported)) {
                reported = m->position();
                commanded = drive::degreesOf(m_session->motors(), reported);
            }
            // The commanded angles hold only while the machine still stands where they
            // were saved; the latch and the zero state hold until cleared.
            if (saved->reported == reported && drive::stepsFor(m_session->motors(), saved->commanded) == reported)
                commanded = saved->commanded;
            zeroed = saved->zeroed;
            estop = estop || saved->estop;
        } else {
            if (!problem.isEmpty()) emit notice(drive::Notice{drive::Notice::Kind::Problem, problem});
            if (firstStart(commanded, zeroed)) reported = m->position();
        }
    }
    if (m->startedFresh()) {
        zeroed = false;
        emit notice(drive::Notice{drive::Notice::Kind::Problem, tr("The controller has just started (an Arduino restarts when its port opens): its position is "
                       "not known. Set zero or home before absolute moves.")});
    }
    setCommanded(commanded);
    setZeroed(zeroed);
    if (estop != m_estop) {
        m_estop = estop;
        emit estopChanged(m_estop);
    }
    remember();
}

bool MachineController::firstStart(drive::CrankDegrees& commanded, bool& zeroed) {
    drive::Machine* m = machine();
    const std::optional<drive::CrankDegrees> at = m->firstStart();
    if (!at || !m->restorePosition(drive::stepsFor(m_session->motors(), *at))) return false;
    commanded = *at;
    zeroed = true;
    emit notice(drive::Notice{drive::Notice::Kind::Info, tr("%1: first start, at the home cranks (%2°, %3°, %4°) and zeroed; it is kept as it is left from now "
                   "on, until it is started afresh")
                    .arg(m->description())
                    .arg((*at)[0]).arg((*at)[1]).arg((*at)[2])});
    return true;
}

drive::Refused MachineController::startAfreshNow() {
    using R = drive::Refusal::Reason;
    drive::Machine* m = machine();
    if (!m->firstStart()) return drive::Refusal{R::BadRequest, tr("only the simulated machine can start afresh: real motors stand where they are")};
    if (busy() || m->state() == drive::MachineState::Home || m->state() == drive::MachineState::Run || m->state() == drive::MachineState::Jog ||
        m->state() == drive::MachineState::Hold)
        return drive::Refusal{R::Busy, tr("the machine is still moving")};
    if (m_zeroPending) return drive::Refusal{R::Busy, tr("a set zero is still waiting for the controller")};
    const QString key = m->stateKey();
    if (m_memory && !key.isEmpty())
        if (auto why = m_memory->forget(key)) return drive::Refusal{R::Controller, tr("cannot forget the kept state: %1").arg(*why)};
    if (m_estop) {
        m_estop = false;
        emit estopChanged(false);
    }
    if (!m_connected) {
        // The next connection is a first start.
        emit notice(drive::Notice{drive::Notice::Kind::Info, tr("%1: started afresh; it stands at the home cranks, zeroed, when it connects").arg(m->description())});
        return std::nullopt;
    }
    drive::CrankDegrees commanded = m_commanded;
    bool zeroed = m_zeroed;
    if (!firstStart(commanded, zeroed)) return drive::Refusal{R::Busy, tr("the machine is still moving")};
    setCommanded(commanded);
    setZeroed(zeroed);
    remember();
    return std::nullopt;
}

void MachineController::onPositionChanged() {
    // A homing cycle is followed once it has ended (onStateChanged, homed).
    if (!m_connected || busy() || m_zeroPending || machine()->state() == drive::MachineState::Home) return;
    syncToReported();
}

void MachineController::syncToReported() {
    // Idle and not where the commanded angles round to: the machine moved without us.
    const drive::Steps reported = machine()->position();
    if (commandedSteps() != reported) {
        setCommanded(drive::degreesOf(m_session->motors(), reported));
        remember();
    }
}

void MachineController::setCommanded(const drive::CrankDegrees& deg) {
    if (deg == m_commanded) return;
    m_commanded = deg;
    emit commandedChanged();
}

void MachineController::setZeroed(bool zeroed) {
    if (zeroed == m_zeroed) return;
    m_zeroed = zeroed;
    emit zeroedChanged(zeroed);
}

void MachineController::remember() {
    if (!m_memory || !m_connected) return;
    const QString key = machine()->stateKey();
    if (key.isEmpty()) return;
    const MachineMemory memory{m_commanded, machine()->position(), m_zeroed, m_estop};
    if (auto why = m_memory->save(key, memory)) emit notice(drive::Notice{drive::Notice::Kind::Problem, tr("Cannot keep the machine state: %1").arg(*why)});
}

void MachineController::onPositionLost(const QString& why) {
    setZeroed(false);
    emit notice(drive::Notice{drive::Notice::Kind::Problem, tr("Position lost: %1").arg(why)});
    remember();
}

drive::Refused MachineController::mayMove(bool absolute) const {
    using R = drive::Refusal::Reason;
    if (m_estop) return drive::Refusal{R::Estop, tr("the E-stop is latched: clear it before moving the machine")};
    if (auto why = machine()->notReady()) return why;
    if (absolute && !m_zeroed)
        return drive::Refusal{R::NotZeroed, tr("the machine's position is not known (it restarted or was reset): set zero or home first")};
    return std::nullopt;
}

drive::Refused MachineController::startStepJog(int motor, double newCommanded, double speed_deg_s) {
    using R = drive::Refusal::Reason;
    if (!std::isfinite(newCommanded)) return drive::Refusal{R::BadRequest, tr("the jog must be a finite angle")};
    if (!validSpeed(speed_deg_s)) return drive::Refusal{R::BadRequest, tr("the speed must be a positive number")};
    drive::CrankDegrees next = m_commanded;
    next[motor] = newCommanded;
    const drive::Steps target = drive::stepsFor(m_session->motors(), next);
    if (auto why = softLimitViolation(m_session->motors(), target)) return drive::Refusal{R::SoftLimit, *why};
    if (m_request == Request::StepJog) {
        // Added to the jog in progress: sent when it ends.
        m_stepSpeed = speed_deg_s;
        setCommanded(next);
        return std::nullopt;
    }
    if (auto why = mayMove(false)) return why;
    if (target == machine()->position()) {
        // Less than half a step away: nothing to move yet, but the angle counts.
        setCommanded(next);
        remember();
        emit motionFinished(drive::MotionOutcome{drive::MotionEnd::Done, {}});
        return std::nullopt;
    }
    if (auto why = machine()->jogTo(target, speed_deg_s)) return why;
    m_request = Request::StepJog;
    m_stepSpeed = speed_deg_s;
    setCommanded(next);
    return std::nullopt;
}

drive::Refused MachineController::jogByNow(int motor, double delta_deg, double speed_deg_s) {
    if (motor < 0 || motor > 2) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("no such motor: %1").arg(motor + 1)};
    return startStepJog(motor, m_commanded[motor] + delta_deg, speed_deg_s);
}

drive::Refused MachineController::jogOneStepNow(int motor, int direction, double speed_deg_s) {
    if (motor < 0 || motor > 2) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("no such motor: %1").arg(motor + 1)};
    if (direction != 1 && direction != -1) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("the jog direction must be +1 or -1")};
    return startStepJog(motor, m_commanded[motor] + direction / m_session->motors()[motor].stepsPerDegree(), speed_deg_s);
}

drive::Refused MachineController::startHeldJogNow(int motor, int direction, double speed_deg_s) {
    if (m_request == Request::HeldJog && m_heldReleased) {
        // Still decelerating from the last release: go again once it has stopped.
        if (auto why = mayMove(false); why && why->reason != drive::Refusal::Reason::Busy) return why;
        m_heldRestart = HeldRestart{motor, direction, speed_deg_s};
        return std::nullopt;
    }
    if (auto why = mayMove(false)) return why;
    if (auto why = machine()->jogContinuous(motor, direction, speed_deg_s)) return why;
    m_request = Request::HeldJog;
    m_heldReleased = false;
    m_heldRestart.reset();
    return std::nullopt;
}

void MachineController::releaseHeldJog() {
    m_heldRestart.reset();
    if (m_request != Request::HeldJog || m_heldReleased) return;
    m_heldReleased = true;
    machine()->cancelJog();
}

drive::Refused MachineController::startMove(const drive::CrankDegrees& deg, double speed_deg_s, bool absolute, drive::PenTravel pen) {
    if (!isFiniteDegrees(deg)) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("the target angles must be finite")};
    if (!validSpeed(speed_deg_s)) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("the speed must be a positive number")};
    if (auto why = mayMove(absolute)) return why;
    const drive::Steps target = drive::stepsFor(m_session->motors(), deg);
    if (target == machine()->position()) {
        // Already there (within half a step): nothing to send.
        setCommanded(deg);
        remember();
        emit motionFinished(drive::MotionOutcome{drive::MotionEnd::Done, {}});
        return std::nullopt;
    }
    if (auto why = machine()->moveTo(target, speed_deg_s, pen)) return why;
    m_request = Request::Move;
    setCommanded(deg);
    return std::nullopt;
}

drive::Refused MachineController::moveTo(const drive::CrankDegrees& deg, double speed_deg_s) {
    return reported("move", [&] { return startMove(deg, speed_deg_s, true); });
}

drive::Refused MachineController::moveBy(const drive::CrankDegrees& delta, double speed_deg_s) {
    return reported("relative move", [&] {
        return startMove({m_commanded[0] + delta[0], m_commanded[1] + delta[1], m_commanded[2] + delta[2]}, speed_deg_s, false);
    });
}

drive::CrankDegrees MachineController::nearestTurn(const Cranks& cranks) const {
    drive::CrankDegrees out{};
    const drive::MotorSet& motors = m_session->motors();
    for (int i = 0; i < 3; ++i) {
        const double want = cranks.theta[i] * 180.0 / M_PI;
        // The model gives angles modulo a turn; the machine counts turns.
        const double turns = std::round((m_commanded[i] - want) / 360.0);
        double best = want + 360.0 * turns;
        const drive::MotorSettings& m = motors[i];
        auto inside = [&](double d) {
            const std::int64_t s = m.stepsForDegrees(d);
            return s >= m.minSteps() && s <= m.maxSteps();
        };
        if (m.softLimits && !inside(best)) {
            for (int k : {-1, 1, -2, 2}) {
                if (inside(best + 360.0 * k)) {
                    best += 360.0 * k;
                    break;
                }
            }
        }
        out[i] = best;
    }
    return out;
}

drive::Refused MachineController::moveToCranksNow(const Cranks& cranks, double speed_deg_s) {
    if (!isFinite(cranks)) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("the target angles must be finite")};
    return moveTo(nearestTurn(cranks), speed_deg_s);
}

void MachineController::onMotionFinished(const drive::MotionOutcome& outcome) {
    const Request was = m_request;
    if (was == Request::None) return;  // not ours (e.g. a move started on the machine directly)
    m_request = Request::None;
    if (was == Request::RunApproach && m_run) {
        if (!outcome.done()) {
            syncToReported();
            remember();
            finishRun(drive::MotionOutcome{outcome.end, tr("the move to the path's start: %1").arg(outcome.detail), 0});
        } else if (m_run->cancelled) {
            remember();
            finishRun(drive::MotionOutcome{drive::MotionEnd::Cancelled, tr("run cancelled before the path started"), 0});
        } else {
            startRunNow();
        }
        return;
    }
    if (was == Request::Run && m_run) {
        drive::MotionOutcome o = outcome;
        const drive::RunKnot& last = m_run->run.knots.back();
        if (o.done() && (machine()->position() != last.steps || machine()->state() != drive::MachineState::Idle))
            o = drive::MotionOutcome{drive::MotionEnd::Aborted, tr("the machine reported the run done but is not idle at its last point"), o.runKnot};
        if (o.done()) setCommanded(last.deg);
        else syncToReported();
        remember();
        finishRun(o);
        return;
    }
    if (was == Request::StepJog && outcome.done() && commandedSteps() != machine()->position()) {
        // More clicks came in meanwhile: go on to the latest commanded angle.
        if (auto why = machine()->jogTo(commandedSteps(), m_stepSpeed)) {
            syncToReported();
            emit motionFinished(drive::MotionOutcome{drive::MotionEnd::Aborted, why->text});
        } else {
            m_request = Request::StepJog;
        }
        return;
    }
    if (!outcome.done()) syncToReported();
    remember();
    emit motionFinished(outcome);
    if (was == Request::HeldJog && m_heldRestart) {
        const HeldRestart r = *m_heldRestart;
        m_heldRestart.reset();
        if (auto why = startHeldJog(r.motor, r.direction, r.speed)) emit notice(drive::Notice{drive::Notice::Kind::Problem, why->text});
    }
    if (m_follow && m_followTarget && !m_followTimer.isActive()) m_followTimer.start();
}

RunPlanning planRun(const Path& path, const std::vector<TrajectorySample>& samples, const drive::CrankDegrees& start,
                    const drive::MotorSet& motors, double segment_s) {
    using R = drive::Refusal::Reason;
    // The refusals read (and are translated) as the controller's own.
    const auto refused = [](R reason, const QString& text) { return RunPlanning{std::nullopt, drive::Refusal{reason, text}}; };
    if (samples.size() < 2) return refused(R::BadRequest, QCoreApplication::translate("rrr::control::MachineController", "the trajectory has fewer than two samples"));
    if (!(segment_s > 0.0) || segment_s > 10.0) return refused(R::BadRequest, QCoreApplication::translate("rrr::control::MachineController", "the segment length must be above 0 and at most 10 s"));
    PlannedRun plan;
    std::vector<double> t;
    std::vector<drive::CrankDegrees> deg;
    t.reserve(samples.size());
    deg.reserve(samples.size());
    plan.sampleSegment.reserve(samples.size());
    std::vector<bool> pens, dwells;
    pens.reserve(samples.size());
    dwells.reserve(samples.size());
    const Cranks first{samples.front().angles.crank};
    drive::CrankDegrees offset{};
    for (int i = 0; i < 3; ++i) offset[i] = start[i] - first.theta[i] * 180.0 / M_PI;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const TrajectorySample& s = samples[k];
        if (s.status != Status::Ok && s.status != Status::Degraded)
            return refused(R::PathRefused, QCoreApplication::translate("rrr::control::MachineController", "the trajectory is not solved at %1 s (check the path first)").arg(s.t, 0, 'f', 3));
        t.push_back(s.t);
        deg.push_back({s.angles.crank[0] * 180.0 / M_PI + offset[0], s.angles.crank[1] * 180.0 / M_PI + offset[1],
                       s.angles.crank[2] * 180.0 / M_PI + offset[2]});
        plan.sampleSegment.push_back(s.segment);
        pens.push_back(s.penDown);
        dwells.push_back(s.dwell);
    }
    for (const Segment& seg : path.segments()) {
        plan.segmentLine.push_back(seg.sourceLine);
        plan.segmentPenLine.push_back(seg.penLine);
    }
    plan.run = drive::resampleRun(t, deg, motors, segment_s, pens, dwells);
    if (plan.run.knots.empty()) return refused(R::BadRequest, QCoreApplication::translate("rrr::control::MachineController", "the trajectory's samples are not finite or not in time order"));
    if (plan.run.segments() < 1) return refused(R::BadRequest, QCoreApplication::translate("rrr::control::MachineController", "the path moves no motor by a step"));
    for (const drive::RunKnot& k : plan.run.knots)
        if (auto why = drive::softLimitViolation(motors, k.steps))
            return refused(R::SoftLimit, QCoreApplication::translate("rrr::control::MachineController", "at %1 s of the path: %2").arg(k.t_s, 0, 'f', 3).arg(*why));
    return RunPlanning{std::move(plan), std::nullopt};
}

drive::Refused MachineController::runPathNow(const Robot& robot, const Path& path, const std::vector<TrajectorySample>& samples,
                                      const RunOptions& options) {
    using R = drive::Refusal::Reason;
    if (auto why = mayRunPath()) return why;
    if (samples.empty()) return drive::Refusal{R::BadRequest, tr("the trajectory has fewer than two samples")};
    // Each motor on the turn nearest its commanded angle; the samples are continuous.
    RunPlanning planning = planRun(path, samples, nearestTurn(Cranks{samples.front().angles.crank}), m_session->motors(), options.segment_s);
    if (!planning.plan) return planning.refusal;
    RunPlan plan{std::move(*planning.plan), false, {}};

    // The platform must start where the path does, on the assembly branch it follows.
    const Pose& startPose = samples.front().pose;
    const std::optional<Configuration> present = presentConfiguration(robot, startPose);
    if (!present) return drive::Refusal{R::PathRefused, tr("the machine's cranks do not assemble the robot (set zero first)")};
    // Assembly modes lie far apart; half a step of crank rounding moves the pose little.
    constexpr double kSameAssembly = 0.05;
    const drive::RunKnot& knot0 = plan.run.knots.front();
    // Follow would chase the model while the run moves the machine: a run ends it.
    const auto endFollow = [this] {
        if (!m_follow) return;
        m_follow = false;
        m_followTarget.reset();
        m_followTimer.stop();
        emit followChanged(FollowChange{FollowChange::Kind::Ended, tr("a path run started")});
    };
    if (knot0.steps == machine()->position()) {
        if (poseDistance(present->pose, startPose, robot.size()) > kSameAssembly)
            return drive::Refusal{R::PathRefused, tr("the machine is at the path's first cranks but in another assembly mode")};
        endFollow();
        m_run = std::move(plan);
        startRunNow();
        return std::nullopt;
    }
    Cranks target;
    for (int i = 0; i < 3; ++i) target.theta[i] = knot0.deg[i] * M_PI / 180.0;
    const auto lim = crankLimits();
    const CrankMoveCheck check = checkCrankMove(robot, *present, target, CrankLimits{lim[0], lim[1]});
    if (auto why = refusalOf(check)) return drive::Refusal{why->reason, tr("the move to the path's start is refused: %1").arg(why->text)};
    if (poseDistance(check.configuration.pose, startPose, robot.size()) > kSameAssembly)
        return drive::Refusal{R::PathRefused, tr("the move to the path's start would arrive in another assembly mode, not at the path's first pose")};
    double speed = options.approachSpeed_deg_s;
    if (!(speed > 0.0)) {
        speed = m_session->motors()[0].maxSpeed_deg_s;
        for (const drive::MotorSettings& m : m_session->motors()) speed = std::min(speed, m.maxSpeed_deg_s);
    }
    endFollow();
    // The travel to the start draws nothing: the pen goes up first.
    if (auto why = startMove(knot0.deg, speed, true, drive::PenTravel::Up)) return why;
    m_request = Request::RunApproach;
    m_run = std::move(plan);
    m_run->last = progressAt(0, RunProgress::Phase::Approach);
    emit runProgress(m_run->last);
    return std::nullopt;
}

drive::Refused MachineController::mayRunPath() const {
    if (m_run || m_request != Request::None) return drive::Refusal{drive::Refusal::Reason::Busy, tr("the machine is still moving")};
    return mayMove(true);
}

void MachineController::startRunNow() {
    if (auto why = machine()->runTrajectory(m_run->run)) {
        syncToReported();
        finishRun(drive::MotionOutcome{drive::MotionEnd::Aborted, why->text, 0});
        return;
    }
    m_request = Request::Run;
    setCommanded(m_run->run.knots.back().deg);
    m_run->last = progressAt(0, RunProgress::Phase::Running);
    emit runProgress(m_run->last);
}

RunProgress MachineController::progressAt(int knot, RunProgress::Phase phase) const {
    RunProgress p;
    p.phase = phase;
    const drive::CrankRun& run = m_run->run;
    p.segments = run.segments();
    p.segment = std::clamp(knot, 0, p.segments);
    p.duration_s = run.duration();
    p.t_s = run.knots[static_cast<std::size_t>(p.segment)].t_s;
    p.fraction = p.duration_s > 0.0 ? p.t_s / p.duration_s : 0.0;
    // The segment to a knot is the one it ends: name the path segment of its end sample.
    const int sample = run.knots[static_cast<std::size_t>(p.segment)].sample;
    p.pathSegment = m_run->sampleSegment[static_cast<std::size_t>(sample)];
    if (p.pathSegment >= 0 && p.pathSegment < static_cast<int>(m_run->segmentLine.size()))
        p.sourceLine = m_run->segmentLine[static_cast<std::size_t>(p.pathSegment)];
    return p;
}

void MachineController::onRunProgress(int knot) {
    if (!m_run || m_request != Request::Run) return;
    m_run->last = progressAt(knot, RunProgress::Phase::Running);
    emit runProgress(m_run->last);
}

void MachineController::finishRun(const drive::MotionOutcome& outcome) {
    if (!m_run) return;
    const bool started = m_run->last.phase == RunProgress::Phase::Running;
    RunProgress at = started ? progressAt(outcome.runKnot >= 0 ? outcome.runKnot : m_run->last.segment, RunProgress::Phase::Finished)
                             : m_run->last;
    at.phase = RunProgress::Phase::Finished;
    const int penLine = started && outcome.penChange ? penLineAfter(outcome.runKnot) : 0;
    if (penLine > 0) {
        // Ended at the pen command before the next segment: that command's line was refused.
        at.sourceLine = penLine;
        at.pathSegment = m_run->sampleSegment[static_cast<std::size_t>(m_run->run.knots[static_cast<std::size_t>(outcome.runKnot + 1)].sample)];
    }
    drive::MotionOutcome o = outcome;
    if (!o.done() && started) {
        QString where = tr("path segment %1").arg(at.pathSegment + 1);
        if (at.sourceLine > 0) where += tr(", line %1").arg(at.sourceLine);
        o.detail = tr("%1 (at %2, %3 s into the run)").arg(o.detail, where).arg(at.t_s, 0, 'f', 2);
    }
    // A run that did not end well must leave the pen up; when the machine cannot say so,
    // the user has to know before touching the paper.
    const std::optional<bool> pen = machine()->penDown();
    if (!o.done() && machine()->hasPen() && pen != false) {
        if (m_estopping && pen == true) {
            // The E-stop's reset (GRBL's soft reset, the port's idle outputs) lifts it next.
            o.detail += tr("; the pen goes up with the E-stop");
        } else {
            o.penUnknown = true;
            o.detail += pen ? tr("; the pen is still down") : tr("; the pen's state is not known (the machine could not be told to lift it)");
        }
    }
    m_run.reset();
    emit runFinished(o, at);
}

int MachineController::penLineAfter(int knot) const {
    const drive::CrankRun& run = m_run->run;
    // The pen lifted after the last segment has no line of its own.
    if (knot < 0 || knot >= run.segments()) return 0;
    const int sample = run.knots[static_cast<std::size_t>(knot + 1)].sample;
    const int segment = m_run->sampleSegment[static_cast<std::size_t>(sample)];
    if (segment < 0 || segment >= static_cast<int>(m_run->segmentPenLine.size())) return 0;
    return m_run->segmentPenLine[static_cast<std::size_t>(segment)];
}

void MachineController::cancelRun() {
    if (!m_run) return;
    if (m_request == Request::RunApproach) m_run->cancelled = true;
    else if (m_request == Request::Run) machine()->cancelRun();
}

void MachineController::setFollow(bool on) {
    if (on == m_follow) return;
    m_follow = on;
    if (!on) {
        m_followTarget.reset();
        m_followTimer.stop();
    }
    emit followChanged(FollowChange{on ? FollowChange::Kind::On : FollowChange::Kind::Off, {}});
}

void MachineController::follow(const Robot& robot, const Pose& pose, const Cranks& cranks, double speed_deg_s) {
    if (!m_follow) return;
    m_followTarget = FollowTarget{robot, pose, cranks};
    m_followSpeed = speed_deg_s;
    if (!m_followTimer.isActive()) m_followTimer.start();
}

void MachineController::followTick() {
    if (!m_follow || !m_followTarget) return;
    if (busy()) return;  // onMotionFinished sends the latest target
    const FollowTarget target = *m_followTarget;
    m_followTarget.reset();
    if (drive::stepsFor(m_session->motors(), nearestTurn(target.cranks)) == machine()->position()) return;
    if (auto why = moveAlong(target.robot, target.pose, target.cranks, m_followSpeed)) {
        m_follow = false;
        emit followChanged(FollowChange{FollowChange::Kind::Ended, why->text});
    }
}

std::array<std::array<double, 3>, 2> MachineController::crankLimits() const {
    const CrankLimits limits = drive::crankLimitsOf(m_session->motors());
    return {limits.min, limits.max};
}

std::vector<Configuration> MachineController::presentConfigurations(const Robot& robot, std::optional<WorkingMode> mode) const {
    Cranks c;
    for (int i = 0; i < 3; ++i) c.theta[i] = m_commanded[i] * M_PI / 180.0;
    std::vector<Configuration> out;
    for (const FkSolution& s : solveForward(robot, c).solutions) {
        if (mode && !(s.mode == *mode)) continue;
        Configuration config{s.pose, s.angles};
        // The machine counts turns: keep the commanded (multi-turn) crank angles.
        config.angles.crank = c.theta;
        out.push_back(config);
    }
    return out;
}

std::optional<Configuration> MachineController::presentConfiguration(const Robot& robot, const Pose& hint,
                                                                     std::optional<WorkingMode> mode) const {
    const std::vector<Configuration> all = presentConfigurations(robot, mode);
    const Configuration* best = nullptr;
    for (const Configuration& c : all)
        if (!best || poseDistance(c.pose, hint, robot.size()) < poseDistance(best->pose, hint, robot.size())) best = &c;
    if (!best) return std::nullopt;
    return *best;
}

drive::Refused MachineController::moveAlongNow(const Robot& robot, const Pose& hint, const Cranks& cranks, double speed_deg_s,
                                        Configuration* ends) {
    if (auto why = mayMove(true)) return why;
    const std::optional<Configuration> present = presentConfiguration(robot, hint);
    if (!present)
        return drive::Refusal{drive::Refusal::Reason::PathRefused, tr("the machine's cranks do not assemble the robot (set zero first)")};
    const drive::CrankDegrees deg = nearestTurn(cranks);
    Cranks target;
    for (int i = 0; i < 3; ++i) target.theta[i] = deg[i] * M_PI / 180.0;
    const auto lim = crankLimits();
    const CrankMoveCheck check = checkCrankMove(robot, *present, target, CrankLimits{lim[0], lim[1]});
    if (auto why = refusalOf(check)) return why;
    drive::Refused started = moveTo(deg, speed_deg_s);
    if (!started && ends) *ends = check.configuration;
    return started;
}

drive::Refused MachineController::movePlatformNow(const Robot& robot, const Pose& hint, const Pose& target, double speed_deg_s) {
    if (auto why = mayMove(true)) return why;
    const std::optional<Configuration> present = presentConfiguration(robot, hint);
    if (!present)
        return drive::Refusal{drive::Refusal::Reason::PathRefused, tr("the machine's cranks do not assemble the robot (set zero first)")};
    const auto lim = crankLimits();
    const PoseMoveCheck check = checkPoseMove(robot, *present, target, CrankLimits{lim[0], lim[1]});
    if (auto why = refusalOf(check)) return why;
    drive::CrankDegrees deg{};
    for (int i = 0; i < 3; ++i) deg[i] = check.target.theta[i] * 180.0 / M_PI;
    return moveTo(deg, speed_deg_s);
}

drive::Refused MachineController::setZeroNow(const drive::CrankDegrees& deg) {
    using R = drive::Refusal::Reason;
    if (!isFiniteDegrees(deg)) return drive::Refusal{R::BadRequest, tr("the zero angles must be finite")};
    if (!m_connected) return drive::Refusal{R::NotConnected, tr("the machine is not connected")};
    if (busy()) return drive::Refusal{R::Busy, tr("the machine is still moving")};
    if (m_zeroPending) return drive::Refusal{R::Busy, tr("a set zero is still waiting for the controller")};
    const drive::Steps steps = drive::stepsFor(m_session->motors(), deg);
    if (auto why = softLimitViolation(m_session->motors(), steps)) return drive::Refusal{R::SoftLimit, *why};
    m_zeroPending = deg;
    machine()->setZero(steps);
    return std::nullopt;
}

void MachineController::emergencyStop() {
    if (m_follow) {
        m_follow = false;
        m_followTarget.reset();
        m_followTimer.stop();
        emit followChanged(FollowChange{FollowChange::Kind::Ended, tr("emergency stop")});
    }
    m_heldRestart.reset();
    m_estopping = true;
    machine()->emergencyStop();
    m_estopping = false;
    if (!m_estop) {
        m_estop = true;
        emit estopChanged(true);
    }
    remember();
}

void MachineController::clearEstop() {
    if (!m_estop) return;
    m_estop = false;
    emit estopChanged(false);
    machine()->refresh();
    if (m_connected && !busy()) syncToReported();
    remember();
    if (machine()->state() == drive::MachineState::Alarm)
        emit notice(drive::Notice{drive::Notice::Kind::Info, tr("E-stop cleared; the controller is in alarm: Unlock (or home) before moving")});
}

void MachineController::hold() { machine()->hold(); }

void MachineController::resume() {
    if (m_estop) {
        emit notice(drive::Notice{drive::Notice::Kind::Problem, tr("the E-stop is latched: clear it before resuming")});
        return;
    }
    machine()->resume();
}

void MachineController::reset() { machine()->reset(); }

void MachineController::unlock() { machine()->unlock(); }

void MachineController::home() {
    if (m_estop) {
        emit notice(drive::Notice{drive::Notice::Kind::Problem, tr("the E-stop is latched: clear it before homing")});
        return;
    }
    machine()->home();
}

}  // namespace rrr::control
