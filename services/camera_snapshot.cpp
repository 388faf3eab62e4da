#include "camera_snapshot.h"

#include "vision/camera_setup.h"
#include "vision/image.h"

#include <QFileInfo>

namespace rrr {

CameraSnapshot CameraSnapshot::measure(const QString& imageFile, const QString& setupFile) {
    CameraSnapshot out;
    vision::CameraSetup setup;
    try {
        setup = vision::loadSetupFile(setupFile.toStdString());
    } catch (const std::exception& e) {
        out.message = tr("Cannot use the camera setup “%1”: %2").arg(setupFile, QString::fromStdString(e.what()));
        return out;
    }
    const QFileInfo info(imageFile);
    if (!info.isFile()) {
        out.message = tr("The camera image “%1” is not a file.").arg(imageFile);
        return out;
    }
    const vision::Image image = vision::readImage(imageFile.toStdString(), vision::ReadAs::Grey);
    if (image.empty()) {
        out.message = tr("The camera image “%1” cannot be read as an image.").arg(imageFile);
        return out;
    }
    out.measurement = vision::measureImage(setup, image);
    switch (out.measurement.status) {
    case vision::MeasureStatus::Ok: out.status = Status::Ok; break;
    case vision::MeasureStatus::WrongImageSize:
        out.message = tr("The camera image “%1”: %2").arg(imageFile, QString::fromStdString(out.measurement.message));
        break;
    case vision::MeasureStatus::NoBasePlane:
    case vision::MeasureStatus::NoPlatform:
    case vision::MeasureStatus::TooBlurred:
    case vision::MeasureStatus::TooDark:
    case vision::MeasureStatus::Overexposed:
        out.status = Status::NotFound;
        out.message = tr("The camera image “%1”: %2").arg(imageFile, QString::fromStdString(out.measurement.message));
        break;
    }
    return out;
}

}  // namespace rrr
