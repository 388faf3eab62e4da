#include "robot_calibrator.h"

#include "robot_text.h"

#include "control/calibration_plan.h"
#include "io/robot_file.h"
#include "io/samples_file.h"
#include "io/text_file.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QMetaObject>
#include <QPointer>

#include <chrono>

namespace rrr {

RobotCalibrator::RobotCalibrator(control::MachineController* controller, control::PoseCamera* camera, QObject* parent)
    : QObject(parent), m_controller(controller), m_camera(camera) {
    qRegisterMetaType<rrr::RobotCalibrator::Phase>();
    if (m_controller && m_camera) {
        m_collector = std::make_unique<control::CalibrationCollector>(m_controller, m_camera);
        connect(m_collector.get(), &control::CalibrationCollector::progress, this, &RobotCalibrator::onCollected);
        connect(m_collector.get(), &control::CalibrationCollector::finished, this, &RobotCalibrator::onCollectorFinished);
    }
}

RobotCalibrator::~RobotCalibrator() {
    ++m_generation;
    if (m_collector) m_collector->cancel();
    joinWorker();
}

void RobotCalibrator::joinWorker() {
    if (m_worker.joinable()) m_worker.join();
}

void RobotCalibrator::waitForWorker() {
    joinWorker();
    // The result comes through the event loop.
    QCoreApplication::sendPostedEvents(this);
}

std::vector<CalibrationSample> RobotCalibrator::samples() const {
    std::vector<CalibrationSample> out;
    out.reserve(m_entries.size());
    for (const CalibrationEntry& e : m_entries) out.push_back(e.sample);
    return out;
}

void RobotCalibrator::setPhase(Phase phase) {
    if (phase == m_phase) return;
    m_phase = phase;
    emit phaseChanged(phase);
}

void RobotCalibrator::changed() {
    // An identification describes the samples it was made from.
    m_result.reset();
    emit samplesChanged();
}

std::optional<QString> RobotCalibrator::whyNoSample() const {
    if (busy()) return tr("wait until the present task ends");
    if (!m_controller) return tr("there is no machine");
    if (!m_camera) return tr("there is no camera");
    if (const drive::Refused r = m_controller->mayRunPath()) return r->text;
    if (m_controller->machine()->position() != m_controller->commandedSteps())
        return tr("the machine does not stand at its commanded position");
    return std::nullopt;
}

std::optional<QString> RobotCalibrator::takeSample() {
    if (std::optional<QString> why = whyNoSample()) return why;
    const drive::CrankDegrees commanded = m_controller->commanded();
    const drive::Steps steps = m_controller->machine()->position();
    setPhase(Phase::Measuring);
    const int generation = ++m_generation;
    QPointer<RobotCalibrator> self(this);
    m_camera->measure([self, generation, commanded, steps](const control::PoseReading& reading) {
        if (!self || self->m_generation != generation || self->m_phase != Phase::Measuring) return;
        self->setPhase(Phase::Idle);
        if (!reading.ok) {
            emit self->failed(tr("No sample taken: %1").arg(QString::fromStdString(reading.message)));
            return;
        }
        drive::Machine* m = self->m_controller->machine();
        if (m->state() != drive::MachineState::Idle || m->position() != steps || self->m_controller->commanded() != commanded) {
            emit self->failed(tr("No sample taken: the machine moved while the camera measured"));
            return;
        }
        CalibrationEntry e;
        e.origin = CalibrationEntry::Origin::Hand;
        for (int i = 0; i < 3; ++i) e.sample.commanded.theta[i] = degToRad(commanded[static_cast<std::size_t>(i)]);
        e.sample.measured = reading.pose;
        e.sample.covariance = reading.covariance;
        self->m_entries.push_back(e);
        self->changed();
        emit self->sampleTaken(static_cast<int>(self->m_entries.size()) - 1);
    });
    return std::nullopt;
}

std::optional<QString> RobotCalibrator::whyNoCollection() const {
    if (busy()) return tr("wait until the present task ends");
    if (!m_controller) return tr("there is no machine");
    if (!m_camera) return tr("there is no camera");
    if (const drive::Refused r = m_controller->mayRunPath()) return r->text;
    return std::nullopt;
}

std::optional<QString> RobotCalibrator::startCollection(const Robot& robot, const Pose& hint, const WorkingMode& mode, int count, double speed_deg_s,
                                                        std::function<bool(const Pose&)> inView) {
    if (std::optional<QString> why = whyNoCollection()) return why;
    if (count < kMinCalibrationSamples || count > 1000)
        return tr("the number of poses must be from %1 to 1000").arg(kMinCalibrationSamples);
    if (!(speed_deg_s >= 0.1 && speed_deg_s <= 10000)) return tr("the crank speed must be from 0.1 to 10000 °/s");
    std::string why;
    const std::optional<CalibrationDesignOptions> options =
        control::machineDesignOptions(*m_controller, robot, hint, mode, count, std::move(inView), &why);
    if (!options) return QString::fromStdString(why);
    joinWorker();
    m_plan = Plan{robot, mode, speed_deg_s, hint};
    m_cancel = false;
    m_collected = 0;
    setPhase(Phase::Planning);
    const int generation = ++m_generation;
    // Hundreds of candidates, each a 21-column information matrix: not on the GUI thread.
    m_worker = std::thread([this, generation, robot, mode, o = *options] {
        auto design = std::make_shared<CalibrationDesign>(designCalibrationPoses(robot, mode, o));
        // `this` outlives the thread: the destructor joins it.
        QMetaObject::invokeMethod(this, [this, generation, design] { onPlanned(generation, design); }, Qt::QueuedConnection);
    });
    return std::nullopt;
}

void RobotCalibrator::onPlanned(int generation, std::shared_ptr<CalibrationDesign> design) {
    if (generation != m_generation || m_phase != Phase::Planning) return;
    joinWorker();
    control::CollectOutcome outcome;
    outcome.pose = 0;
    if (m_cancel) {
        setPhase(Phase::Idle);
        outcome.end = control::CollectEnd::Cancelled;
        outcome.detail = "cancelled";
        emit collectionFinished(outcome, tr("Cancelled before the first move; no samples taken."));
        return;
    }
    if (!design->ok) {
        setPhase(Phase::Idle);
        outcome.end = control::CollectEnd::MoveRefused;
        outcome.detail = design->message;
        emit collectionFinished(outcome, tr("No poses to visit: %1").arg(QString::fromStdString(design->message)));
        return;
    }
    const int poses = static_cast<int>(design->poses.size());
    if (const drive::Refused r = m_collector->start(m_plan->robot, m_plan->mode, design->poses, m_plan->speed_deg_s, m_plan->from)) {
        setPhase(Phase::Idle);
        outcome.end = control::CollectEnd::MoveRefused;
        outcome.detail = r->text.toStdString();
        emit collectionFinished(outcome, tr("The collection was refused: %1").arg(r->text));
        return;
    }
    setPhase(Phase::Collecting);
    emit planned(poses);
    emit progress(0, poses);
}

void RobotCalibrator::onCollected(int pose, int poses) {
    if (m_phase != Phase::Collecting) return;
    const std::vector<control::CollectedSample>& got = m_collector->samples();
    // Each sample joins the list as soon as it is measured: nothing is lost if the collection fails later.
    for (std::size_t k = static_cast<std::size_t>(m_collected); k < got.size(); ++k) {
        CalibrationEntry e;
        e.origin = CalibrationEntry::Origin::Collected;
        e.pose = got[k].pose;
        e.sample = got[k].sample();
        m_entries.push_back(e);
    }
    m_collected = static_cast<int>(got.size());
    changed();
    emit progress(pose + 1, poses);
}

void RobotCalibrator::onCollectorFinished(const control::CollectOutcome& outcome) {
    if (m_phase != Phase::Collecting) return;
    setPhase(Phase::Idle);
    QString text;
    const int total = m_collected;
    if (outcome.end == control::CollectEnd::Done) {
        text = tr("Collected %1 samples.").arg(total);
    } else if (outcome.end == control::CollectEnd::Cancelled) {
        text = tr("Cancelled at pose %1; samples kept: %2.").arg(outcome.pose + 1).arg(total);
    } else {
        text = tr("Stopped at pose %1: %2; samples kept: %3.")
                   .arg(outcome.pose + 1)
                   .arg(QString::fromStdString(outcome.detail))
                   .arg(total);
    }
    emit collectionFinished(outcome, text);
}

void RobotCalibrator::cancel() {
    switch (m_phase) {
    case Phase::Planning: m_cancel = true; break;
    case Phase::Collecting: m_collector->cancel(); break;
    case Phase::Measuring:
        ++m_generation;
        setPhase(Phase::Idle);
        break;
    default: break;
    }
}

std::optional<QString> RobotCalibrator::identify(const Robot& nominal) {
    if (busy()) return tr("wait until the present task ends");
    if (static_cast<int>(m_entries.size()) < kMinCalibrationSamples)
        return tr("the identification needs at least %1 samples; there are %2").arg(kMinCalibrationSamples).arg(m_entries.size());
    joinWorker();
    setPhase(Phase::Identifying);
    const int generation = ++m_generation;
    m_worker = std::thread([this, generation, nominal, samples = samples()] {
        const auto start = std::chrono::steady_clock::now();
        auto result = std::make_shared<RobotCalibration>(calibrateRobot(nominal, samples));
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        QMetaObject::invokeMethod(this, [this, generation, result, ms] { onIdentified(generation, result, ms); }, Qt::QueuedConnection);
    });
    m_nominal = nominal;
    return std::nullopt;
}

void RobotCalibrator::onIdentified(int generation, std::shared_ptr<RobotCalibration> result, double ms) {
    if (generation != m_generation || m_phase != Phase::Identifying) return;
    joinWorker();
    m_result = std::move(*result);
    m_identifyMs = ms;
    setPhase(Phase::Idle);
    emit identified();
}

std::optional<Robot> RobotCalibrator::calibratedRobot() const {
    if (!m_result || !m_result->ok || !m_result->robot || !m_nominal) return std::nullopt;
    Robot robot = *m_result->robot;
    robot.setTools(m_nominal->tools());
    return robot;
}

std::optional<QString> RobotCalibrator::loadSamples(const QString& path) {
    if (busy()) return tr("wait until the present task ends");
    std::vector<CalibrationSample> read;
    try {
        read = loadSamplesFile(path.toStdString());
    } catch (const SamplesError& e) {
        return tr("Cannot read the samples:\n%1").arg(QString::fromStdString(e.what()));
    }
    m_entries.clear();
    for (const CalibrationSample& s : read) {
        CalibrationEntry e;
        e.origin = CalibrationEntry::Origin::File;
        e.sample = s;
        m_entries.push_back(e);
    }
    changed();
    return std::nullopt;
}

std::optional<QString> RobotCalibrator::saveSamples(const QString& path, const QString& comment) const {
    try {
        writeSamplesFile(path.toStdString(), samples(), comment.toStdString());
    } catch (const SamplesError& e) {
        return tr("Cannot save the samples:\n%1").arg(QString::fromStdString(e.what()));
    }
    return std::nullopt;
}

bool RobotCalibrator::removeSamples(std::vector<int> rows) {
    if (busy()) return false;
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    bool any = false;
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
        if (*it < 0 || *it >= static_cast<int>(m_entries.size())) continue;
        m_entries.erase(m_entries.begin() + *it);
        any = true;
    }
    if (any) changed();
    return any;
}

std::optional<QString> RobotCalibrator::saveCalibratedRobot(const QString& path) const {
    const std::optional<Robot> robot = calibratedRobot();
    if (!robot) return tr("Identify the robot first.");
    try {
        const std::string text = robotToJson(*robot);
        writeTextFileVerified(path.toStdString(), text);
        // Read back through the robot-file reader: a robot file, and the same robot.
        const Robot back = loadRobotFile(path.toStdString());
        if (robotToJson(back) != text)
            throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' does not read back as written"), {path.toStdString()});
    } catch (const std::exception& e) {
        return tr("Cannot save the calibrated robot:\n%1").arg(robotErrorText(e));
    }
    return std::nullopt;
}

}  // namespace rrr
