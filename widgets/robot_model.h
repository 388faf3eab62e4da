#pragma once
//! The document of the studio: the robot, the current configuration, working and assembly
//! mode. Panels and the view observe it; nothing else owns robot state.

#include "kinematics/forward.h"
#include "kinematics/inverse.h"
#include "kinematics/robot.h"

#include <QObject>
#include <QString>

#include <optional>

namespace rrr {

class RobotModel : public QObject {
    Q_OBJECT
public:
    explicit RobotModel(QObject* parent = nullptr);

    const Robot& robot() const;
    //! The current closed configuration (pose + six angles).
    const Configuration& configuration() const;
    Pose pose() const { return configuration().pose; }
    Cranks cranks() const;
    WorkingMode workingMode() const;

    //! Machine position reported by a connected drive (crank angles), if any: drawn
    //! beside the model pose by the view when they differ.
    std::optional<Cranks> machineCranks() const;
    void setMachineCranks(std::optional<Cranks> cranks);

signals:
    //! Any change of robot, configuration or modes.
    void changed();
    void robotChanged();
    void machineCranksChanged();
};

}  // namespace rrr
