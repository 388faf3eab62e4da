#include "marker_sheet_dialog.h"

#include "camera_feed.h"
#include "charuco_board_fields.h"
#include "panel_util.h"
#include "robot_model.h"

#include "vision/sheet.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

namespace rrr {

std::optional<double> millimetresPerUnit(const QString& units) {
    const QString u = units.trimmed().toLower();
    if (u == QLatin1String("mm") || u == QLatin1String("millimetres") || u == QLatin1String("millimeters")) return 1.0;
    if (u == QLatin1String("cm")) return 10.0;
    if (u == QLatin1String("m")) return 1000.0;
    if (u == QLatin1String("in") || u == QLatin1String("inch") || u == QLatin1String("inches")) return 25.4;
    return std::nullopt;
}

MarkerSheetDialog::MarkerSheetDialog(CameraFeed* feed, const RobotModel* model, QWidget* parent)
    : QDialog(parent), m_feed(feed), m_model(model) {
    setObjectName(QStringLiteral("markerSheetDialog"));
    setWindowTitle(tr("Print marker sheets"));
    auto* column = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

    m_what = new QComboBox(this);
    m_what->setObjectName(QStringLiteral("sheetWhat"));
    m_what->addItem(tr("The setup's markers"), static_cast<int>(What::Markers));
    m_what->addItem(tr("A ChArUco board (camera calibration)"), static_cast<int>(What::Board));
    form->addRow(tr("Print:"), m_what);

    auto* setupRow = new QHBoxLayout;
    m_setupEdit = new QLineEdit(this);
    m_setupEdit->setObjectName(QStringLiteral("sheetSetup"));
    m_setupEdit->setReadOnly(true);
    m_setupChoose = new QPushButton(tr("Choose…"), this);
    setupRow->addWidget(m_setupEdit, 1);
    setupRow->addWidget(m_setupChoose);
    form->addRow(tr("Setup:"), setupRow);
    m_setupLabel = new QLabel(this);
    m_setupLabel->setObjectName(QStringLiteral("sheetSetupMarkers"));
    m_setupLabel->setWordWrap(true);
    form->addRow(QString(), m_setupLabel);

    m_mmPerUnit = new QDoubleSpinBox(this);
    m_mmPerUnit->setObjectName(QStringLiteral("sheetMmPerUnit"));
    m_mmPerUnit->setRange(0.0001, 1e6);
    m_mmPerUnit->setDecimals(4);
    m_mmPerUnit->setSuffix(tr(" mm"));
    m_mmPerUnit->setToolTip(tr("How long one robot unit is on paper: a marker of size s is printed s × this"));
    form->addRow(tr("One robot unit:"), m_mmPerUnit);
    m_unitsHint = new QLabel(this);
    m_unitsHint->setObjectName(QStringLiteral("sheetUnitsHint"));
    m_unitsHint->setWordWrap(true);
    form->addRow(QString(), m_unitsHint);

    m_board = new CharucoBoardFields(QStringLiteral("sheetBoard"), this);
    form->addRow(tr("Board:"), m_board);

    m_format = new QComboBox(this);
    m_format->setObjectName(QStringLiteral("sheetFormat"));
    m_format->addItem(tr("PDF (vector, A4 pages)"), QStringLiteral("pdf"));
    m_format->addItem(tr("PNG (one picture a page)"), QStringLiteral("png"));
    form->addRow(tr("Format:"), m_format);
    m_dpi = new QSpinBox(this);
    m_dpi->setObjectName(QStringLiteral("sheetDpi"));
    m_dpi->setRange(72, 1200);
    m_dpi->setValue(300);
    m_dpi->setSuffix(tr(" dpi"));
    form->addRow(tr("Resolution:"), m_dpi);

    auto* outRow = new QHBoxLayout;
    m_output = new QLineEdit(this);
    m_output->setObjectName(QStringLiteral("sheetOutput"));
    m_output->setPlaceholderText(tr("markers.pdf"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    outRow->addWidget(m_output, 1);
    outRow->addWidget(browse);
    form->addRow(tr("File:"), outRow);
    column->addLayout(form);

    auto* note = new QLabel(tr("Each page has a 100 mm bar: print at 100 % (no fit to page) and measure it."), this);
    note->setWordWrap(true);
    column->addWidget(note);
    m_write = new QPushButton(tr("Write"), this);
    m_write->setObjectName(QStringLiteral("sheetWrite"));
    m_write->setDefault(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    buttons->addButton(m_write, QDialogButtonBox::ActionRole);
    m_message = panel::messageLabel(this, QStringLiteral("sheetMessage"));
    column->addWidget(m_message);
    column->addWidget(buttons);
    resize(620, 440);

    const auto rowsOf = [form](QWidget* field, bool visible) { form->setRowVisible(field, visible); };
    connect(m_what, &QComboBox::currentIndexChanged, this, [this, rowsOf, form, setupRow] {
        const bool markers = static_cast<What>(m_what->currentData().toInt()) == What::Markers;
        rowsOf(m_setupLabel, markers);
        rowsOf(m_mmPerUnit, markers);
        rowsOf(m_unitsHint, markers);
        rowsOf(m_board, !markers);
        form->setRowVisible(setupRow, markers);
        fixExtension();
        updateFields();
    });
    connect(m_format, &QComboBox::currentIndexChanged, this, [this, rowsOf] {
        rowsOf(m_dpi, m_format->currentData().toString() == QLatin1String("png"));
        fixExtension();
    });
    connect(m_setupChoose, &QPushButton::clicked, this, &MarkerSheetDialog::chooseSetup);
    connect(browse, &QPushButton::clicked, this, &MarkerSheetDialog::browse);
    connect(m_write, &QPushButton::clicked, this, [this] { static_cast<void>(write()); });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    // The setup the Camera dock measures with, else the one printed last.
    const QString setup = m_feed->hasSetup() ? m_feed->setupPath() : QSettings().value(QStringLiteral("camera/setup")).toString();
    if (m_feed->hasSetup()) {
        m_setup = m_feed->setup();
        m_setupEdit->setText(setup);
    } else if (!setup.isEmpty()) {
        static_cast<void>(openSetup(setup));
    }
    m_output->setText(QDir(QSettings().value(QStringLiteral("camera/sheetFolder"), QDir::homePath()).toString())
                          .filePath(QStringLiteral("markers.pdf")));
    rowsOf(m_board, false);
    rowsOf(m_dpi, false);
    connect(m_model, &RobotModel::robotChanged, this, &MarkerSheetDialog::updateUnits);
    updateUnits();
    updateFields();
}

void MarkerSheetDialog::updateUnits() {
    const QString units = panel::unitsName(m_model->robot());
    const std::optional<double> mm = millimetresPerUnit(QString::fromStdString(m_model->robot().units()));
    m_mmPerUnit->setValue(mm.value_or(1.0));
    m_unitsHint->setText(mm ? tr("The robot is in %1.").arg(units)
                            : tr("The robot's units are “%1”: give how many millimetres one of them is.").arg(units));
    m_unitsHint->setStyleSheet(mm ? QString() : QStringLiteral("color: #b45309;"));
}

MarkerSheetDialog::~MarkerSheetDialog() {
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
}

void MarkerSheetDialog::showMessage(const QString& text, bool error) {
    m_message->setStyleSheet(error ? QStringLiteral("color: #b91c1c;") : QStringLiteral("color: #166534;"));
    panel::showMessage(m_message, text);
}

std::optional<QString> MarkerSheetDialog::openSetup(const QString& path) {
    try {
        m_setup = vision::loadSetupFile(path.toStdString());
    } catch (const vision::SetupError& e) {
        const QString why = QString::fromStdString(e.what());
        showMessage(why, true);
        return why;
    }
    m_setupEdit->setText(path);
    showMessage({}, false);
    updateFields();
    return std::nullopt;
}

void MarkerSheetDialog::chooseSetup() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Camera setup"), m_setupEdit->text(),
                                                      tr("Camera setup (*.json);;All files (*)"));
    if (!path.isEmpty()) static_cast<void>(openSetup(path));
}

void MarkerSheetDialog::browse() {
    const bool png = m_format->currentData().toString() == QLatin1String("png");
    const QString path = QFileDialog::getSaveFileName(this, tr("Write the sheet"), m_output->text(),
                                                      png ? tr("PNG pictures (*.png)") : tr("PDF (*.pdf)"));
    if (!path.isEmpty()) m_output->setText(path);
    fixExtension();
}

// The file's suffix follows the format (a PNG sheet named .pdf would not be one).
void MarkerSheetDialog::fixExtension() {
    const QString ext = m_format->currentData().toString();
    QString path = m_output->text().trimmed();
    if (path.isEmpty()) return;
    const QFileInfo info(path);
    const QString base = static_cast<What>(m_what->currentData().toInt()) == What::Board ? QStringLiteral("charuco")
                                                                                          : QStringLiteral("markers");
    QString name = info.completeBaseName();
    if (name == QLatin1String("markers") || name == QLatin1String("charuco")) name = base;
    m_output->setText(QDir(info.path()).filePath(name + QLatin1Char('.') + ext));
}

void MarkerSheetDialog::updateFields() {
    if (!m_setup) {
        m_setupLabel->setText(tr("No setup: choose the setup file whose markers to print."));
    } else {
        QStringList base, platform;
        for (const auto& m : m_setup->baseMarkers) base << QString::number(m.id);
        for (const auto& m : m_setup->platformMarkers) platform << QString::number(m.id);
        m_setupLabel->setText(tr("%1 markers: base %2; platform %3.")
                                  .arg(base.size() + platform.size())
                                  .arg(base.join(QStringLiteral(", ")), platform.join(QStringLiteral(", "))));
    }
    m_write->setEnabled(!m_thread);
}

std::optional<QString> MarkerSheetDialog::write() {
    const auto refuse = [this](const QString& why) {
        showMessage(why, true);
        return std::optional<QString>(why);
    };
    if (m_thread) return refuse(tr("A sheet is being written."));
    const QString path = m_output->text().trimmed();
    if (path.isEmpty()) return refuse(tr("Give the file to write."));
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext != QLatin1String("pdf") && ext != QLatin1String("png")) return refuse(tr("The file must end in .pdf or .png."));
    if (!QFileInfo(QFileInfo(path).absolutePath()).isDir())
        return refuse(tr("The folder %1 does not exist.").arg(QFileInfo(path).absolutePath()));
    vision::Sheet sheet;
    const bool markers = static_cast<What>(m_what->currentData().toInt()) == What::Markers;
    try {
        if (markers) {
            if (!m_setup) return refuse(tr("Choose the setup file whose markers to print."));
            sheet = vision::markerSheet(*m_setup, m_mmPerUnit->value());
            m_described = tr("%1 markers").arg(m_setup->baseMarkers.size() + m_setup->platformMarkers.size());
        } else {
            const vision::CharucoBoardSpec b = m_board->board();
            sheet = vision::charucoSheet(b.cols, b.rows, b.square, b.marker);
            m_described = tr("the ChArUco board %1×%2").arg(b.cols).arg(b.rows);
            m_board->remember();
        }
    } catch (const std::invalid_argument& e) {  // SetupError too: a marker larger than the page
        return refuse(tr("Not written: %1").arg(QString::fromStdString(e.what())));
    }
    QSettings().setValue(QStringLiteral("camera/sheetFolder"), QFileInfo(path).absolutePath());
    m_widthMm = sheet.widthMm;
    m_heightMm = sheet.heightMm;
    m_files.clear();
    m_check.reset();
    const double dpi = m_dpi->value();
    const std::string file = path.toStdString();
    m_thread = QThread::create([this, sheet = std::move(sheet), file, dpi] {
        Outcome out;
        try {
            out.files = vision::writeSheet(sheet, file, dpi);
            out.check = vision::verifySheet(out.files, sheet, dpi);
        } catch (const std::exception& e) {
            out.error = e.what();
        }
        m_outcome = std::move(out);
    });
    connect(m_thread, &QThread::finished, this, &MarkerSheetDialog::end);
    m_thread->start();
    showMessage(tr("Writing %1…").arg(QFileInfo(path).fileName()), false);
    updateFields();
    return std::nullopt;
}

void MarkerSheetDialog::end() {
    m_thread->deleteLater();
    m_thread = nullptr;
    const Outcome out = std::move(m_outcome);
    m_outcome = {};
    updateFields();
    if (!out.error.empty()) {
        const QString text = tr("Not written: %1").arg(QString::fromStdString(out.error));
        showMessage(text, true);
        emit finished(WriteEnd::NotWritten, text);
        return;
    }
    QStringList names;
    for (const std::string& f : out.files) {
        m_files << QString::fromStdString(f);
        names << QFileInfo(m_files.back()).fileName();
    }
    m_check = out.check;
    const bool png = m_format->currentData().toString() == QLatin1String("png");
    QString size = tr("%1 × %2 mm").arg(QString::number(m_widthMm, 'f', 1), QString::number(m_heightMm, 'f', 1));
    if (png) size += tr(", %1 dpi").arg(m_dpi->value());
    const QString text = tr("Wrote %1 at true scale (%2): %3. Read back: pages %4, every marker decoded (%5).")
                             .arg(m_described, size, names.join(QStringLiteral(", ")))
                             .arg(out.check.pages)
                             .arg(out.check.markers);
    showMessage(text, false);
    emit finished(WriteEnd::Written, text);
}

}  // namespace rrr
