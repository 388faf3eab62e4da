#include "camera_calibration_job.h"

#include "vision/frame_source.h"

#include <QFileInfo>

namespace rrr {

CameraCalibrationJob::CameraCalibrationJob(QObject* parent) : QObject(parent) {
    qRegisterMetaType<rrr::CameraCalibrationJob::Stage>();
}

CameraCalibrationJob::~CameraCalibrationJob() {
    if (!m_thread) return;
    m_cancel = true;
    m_thread->wait();
    delete m_thread;
}

std::optional<QString> CameraCalibrationJob::start(const QString& folder, const vision::CharucoBoardSpec& board) {
    if (m_thread) return tr("A calibration is already running.");
    if (std::optional<std::string> problem = vision::charucoBoardProblem(board)) return QString::fromStdString(*problem);
    if (folder.trimmed().isEmpty()) return tr("Choose the folder of ChArUco pictures first.");
    std::string error;
    std::vector<std::string> files = vision::FrameSource::folderImages(folder.toStdString(), &error);
    if (files.empty()) return QString::fromStdString(error);
    m_cancel = false;
    m_result.reset();
    m_thread = QThread::create([this, folder, board, files = std::move(files)] { m_pending = work(folder, board, files); });
    m_thread->setObjectName(QStringLiteral("cameraCalibration"));
    connect(m_thread, &QThread::finished, this, [this] {
        m_thread->deleteLater();
        m_thread = nullptr;
        m_result = std::move(m_pending);
        m_pending = {};
        emit finished();
    });
    m_thread->start(QThread::LowPriority);
    return std::nullopt;
}

void CameraCalibrationJob::report(Stage stage, int done, int total) {
    // Queued into the GUI thread; the job outlives its thread (the destructor waits).
    QMetaObject::invokeMethod(this, [this, stage, done, total] { emit progress(stage, done, total); }, Qt::QueuedConnection);
}

CalibrationRun CameraCalibrationJob::work(QString folder, vision::CharucoBoardSpec board, std::vector<std::string> files) {
    CalibrationRun run;
    run.folder = std::move(folder);
    run.board = board;
    std::vector<std::pair<std::string, vision::Image>> images;
    const int n = static_cast<int>(files.size());
    for (int i = 0; i < n; ++i) {
        if (m_cancel) {
            run.calibration.status = vision::CalibrationStatus::Cancelled;
            run.calibration.message = "cancelled";
            return run;
        }
        report(Stage::Reading, i, n);
        const std::string& file = files[static_cast<std::size_t>(i)];
        const QString name = QFileInfo(QString::fromStdString(file)).fileName();
        vision::Image image = vision::readImage(file, vision::ReadAs::Grey);
        if (image.empty()) {
            run.unreadable.push_back({name, tr("cannot be read as an image")});
            continue;
        }
        const vision::Image& first = images.empty() ? image : images.front().second;
        if (image.width() != first.width() || image.height() != first.height()) {
            run.unreadable.push_back({name, tr("is %1×%2 px, the first picture %3×%4")
                                                .arg(image.width())
                                                .arg(image.height())
                                                .arg(first.width())
                                                .arg(first.height())});
            continue;
        }
        images.emplace_back(name.toStdString(), std::move(image));
    }
    const int usable = static_cast<int>(images.size());
    run.calibration = vision::calibrateCharuco(images, board, [this, usable](int done, int) {
        report(done < usable ? Stage::Searching : Stage::Solving, done, usable);
        return !m_cancel;
    });
    if (m_cancel && run.calibration.status == vision::CalibrationStatus::Ok) {
        // Cancelled during the solve: its result is dropped, as the user asked.
        run.calibration.status = vision::CalibrationStatus::Cancelled;
        run.calibration.message = "cancelled";
    }
    return run;
}

}  // namespace rrr
