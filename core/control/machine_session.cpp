#include "control/machine_session.h"

#include "drive/parport_machine.h"
#include "drive/parport_settings.h"
#include "drive/simulated_machine.h"

#include <QSettings>


namespace rrr::control {

MachineSession::MachineSession(QObject* parent, bool persist) : QObject(parent), m_persist(persist) {
    if (m_persist) {
        QSettings settings;
        m_motors = drive::loadMotorSettings(settings);
        m_parport = drive::loadParportConfig(settings);
        m_grbl = drive::loadGrblSettings(settings);
    }
    useSimulated();
}

MachineSession::~MachineSession() {
    if (m_machine) {
        m_machine->disconnect(this);
        m_machine->disconnectMachine();
    }
}

void MachineSession::install(std::unique_ptr<drive::Machine> machine, Backend backend) {
    if (m_machine) {
        m_machine->disconnect(this);
        m_machine->disconnectMachine();
    }
    m_machine = std::move(machine);
    m_backend = backend;
    drive::Machine* m = m_machine.get();
    m->setMotors(m_motors);
    connect(m, &drive::Machine::stateChanged, this, &MachineSession::stateChanged);
    connect(m, &drive::Machine::positionChanged, this, [this] { emit positionChanged(); });
    connect(m, &drive::Machine::error, this, &MachineSession::error);
    connect(m, &drive::Machine::message, this, &MachineSession::message);
    connect(m, &drive::Machine::motionFinished, this, &MachineSession::motionFinished);
    emit machineChanged();
    emit stateChanged(m->state());
    emit positionChanged();
}

void MachineSession::useSimulated() {
    auto machine = std::make_unique<drive::SimulatedMachine>(m_motors);
    machine->setClock(m_clock);
    install(std::move(machine), Backend::Simulated);
}

void MachineSession::useGrbl(const QString& port, const drive::GrblOptions& options) {
    install(std::make_unique<drive::GrblMachine>(port, options, m_motors, m_clock), Backend::Grbl);
}

void MachineSession::useParport(const drive::ParportConfig& config) {
    install(std::make_unique<drive::ParportMachine>(config, m_motors, nullptr, m_clock), Backend::Parport);
}

void MachineSession::setClock(std::shared_ptr<drive::Clock> clock) {
    m_clock = std::move(clock);
    if (auto* sim = qobject_cast<drive::SimulatedMachine*>(m_machine.get()); sim && !sim->isMoving()) sim->setClock(m_clock);
    emit clockChanged();
}

std::shared_ptr<drive::Clock> MachineSession::clock() const { return m_clock ? m_clock : drive::steadyClock(); }

void MachineSession::useMachine(std::unique_ptr<drive::Machine> machine, Backend backend) {
    if (machine) install(std::move(machine), backend);
}

std::optional<QString> MachineSession::setMotors(const drive::MotorSet& motors) {
    for (int i = 0; i < 3; ++i)
        if (auto why = motors[i].validate()) return tr("M%1: %2").arg(i + 1).arg(*why);
    m_motors = motors;
    if (m_persist) {
        QSettings settings;
        drive::saveMotorSettings(settings, m_motors);
    }
    m_machine->setMotors(m_motors);
    emit motorsChanged();
    emit positionChanged();
    return std::nullopt;
}

std::optional<QString> MachineSession::setParportConfig(const drive::ParportConfig& config) {
    if (auto why = validateParport(config)) return why;
    if (config.device.empty()) return tr("no parallel port device given");
    m_parport = config;
    if (m_persist) {
        QSettings settings;
        drive::saveParportConfig(settings, m_parport);
    }
    return std::nullopt;
}

std::optional<QString> MachineSession::setGrblSettings(const drive::GrblSettings& grbl) {
    if (auto why = grbl.validate()) return why;
    m_grbl = grbl;
    if (m_persist) {
        QSettings settings;
        drive::saveGrblSettings(settings, m_grbl);
    }
    return std::nullopt;
}

drive::GrblOptions MachineSession::grblOptions(drive::GrblOptions options) const {
    options.penSettle_s = m_grbl.penSettle_s;
    options.keepDtr = m_grbl.keepDtr;
    return options;
}

std::optional<Cranks> MachineSession::reportedCranks() const {
    if (!m_machine->isConnected()) return std::nullopt;
    return cranksFor(m_machine->position());
}

Cranks MachineSession::cranksFor(const drive::Steps& steps) const {
    Cranks c;
    for (int i = 0; i < 3; ++i) c.theta[i] = m_motors[i].toRadians(steps[i]);
    return c;
}

}  // namespace rrr::control
