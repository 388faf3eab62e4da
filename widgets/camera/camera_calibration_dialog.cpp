#include "camera_calibration_dialog.h"

#include "camera_feed.h"
#include "charuco_board_fields.h"
#include "panel_util.h"

#include "vision/camera_file.h"
#include "vision/frame_source.h"
#include "vision/image.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>


namespace rrr {

namespace {

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

}  // namespace

CameraCalibrationDialog::CameraCalibrationDialog(CameraFeed* feed, Reloader reload, QWidget* parent)
    : QDialog(parent), m_feed(feed), m_reloadSetup(std::move(reload)), m_job(new CameraCalibrationJob(this)) {
    setObjectName(QStringLiteral("cameraCalibrationDialog"));
    setWindowTitle(tr("Camera calibration"));
    auto* column = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Print the ChArUco board (Print marker sheets…), fix it flat, and take 10 to 20 pictures "
                                "with this camera at the size it measures with: the board tilted up to about 40° in "
                                "different directions, covering the whole picture between them."),
                             this);
    intro->setWordWrap(true);
    column->addWidget(intro);

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto* folderRow = new QHBoxLayout;
    m_folder = new QLineEdit(QSettings().value(QStringLiteral("camera/calibrationFolder")).toString(), this);
    m_folder->setObjectName(QStringLiteral("calibrationFolder"));
    m_folder->setPlaceholderText(tr("a folder of pictures of the board"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    browse->setObjectName(QStringLiteral("calibrationBrowse"));
    m_saveFrame = new QPushButton(tr("Save camera frame"), this);
    m_saveFrame->setObjectName(QStringLiteral("calibrationSaveFrame"));
    m_saveFrame->setToolTip(tr("Save the Camera dock's latest frame into the folder as a PNG"));
    folderRow->addWidget(m_folder, 1);
    folderRow->addWidget(browse);
    folderRow->addWidget(m_saveFrame);
    form->addRow(tr("Pictures:"), folderRow);
    m_board = new CharucoBoardFields(QStringLiteral("calibrationBoard"), this);
    form->addRow(tr("Board:"), m_board);
    column->addLayout(form);

    auto* runRow = new QHBoxLayout;
    m_calibrate = new QPushButton(tr("Calibrate"), this);
    m_calibrate->setObjectName(QStringLiteral("calibrationRun"));
    m_calibrate->setDefault(true);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("calibrationCancel"));
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("calibrationProgress"));
    m_stage = new QLabel(this);
    runRow->addWidget(m_calibrate);
    runRow->addWidget(m_cancel);
    runRow->addWidget(m_progress, 1);
    runRow->addWidget(m_stage);
    column->addLayout(runRow);

    m_table = new QTableWidget(0, 4, this);
    m_table->setObjectName(QStringLiteral("calibrationPictures"));
    m_table->setHorizontalHeaderLabels({tr("Picture"), tr("Markers"), tr("Corners"), tr("Result")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    column->addWidget(m_table, 1);
    m_result = new QLabel(this);
    m_result->setObjectName(QStringLiteral("calibrationResult"));
    m_result->setWordWrap(true);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(m_result);

    auto* writeRow = new QHBoxLayout;
    m_write = new QPushButton(tr("Write to setup file…"), this);
    m_write->setObjectName(QStringLiteral("calibrationWrite"));
    m_write->setToolTip(tr("Set the camera section of a setup file; its markers are kept"));
    m_reload = new QPushButton(tr("Reload it in the Camera dock"), this);
    m_reload->setObjectName(QStringLiteral("calibrationReload"));
    writeRow->addWidget(m_write);
    writeRow->addWidget(m_reload);
    writeRow->addStretch();
    column->addLayout(writeRow);
    m_message = panel::messageLabel(this, QStringLiteral("calibrationMessage"));
    column->addWidget(m_message);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    column->addWidget(buttons);
    resize(720, 620);

    m_chooseSetup = [this](const QString& suggested) {
        return QFileDialog::getSaveFileName(this, tr("Write the camera to a setup file"), suggested,
                                            tr("Camera setup (*.json);;All files (*)"), nullptr,
                                            QFileDialog::DontConfirmOverwrite);
    };
    connect(browse, &QPushButton::clicked, this, &CameraCalibrationDialog::browse);
    connect(m_saveFrame, &QPushButton::clicked, this, &CameraCalibrationDialog::saveFrame);
    connect(m_calibrate, &QPushButton::clicked, this, &CameraCalibrationDialog::calibrate);
    connect(m_cancel, &QPushButton::clicked, m_job, &CameraCalibrationJob::cancel);
    connect(m_write, &QPushButton::clicked, this, &CameraCalibrationDialog::writeToSetup);
    connect(m_reload, &QPushButton::clicked, this, &CameraCalibrationDialog::reload);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_job, &CameraCalibrationJob::progress, this, &CameraCalibrationDialog::showProgress);
    connect(m_job, &CameraCalibrationJob::finished, this, &CameraCalibrationDialog::showResult);
    connect(m_folder, &QLineEdit::textChanged, this, &CameraCalibrationDialog::updateButtons);
    connect(m_feed, &CameraFeed::frameChanged, this, &CameraCalibrationDialog::updateButtons);
    updateButtons();
}

void CameraCalibrationDialog::done(int result) {
    // Closing ends a run; its result is dropped with it.
    m_job->cancel();
    QDialog::done(result);
}

void CameraCalibrationDialog::showMessage(const QString& text, bool error) {
    m_message->setStyleSheet(error ? QStringLiteral("color: #b91c1c;") : QStringLiteral("color: #166534;"));
    panel::showMessage(m_message, text);
}

void CameraCalibrationDialog::updateButtons() {
    const bool running = m_job->running();
    m_calibrate->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_board->setEnabled(!running);
    m_folder->setEnabled(!running);
    const bool frame = m_feed->latest().has_value() && !m_feed->latest()->image.empty();
    m_saveFrame->setEnabled(!running && frame && !m_folder->text().trimmed().isEmpty());
    m_write->setEnabled(!running && m_camera.has_value());
    m_reload->setEnabled(!running && !m_written.isEmpty());
}

void CameraCalibrationDialog::browse() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder of ChArUco pictures"), m_folder->text());
    if (!dir.isEmpty()) m_folder->setText(dir);
}

void CameraCalibrationDialog::saveFrame() {
    const std::optional<CameraFrame>& frame = m_feed->latest();
    if (!frame || frame->image.empty()) return showMessage(tr("The Camera dock has no frame to save; start it first."), true);
    const QString folder = m_folder->text().trimmed();
    if (!QDir().mkpath(folder)) return showMessage(tr("Cannot make the folder %1.").arg(folder), true);
    const QDir dir(folder);
    int n = 1;
    while (dir.exists(QStringLiteral("charuco-%1.png").arg(n, 3, 10, QLatin1Char('0')))) ++n;
    const QString path = dir.filePath(QStringLiteral("charuco-%1.png").arg(n, 3, 10, QLatin1Char('0')));
    const std::string file = path.toStdString();
    // Written means read back at the frame's size.
    if (vision::writeImage(frame->image, file)) return showMessage(tr("Cannot write %1.").arg(path), true);
    // Counted as the calibration will read them.
    const int count = static_cast<int>(vision::FrameSource::folderImages(folder.toStdString(), nullptr).size());
    showMessage(tr("Saved %1 (%2×%3 px); %4 pictures in the folder.")
                    .arg(QFileInfo(path).fileName())
                    .arg(frame->image.width())
                    .arg(frame->image.height())
                    .arg(count),
                false);
}

void CameraCalibrationDialog::calibrate() {
    const QString folder = m_folder->text().trimmed();
    if (std::optional<QString> why = m_job->start(folder, m_board->board())) return showMessage(*why, true);
    QSettings().setValue(QStringLiteral("camera/calibrationFolder"), folder);
    m_board->remember();
    m_camera.reset();
    m_written.clear();
    m_table->setRowCount(0);
    m_result->clear();
    m_progress->setRange(0, 0);
    m_stage->setText(tr("Reading the pictures…"));
    showMessage({}, false);
    updateButtons();
}

void CameraCalibrationDialog::showProgress(CameraCalibrationJob::Stage stage, int done, int total) {
    if (!m_job->running()) return;
    switch (stage) {
    case CameraCalibrationJob::Stage::Reading: m_stage->setText(tr("Reading picture %1 of %2…").arg(done + 1).arg(total)); break;
    case CameraCalibrationJob::Stage::Searching: m_stage->setText(tr("Finding the board: %1 of %2…").arg(done).arg(total)); break;
    case CameraCalibrationJob::Stage::Solving: m_stage->setText(tr("Solving for the camera…")); break;
    }
    if (stage == CameraCalibrationJob::Stage::Solving) {
        m_progress->setRange(0, 0);  // one call of unknown length
    } else {
        m_progress->setRange(0, 2 * std::max(total, 1));
        m_progress->setValue(stage == CameraCalibrationJob::Stage::Reading ? done : total + done);
    }
}

void CameraCalibrationDialog::showResult() {
    m_progress->setRange(0, 1);
    m_progress->setValue(1);
    m_stage->clear();
    updateButtons();
    if (!m_job->result()) return;
    const CalibrationRun& run = *m_job->result();
    const vision::CameraCalibration& cal = run.calibration;
    using Status = vision::CalibrationStatus;

    m_table->setRowCount(0);
    const auto addRow = [this](const QString& name, const QString& markers, const QString& corners, const QString& result, bool used) {
        const int r = m_table->rowCount();
        m_table->insertRow(r);
        const QStringList cells{name, markers, corners, result};
        for (int c = 0; c < 4; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (!used) item->setForeground(QColor(0xb9, 0x1c, 0x1c));
            m_table->setItem(r, c, item);
        }
    };
    int used = 0;
    for (const vision::ImageCorners& img : cal.images) {
        QString result;
        const bool ok = img.corners >= vision::kMinCharucoCorners;
        if (ok && cal.status == Status::Ok) result = tr("used, %1 px RMS").arg(number(img.rmsPx, 3));
        else if (ok) result = tr("usable");
        else if (img.markers == 0) result = tr("rejected: no board markers found");
        else result = tr("rejected: %1 corners, %2 needed").arg(img.corners).arg(vision::kMinCharucoCorners);
        used += ok;
        addRow(QString::fromStdString(img.name), QString::number(img.markers), QString::number(img.corners), result, ok);
    }
    for (const UnreadablePicture& p : run.unreadable) addRow(p.name, QStringLiteral("—"), QStringLiteral("—"), tr("rejected: %1").arg(p.reason), false);
    m_table->resizeColumnsToContents();
    const int pictures = static_cast<int>(cal.images.size() + run.unreadable.size());

    switch (cal.status) {
    case Status::Ok: break;
    case Status::Cancelled: m_result->clear(); return showMessage(tr("Cancelled; nothing was calibrated."), true);
    case Status::TooFewViews:
        m_result->clear();
        return showMessage(tr("Only %1 of %2 pictures show the board well enough (at least %3 corners); at least 3 are "
                              "needed. Check the board (columns × rows, square, marker) or take more pictures.")
                               .arg(used)
                               .arg(pictures)
                               .arg(vision::kMinCharucoCorners),
                           true);
    case Status::NotTheBoard:
        m_result->clear();
        return showMessage(tr("The reprojection error is %1 px (more than %2 px): the pictures do not match the board "
                              "described. Check columns × rows, square and marker.")
                               .arg(number(cal.rmsPx, 2), number(vision::kMaxCalibrationRmsPx, 0)),
                           true);
    case Status::NotConverged:
        m_result->clear();
        return showMessage(tr("The calibration did not converge: take pictures from more directions, with the board "
                              "tilted."),
                           true);
    case Status::BadBoard:
    case Status::MixedSizes:
        m_result->clear();
        return showMessage(tr("Not calibrated: %1").arg(QString::fromStdString(cal.message)), true);
    }
    m_camera = cal.camera;
    const Eigen::Matrix3d& k = cal.camera.matrix;
    const auto& s = cal.sigmaIntrinsics;
    const auto& d = cal.camera.distortion;
    m_result->setText(tr("Reprojection error: %1 px RMS over %2 of %3 pictures.\n"
                         "Camera %4×%5 px: fx %6 ± %7, fy %8 ± %9, cx %10 ± %11, cy %12 ± %13 px.\n"
                         "Distortion: k1 %14, k2 %15, p1 %16, p2 %17, k3 %18.")
                          .arg(number(cal.rmsPx, 3))
                          .arg(cal.imagesUsed)
                          .arg(pictures)
                          .arg(cal.camera.width)
                          .arg(cal.camera.height)
                          .arg(number(k(0, 0), 2), number(s[0], 2), number(k(1, 1), 2), number(s[1], 2), number(k(0, 2), 2),
                               number(s[2], 2), number(k(1, 2), 2), number(s[3], 2))
                          .arg(number(d[0], 5), number(d[1], 5), number(d[2], 5), number(d[3], 5), number(d[4], 5)));
    showMessage(tr("Calibrated. Write it to the setup file the Camera dock measures with."), false);
    updateButtons();
}

void CameraCalibrationDialog::writeToSetup() {
    if (!m_camera) return;
    QString suggested = m_feed->setupPath();
    if (suggested.isEmpty()) suggested = QDir(m_folder->text()).filePath(QStringLiteral("setup.json"));
    const QString path = m_chooseSetup ? m_chooseSetup(suggested) : QString();
    if (path.isEmpty()) return;
    const vision::CameraWrite w = vision::writeCameraSection(path.toStdString(), *m_camera);
    if (w.status != vision::CameraWriteStatus::Written) {
        m_written.clear();
        updateButtons();
        return showMessage(tr("Not written: %1").arg(QString::fromStdString(w.message)), true);
    }
    const QString name = QFileInfo(path).fileName();
    if (w.isSetup) {
        m_written = path;
        showMessage(tr("Wrote the camera into %1 and read it back; its markers are kept.").arg(name), false);
    } else {
        m_written.clear();
        showMessage(tr("Wrote the camera into %1 and read it back. It has no markers yet: add base_markers and "
                       "platform_markers (see the README) to measure with it.")
                        .arg(name),
                    false);
    }
    updateButtons();
}

void CameraCalibrationDialog::reload() {
    if (m_written.isEmpty() || !m_reloadSetup) return;
    if (std::optional<QString> why = m_reloadSetup(m_written)) return showMessage(tr("Not reloaded: %1").arg(*why), true);
    showMessage(tr("The Camera dock measures with %1 now.").arg(QFileInfo(m_written).fileName()), false);
}

}  // namespace rrr
