#include "path_panel.h"

#include "geometry_field.h"
#include "panel_util.h"
#include "path_csv.h"
#include "video_export_dialog.h"
#include "video_export_job.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>

namespace rrr {

namespace {

enum Page { ShapePage = 0, WaypointPage = 1, FilePage = 2 };

QDoubleSpinBox* rateSpin(QWidget* parent, const QString& name, const QString& suffix) {
    auto* spin = new QDoubleSpinBox(parent);
    spin->setObjectName(name);
    spin->setRange(0.1, 100000.0);
    spin->setDecimals(1);
    spin->setSuffix(suffix);
    spin->setKeyboardTracking(false);
    return spin;
}

double cell(const QTableWidget* table, int row, int column, bool* ok) {
    const QTableWidgetItem* item = table->item(row, column);
    return item ? item->text().trimmed().toDouble(ok) : (*ok = false, 0.0);
}

}  // namespace

PathPanel::PathPanel(PathModel* path, QWidget* parent) : QWidget(parent), m_path(path) {
    setObjectName(QStringLiteral("pathPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(buildSourceBox());
    layout->addWidget(buildOptionsBox());
    layout->addWidget(buildResultsBox());
    m_message = panel::messageLabel(this, QStringLiteral("message"));
    layout->addWidget(m_message);
    layout->addStretch();
    wireModel();

    m_shapeKind->setCurrentIndex(static_cast<int>(PathShape::Kind::Circle));
    m_ccw->setChecked(true);
    m_phi1->setEnabled(false);
    configureForRobot();
    showShapeRows();
    refresh();
}

// The path's source: a shape, a waypoint table or a file, one page each.
QGroupBox* PathPanel::buildSourceBox() {
    auto* sourceBox = new QGroupBox(tr("Path"), this);
    auto* sourceLayout = new QVBoxLayout(sourceBox);
    m_source = new QComboBox(sourceBox);
    m_source->setObjectName(QStringLiteral("pathSource"));
    m_source->addItems({tr("Shape"), tr("Waypoints"), tr("File")});
    sourceLayout->addWidget(m_source);
    m_pages = new QStackedWidget(sourceBox);
    sourceLayout->addWidget(m_pages);
    m_pages->addWidget(buildShapePage());
    m_pages->addWidget(buildWaypointPage());
    m_pages->addWidget(buildFilePage());
    connect(m_source, &QComboBox::currentIndexChanged, m_pages, &QStackedWidget::setCurrentIndex);
    return sourceBox;
}

// Every parameter of every shape kind; showShapeRows() shows those of the chosen kind.
QWidget* PathPanel::buildShapePage() {
    auto* shapePage = new QWidget(m_pages);
    m_shapeForm = new QFormLayout(shapePage);
    m_shapeForm->setContentsMargins(0, 0, 0, 0);
    m_shapeKind = new QComboBox(shapePage);
    m_shapeKind->setObjectName(QStringLiteral("shapeKind"));
    // In the order of PathShape::Kind.
    m_shapeKind->addItems({tr("Line"), tr("Arc"), tr("Circle"), tr("Rectangle"), tr("Regular polygon")});
    m_shapeForm->addRow(tr("Shape"), m_shapeKind);
    m_cx = panel::lengthSpin(shapePage, QStringLiteral("centreX"));
    m_cy = panel::lengthSpin(shapePage, QStringLiteral("centreY"));
    m_fromX = panel::lengthSpin(shapePage, QStringLiteral("fromX"));
    m_fromY = panel::lengthSpin(shapePage, QStringLiteral("fromY"));
    m_toX = panel::lengthSpin(shapePage, QStringLiteral("toX"));
    m_toY = panel::lengthSpin(shapePage, QStringLiteral("toY"));
    m_radius = panel::lengthSpin(shapePage, QStringLiteral("radius"));
    m_width = panel::lengthSpin(shapePage, QStringLiteral("width"));
    m_height = panel::lengthSpin(shapePage, QStringLiteral("height"));
    m_sides = new QSpinBox(shapePage);
    m_sides->setObjectName(QStringLiteral("sides"));
    m_sides->setRange(3, 360);
    m_start = panel::angleSpin(shapePage, QStringLiteral("startAngle"));
    m_sweep = panel::angleSpin(shapePage, QStringLiteral("sweep"));
    m_rotation = panel::angleSpin(shapePage, QStringLiteral("rotation"));
    m_ccw = new QCheckBox(tr("Counter-clockwise"), shapePage);
    m_ccw->setObjectName(QStringLiteral("ccw"));
    m_phi0 = panel::angleSpin(shapePage, QStringLiteral("phiStart"));
    m_phi1 = panel::angleSpin(shapePage, QStringLiteral("phiEnd"));
    m_interpolate = new QCheckBox(tr("φ changes along the shape"), shapePage);
    m_interpolate->setObjectName(QStringLiteral("interpolatePhi"));
    m_shapeForm->addRow(tr("Centre X"), m_cx);
    m_shapeForm->addRow(tr("Centre Y"), m_cy);
    m_shapeForm->addRow(tr("From X"), m_fromX);
    m_shapeForm->addRow(tr("From Y"), m_fromY);
    m_shapeForm->addRow(tr("To X"), m_toX);
    m_shapeForm->addRow(tr("To Y"), m_toY);
    m_shapeForm->addRow(tr("Radius"), m_radius);
    m_shapeForm->addRow(tr("Width"), m_width);
    m_shapeForm->addRow(tr("Height"), m_height);
    m_shapeForm->addRow(tr("Sides"), m_sides);
    m_shapeForm->addRow(tr("Start angle"), m_start);
    m_shapeForm->addRow(tr("Sweep"), m_sweep);
    m_shapeForm->addRow(tr("Rotation"), m_rotation);
    m_shapeForm->addRow(QString(), m_ccw);
    m_shapeForm->addRow(tr("φ at the start"), m_phi0);
    m_shapeForm->addRow(QString(), m_interpolate);
    m_shapeForm->addRow(tr("φ at the end"), m_phi1);
    m_start->setToolTip(tr("Direction of the first point from the centre, from +x, counter-clockwise"));
    m_sweep->setToolTip(tr("Angle the arc turns through: positive counter-clockwise, negative clockwise"));
    auto* create = new QPushButton(tr("Create"), shapePage);
    create->setObjectName(QStringLiteral("createShape"));
    m_shapeForm->addRow(create);

    connect(m_shapeKind, &QComboBox::currentIndexChanged, this, &PathPanel::showShapeRows);
    connect(m_interpolate, &QCheckBox::toggled, m_phi1, &QWidget::setEnabled);
    connect(create, &QPushButton::clicked, this, &PathPanel::createShape);
    return shapePage;
}

// A table of x, y, φ with its row buttons.
QWidget* PathPanel::buildWaypointPage() {
    auto* waypointPage = new QWidget(m_pages);
    auto* waypointLayout = new QVBoxLayout(waypointPage);
    waypointLayout->setContentsMargins(0, 0, 0, 0);
    m_table = new QTableWidget(0, 3, waypointPage);
    m_table->setObjectName(QStringLiteral("waypoints"));
    m_table->setHorizontalHeaderLabels({tr("X"), tr("Y"), tr("φ (°)")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setMinimumHeight(150);
    waypointLayout->addWidget(m_table);
    auto* rowButtons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add row"), waypointPage);
    add->setObjectName(QStringLiteral("addWaypoint"));
    auto* remove = new QPushButton(tr("Remove row"), waypointPage);
    remove->setObjectName(QStringLiteral("removeWaypoint"));
    auto* use = new QPushButton(tr("Use waypoints"), waypointPage);
    use->setObjectName(QStringLiteral("useWaypoints"));
    rowButtons->addWidget(add);
    rowButtons->addWidget(remove);
    rowButtons->addStretch();
    rowButtons->addWidget(use);
    waypointLayout->addLayout(rowButtons);

    connect(add, &QPushButton::clicked, this, &PathPanel::addWaypoint);
    connect(remove, &QPushButton::clicked, this, &PathPanel::removeWaypoint);
    connect(use, &QPushButton::clicked, this, &PathPanel::useWaypoints);
    return waypointPage;
}

// An imported file: its pen convention and its placement on the robot's plane.
QWidget* PathPanel::buildFilePage() {
    auto* filePage = new QWidget(m_pages);
    auto* fileLayout = new QVBoxLayout(filePage);
    fileLayout->setContentsMargins(0, 0, 0, 0);
    auto* import = new QPushButton(tr("Import file…"), filePage);
    import->setObjectName(QStringLiteral("importFile"));
    import->setToolTip(tr("G-code (.gcode, .nc, .ngc), waypoints (.csv), path JSON (.json) or an SVG drawing (.svg)"));
    m_fileLabel = new QLabel(filePage);
    m_fileLabel->setObjectName(QStringLiteral("fileName"));
    m_fileLabel->setWordWrap(true);
    fileLayout->addWidget(import);
    fileLayout->addWidget(m_fileLabel);
    auto* penForm = new QFormLayout;
    penForm->setContentsMargins(0, 0, 0, 0);
    m_pen = new QComboBox(filePage);
    m_pen->setObjectName(QStringLiteral("penConvention"));
    m_pen->addItem(tr("From the file's words (M3/M5, M300 servo, laser S, Z)"));
    m_pen->addItem(tr("Z (Z ≤ 0 down)"));
    m_pen->setToolTip(tr("How the G-code file moves the pen: chosen from the file's own words, or always "
                         "a Z word (Z ≤ 0 down, Z > 0 up); the file is read again when this changes"));
    penForm->addRow(tr("Pen"), m_pen);
    fileLayout->addLayout(penForm);
    // The placement: typed here, or dragged, turned and scaled by its frame in the robot view.
    auto* placeForm = new QFormLayout;
    placeForm->setContentsMargins(0, 0, 0, 0);
    const auto field = [filePage](const QString& name, int decimals) {
        auto* f = new GeometryField(filePage);
        f->setObjectName(name);
        f->setDecimals(decimals);
        return f;
    };
    m_placeX = field(QStringLiteral("placeX"), 2);
    m_placeY = field(QStringLiteral("placeY"), 2);
    m_placeRotation = field(QStringLiteral("placeRotation"), 2);
    m_placeRotation->setRange(-3600.0, 3600.0);
    m_placeRotation->setSuffix(QStringLiteral("°"));
    m_placeScale = field(QStringLiteral("placeScale"), 5);
    m_placeScale->setRange(1e-5, 1e6);
    m_placeScale->setSingleStep(0.05);
    m_placeX->setToolTip(tr("Where the file's origin goes on the robot's plane"));
    m_placeY->setToolTip(m_placeX->toolTip());
    m_placeRotation->setToolTip(tr("The drawing's rotation about its origin, counter-clockwise"));
    m_placeScale->setToolTip(tr("The drawing's scale about its origin (above 0; it never mirrors)"));
    placeForm->addRow(tr("Origin X"), m_placeX);
    placeForm->addRow(tr("Origin Y"), m_placeY);
    placeForm->addRow(tr("Rotation"), m_placeRotation);
    placeForm->addRow(tr("Scale"), m_placeScale);
    fileLayout->addLayout(placeForm);
    m_fit = new QPushButton(tr("Fit to the workspace"), filePage);
    m_fit->setObjectName(QStringLiteral("fitDrawing"));
    m_fit->setToolTip(tr("Places the drawing at the largest scale, and the position and rotation, at which the whole "
                         "drawing passes the check"));
    m_placementLabel = new QLabel(filePage);
    m_placementLabel->setObjectName(QStringLiteral("placement"));
    m_placementLabel->setWordWrap(true);
    fileLayout->addWidget(m_fit);
    fileLayout->addWidget(m_placementLabel);
    fileLayout->addStretch();
    connect(import, &QPushButton::clicked, this, [this] { importFile(); });
    connect(m_pen, &QComboBox::activated, this, [this](int index) { m_path->setPenFromZ(index == 1); });
    connect(m_fit, &QPushButton::clicked, this, [this] { static_cast<void>(fitDrawing()); });
    for (GeometryField* f : {m_placeX, m_placeY, m_placeRotation, m_placeScale}) {
        // valueChanged comes only when the text is accepted (or the arrows step it).
        connect(f, &QDoubleSpinBox::valueChanged, this, &PathPanel::applyPlacement);
        connect(f, &GeometryField::refused, this, [this, f](const QString& text) {
            panel::showMessage(m_message, tr("%1 is out of range for this field (%2 to %3).")
                                              .arg(text, f->textFromValue(f->minimum()), f->textFromValue(f->maximum())));
        });
    }
    connect(m_path, &PathModel::placementMoved, this, &PathPanel::showPlacement);
    return filePage;
}

QGroupBox* PathPanel::buildOptionsBox() {
    auto* options = new QGroupBox(tr("Mode and timing"), this);
    auto* optionForm = new QFormLayout(options);
    m_mode = new QComboBox(options);
    m_mode->setObjectName(QStringLiteral("pathMode"));
    m_mode->addItem(tr("Robot's present mode"));
    for (int i = 0; i < 8; ++i) m_mode->addItem(QString::fromStdString(WorkingMode::fromIndex(i).toString()));
    m_mode->setToolTip(tr("The working mode the whole path is followed in"));
    optionForm->addRow(tr("Working mode"), m_mode);
    m_timing = new QComboBox(options);
    m_timing->setObjectName(QStringLiteral("pathTiming"));
    m_timing->addItems({tr("Time-optimal"), tr("Constant feed")});
    m_timing->setToolTip(tr("Time-optimal: as fast as the crank limits allow (and the feed, if given). "
                            "Constant feed: every segment at its feed."));
    optionForm->addRow(tr("Timing"), m_timing);
    m_feed = new QDoubleSpinBox(options);
    m_feed->setObjectName(QStringLiteral("feed"));
    m_feed->setRange(0.0, 1e9);
    m_feed->setDecimals(1);
    m_feed->setKeyboardTracking(false);
    m_feed->setSpecialValueText(tr("none"));
    m_feed->setToolTip(tr("Path speed in robot units per minute (0: none); G-code F words also count"));
    optionForm->addRow(tr("Feed"), m_feed);
    m_speed = rateSpin(options, QStringLiteral("maxSpeed"), QStringLiteral(" °/s"));
    m_speed->setToolTip(tr("Crank speed limit of every motor"));
    m_accel = rateSpin(options, QStringLiteral("maxAccel"), QStringLiteral(" °/s²"));
    m_accel->setToolTip(tr("Crank acceleration limit of every motor"));
    optionForm->addRow(tr("Crank speed"), m_speed);
    optionForm->addRow(tr("Crank acceleration"), m_accel);

    for (QComboBox* box : {m_mode, m_timing}) connect(box, &QComboBox::activated, this, &PathPanel::applyOptions);
    for (QDoubleSpinBox* spin : {m_feed, m_speed, m_accel}) {
        connect(spin, &QDoubleSpinBox::valueChanged, this, &PathPanel::applyOptions);
    }
    return options;
}

QGroupBox* PathPanel::buildResultsBox() {
    auto* results = new QGroupBox(tr("Trajectory"), this);
    auto* resultForm = new QFormLayout(results);
    m_length = panel::valueLabel(results, QStringLiteral("pathLength"));
    m_duration = panel::valueLabel(results, QStringLiteral("pathDuration"));
    m_samples = panel::valueLabel(results, QStringLiteral("pathSamples"));
    resultForm->addRow(tr("Length"), m_length);
    resultForm->addRow(tr("Duration"), m_duration);
    resultForm->addRow(tr("Samples"), m_samples);
    m_status = new QLabel(results);
    m_status->setObjectName(QStringLiteral("pathStatus"));
    m_status->setWordWrap(true);
    resultForm->addRow(m_status);
    m_export = new QPushButton(tr("Export CSV…"), results);
    m_export->setObjectName(QStringLiteral("exportCsv"));
    m_export->setToolTip(tr("One row per sample: t, s, x, y, φ, θ1…θ6, their rates and accelerations, "
                            "both closenesses"));
    resultForm->addRow(m_export);
    m_exportVideo = new QPushButton(tr("Export video…"), results);
    m_exportVideo->setObjectName(QStringLiteral("exportVideo"));
    m_exportVideo->setToolTip(tr("The animation as MP4 (or AVI), at a chosen size and frame rate"));
    resultForm->addRow(m_exportVideo);
    // A refusal is shown in the panel by the export itself.
    connect(m_export, &QPushButton::clicked, this, [this] { (void)exportCsv(); });
    connect(m_exportVideo, &QPushButton::clicked, this, [this] { (void)exportVideo(); });
    return results;
}

// The panel follows the path model and the robot.
void PathPanel::wireModel() {
    connect(m_path, &PathModel::changed, this, &PathPanel::refresh);
    connect(m_path, &PathModel::waypointMoved, this, &PathPanel::showMovedWaypoint);
    connect(m_path->robotModel(), &RobotModel::robotChanged, this, &PathPanel::configureForRobot);
}

void PathPanel::configureForRobot() {
    const Robot& robot = m_path->robotModel()->robot();
    const QString units = panel::unitsName(robot);
    for (QDoubleSpinBox* spin : {m_cx, m_cy, m_fromX, m_fromY, m_toX, m_toY, m_radius, m_width, m_height}) {
        panel::configureLength(spin, robot.size(), units);
    }
    for (QDoubleSpinBox* spin : {m_placeX, m_placeY}) panel::configureLength(spin, robot.size(), units);
    for (QDoubleSpinBox* spin : {m_radius, m_width, m_height}) spin->setMinimum(0.0);
    // The defaults: a shape around the thesis's home pose, scaled to this robot.
    const PathShape s = PathShape{}.scaled(robot.size() / Robot::thesis().size());
    const Pose home = RobotModel::homePose(robot);
    panel::setQuietly(m_cx, s.centre.x());
    panel::setQuietly(m_cy, s.centre.y());
    panel::setQuietly(m_fromX, s.from.x());
    panel::setQuietly(m_fromY, s.from.y());
    panel::setQuietly(m_toX, s.to.x());
    panel::setQuietly(m_toY, s.to.y());
    panel::setQuietly(m_radius, s.radius);
    panel::setQuietly(m_width, s.width);
    panel::setQuietly(m_height, s.height);
    m_sides->setValue(s.sides);
    panel::setQuietly(m_start, radToDeg(s.start));
    panel::setQuietly(m_sweep, radToDeg(s.sweep));
    panel::setQuietly(m_rotation, radToDeg(s.rotation));
    panel::setQuietly(m_phi0, radToDeg(home.phi));
    panel::setQuietly(m_phi1, radToDeg(home.phi));
    m_table->setHorizontalHeaderLabels({tr("X (%1)").arg(units), tr("Y (%1)").arg(units), tr("φ (°)")});
}

void PathPanel::showShapeRows() {
    using K = PathShape::Kind;
    const auto kind = static_cast<K>(m_shapeKind->currentIndex());
    const auto show = [this](QWidget* field, bool on) { m_shapeForm->setRowVisible(field, on); };
    const bool centred = kind != K::Line;
    show(m_cx, centred);
    show(m_cy, centred);
    for (QWidget* w : {m_fromX, m_fromY, m_toX, m_toY}) show(w, kind == K::Line);
    show(m_radius, kind == K::Arc || kind == K::Circle || kind == K::Polygon);
    show(m_width, kind == K::Rectangle);
    show(m_height, kind == K::Rectangle);
    show(m_sides, kind == K::Polygon);
    show(m_start, kind == K::Arc || kind == K::Circle);
    show(m_sweep, kind == K::Arc);
    show(m_rotation, kind == K::Rectangle || kind == K::Polygon);
    show(m_ccw, kind == K::Circle);
}

PathShape PathPanel::shapeFromInputs() const {
    PathShape s;
    s.kind = static_cast<PathShape::Kind>(m_shapeKind->currentIndex());
    s.centre = Vec2(m_cx->value(), m_cy->value());
    s.from = Vec2(m_fromX->value(), m_fromY->value());
    s.to = Vec2(m_toX->value(), m_toY->value());
    s.radius = m_radius->value();
    s.width = m_width->value();
    s.height = m_height->value();
    s.sides = m_sides->value();
    s.start = degToRad(m_start->value());
    s.sweep = degToRad(m_sweep->value());
    s.rotation = degToRad(m_rotation->value());
    s.ccw = m_ccw->isChecked();
    s.phi0 = degToRad(m_phi0->value());
    s.phi1 = m_interpolate->isChecked() ? degToRad(m_phi1->value()) : s.phi0;
    return s;
}

void PathPanel::createShape() {
    applyOptions();
    m_path->setShape(shapeFromInputs());
}

void PathPanel::addWaypoint() {
    // A new row continues from the last one (or starts at the tool point's present pose).
    const int row = m_table->rowCount();
    Pose p = m_path->robotModel()->toolPose();
    QString phi = QString::number(wrap360(radToDeg(p.phi)), 'f', 2);
    if (row > 0) {
        bool okX = false, okY = false, okPhi = false;
        p.x = cell(m_table, row - 1, 0, &okX) + m_path->robotModel()->robot().size() / 20.0;
        p.y = cell(m_table, row - 1, 1, &okY);
        const double previousPhi = cell(m_table, row - 1, 2, &okPhi);
        if (okPhi) phi = QString::number(previousPhi, 'f', 2);
    }
    m_table->insertRow(row);
    m_table->setItem(row, 0, new QTableWidgetItem(QString::number(p.x, 'f', 2)));
    m_table->setItem(row, 1, new QTableWidgetItem(QString::number(p.y, 'f', 2)));
    m_table->setItem(row, 2, new QTableWidgetItem(phi));
    m_table->setCurrentCell(row, 0);
}

void PathPanel::removeWaypoint() {
    const int row = m_table->currentRow() >= 0 ? m_table->currentRow() : m_table->rowCount() - 1;
    if (row >= 0) m_table->removeRow(row);
}

void PathPanel::useWaypoints() {
    std::vector<Pose> points;
    for (int r = 0; r < m_table->rowCount(); ++r) {
        bool ok[3] = {false, false, false};
        const Pose p{cell(m_table, r, 0, &ok[0]), cell(m_table, r, 1, &ok[1]), degToRad(cell(m_table, r, 2, &ok[2]))};
        for (int c = 0; c < 3; ++c) {
            if (!ok[c]) {
                panel::showMessage(m_message, tr("Waypoint row %1, column %2: not a number.").arg(r + 1).arg(c + 1));
                return;
            }
        }
        points.push_back(p);
    }
    applyOptions();
    m_path->setWaypoints(points);
}

void PathPanel::showMovedWaypoint(int index) {
    const std::vector<Pose>& points = m_path->waypoints();
    const auto text = [](double v) { return QString::number(v, 'f', 2); };
    const auto set = [this](int row, int column, const QString& value) {
        if (QTableWidgetItem* item = m_table->item(row, column)) item->setText(value);
        else m_table->setItem(row, column, new QTableWidgetItem(value));
    };
    if (m_table->rowCount() != static_cast<int>(points.size())) {
        // The table no longer lists the path's waypoints: it lists them again.
        m_table->setRowCount(static_cast<int>(points.size()));
        for (int r = 0; r < m_table->rowCount(); ++r) {
            const Pose& p = points[static_cast<std::size_t>(r)];
            set(r, 0, text(p.x));
            set(r, 1, text(p.y));
            set(r, 2, text(wrap360(radToDeg(p.phi))));
        }
        return;
    }
    if (index < 0 || index >= m_table->rowCount()) return;
    set(index, 0, text(points[static_cast<std::size_t>(index)].x));
    set(index, 1, text(points[static_cast<std::size_t>(index)].y));
}

void PathPanel::importFile(const QString& file) {
    QString chosen = file;
    if (chosen.isEmpty()) {
        chosen = QFileDialog::getOpenFileName(this, tr("Import path"), QString(),
                                              tr("Path files (*.gcode *.nc *.ngc *.csv *.json *.svg);;All files (*)"));
    }
    if (chosen.isEmpty()) return;
    m_fileLabel->setText(QFileInfo(chosen).fileName());
    m_fileLabel->setToolTip(chosen);
    {
        const QSignalBlocker block(m_source);
        m_source->setCurrentIndex(FilePage);
        m_pages->setCurrentIndex(FilePage);
    }
    applyOptions();
    m_fitted.reset();
    // A new drawing starts as its file says; Fit or a drag places it.
    m_path->setFile(chosen, Placement{});
}

std::optional<QString> PathPanel::exportCsv(const QString& file) {
    if (!m_path->hasTrajectory()) {
        const QString why = tr("There is no trajectory to export.");
        panel::showMessage(m_message, why);
        return why;
    }
    QString chosen = file;
    if (chosen.isEmpty()) {
        chosen = QFileDialog::getSaveFileName(this, tr("Export samples"), QStringLiteral("path.csv"),
                                              tr("CSV files (*.csv)"));
        if (chosen.isEmpty()) return tr("No file was chosen.");
    }
    if (std::optional<QString> error = writeSamplesCsv(chosen, m_path->samples())) {
        panel::showMessage(m_message, *error);
        return error;
    }
    panel::showMessage(m_message, QString());
    emit exported(chosen, static_cast<int>(m_path->samples().size()));
    return std::nullopt;
}

VideoExportJob* PathPanel::videoJob() const { return m_videoJob.data(); }

std::optional<QString> PathPanel::exportVideo(const QString& file) {
    std::optional<QString> why = m_videoJob ? std::optional<QString>(tr("A video is being written already."))
                                            : VideoExport::refusal(*m_path);
    QString chosen = file;
    if (!why && chosen.isEmpty()) {
        VideoExportDialog dialog(m_videoOptions, QStringLiteral("path.mp4"), m_path->duration(), this);
        if (dialog.exec() != QDialog::Accepted) return tr("No file was chosen.");
        m_videoOptions = dialog.options();
        chosen = dialog.file();
    }
    if (!why) {
        auto* job = new VideoExportJob(m_path, m_videoOptions, chosen, window());
        connect(job, &VideoExportJob::finished, this, [this, job](VideoOutcome outcome, const QString& written, const QString& message) {
            panel::showMessage(m_message, outcome == VideoOutcome::Written ? QString() : message);
            if (outcome == VideoOutcome::Written) emit videoExported(written, job->frameCount());
            job->deleteLater();
        });
        why = job->start();
        if (why) delete job;
        else m_videoJob = job;
    }
    panel::showMessage(m_message, why.value_or(QString()));
    return why;
}

std::optional<QString> PathPanel::fitDrawing() {
    // The fit takes a few tenths of a second on a long drawing (bench_path_edit): say so.
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    const std::optional<QString> why = m_path->fitPlacement();
    QGuiApplication::restoreOverrideCursor();
    if (why) {
        panel::showMessage(m_message, *why);
        return why;
    }
    const Placement& p = m_path->layout().placement;
    m_fitted = p;
    m_fitText = tr("Fitted: scale %1, origin at %2, %3, rotation %4°")
                    .arg(p.scale, 0, 'g', 5)
                    .arg(p.x, 0, 'f', 2)
                    .arg(p.y, 0, 'f', 2)
                    .arg(radToDeg(p.rotation), 0, 'f', 1);
    showPlacement();
    return std::nullopt;
}

void PathPanel::applyPlacement() {
    // Only what the fields say; the view may have moved the drawing since they were set.
    const Placement p{m_placeX->value(), m_placeY->value(), degToRad(m_placeRotation->value()), m_placeScale->value()};
    const Placement& now = m_path->layout().placement;
    const auto shown = [](const GeometryField* f, double v) { return f->textFromValue(v) == f->textFromValue(f->value()); };
    // A field that shows the present value rounded keeps the exact value.
    const Placement exact{shown(m_placeX, now.x) ? now.x : p.x, shown(m_placeY, now.y) ? now.y : p.y,
                          shown(m_placeRotation, radToDeg(now.rotation)) ? now.rotation : p.rotation,
                          shown(m_placeScale, now.scale) ? now.scale : p.scale};
    if (exact.x == now.x && exact.y == now.y && exact.rotation == now.rotation && exact.scale == now.scale) return;
    m_path->setPlacement(exact);
}

void PathPanel::showPlacement() {
    const bool file = m_path->sourceKind() == PathSourceKind::File;
    for (GeometryField* f : {m_placeX, m_placeY, m_placeRotation, m_placeScale}) f->setEnabled(file);
    m_fit->setEnabled(file && m_path->drawingBox().has_value());
    // A drag shows where the drawing is now; the layout asked for is what a field edits.
    const Placement& p = m_path->editPending() ? m_path->placement() : m_path->layout().placement;
    const auto set = [](GeometryField* f, double v) {
        if (f->hasFocus() && f->typing()) return;  // the user's typing is not overwritten
        panel::setQuietly(f, v);
    };
    set(m_placeX, p.x);
    set(m_placeY, p.y);
    set(m_placeRotation, radToDeg(p.rotation));
    set(m_placeScale, p.scale);
    // The fit's words stay while the placement is the fit's (an undo may bring it back).
    const Placement& asked = m_path->layout().placement;
    const bool fitted = m_fitted && m_fitted->x == asked.x && m_fitted->y == asked.y &&
                        m_fitted->rotation == asked.rotation && m_fitted->scale == asked.scale;
    QStringList lines;
    if (fitted && !m_path->editPending()) lines << m_fitText;
    if (!m_path->warnings().isEmpty()) lines << tr("Ignored: %1").arg(m_path->warnings().join(QStringLiteral("; ")));
    m_placementLabel->setText(lines.join(QLatin1Char('\n')));
}

void PathPanel::applyOptions() {
    // Each setter recomputes; only what differs is set, so a click costs one recomputation.
    const std::optional<WorkingMode> mode =
        m_mode->currentIndex() > 0 ? std::optional<WorkingMode>(WorkingMode::fromIndex(m_mode->currentIndex() - 1))
                                   : std::nullopt;
    if (mode != m_path->chosenMode()) m_path->setMode(mode);
    const auto timing = m_timing->currentIndex() == 1 ? PathTimingKind::Feed : PathTimingKind::Optimal;
    if (timing != m_path->timing()) m_path->setTiming(timing);
    const std::optional<double> feed = m_feed->value() > 0.0 ? std::optional<double>(m_feed->value()) : std::nullopt;
    if (feed != m_path->feed()) m_path->setFeed(feed);
    CrankRateLimits limits;
    for (int i = 0; i < 3; ++i) {
        limits.speed[i] = degToRad(m_speed->value());
        limits.accel[i] = degToRad(m_accel->value());
    }
    if (limits.speed != m_path->rateLimits().speed || limits.accel != m_path->rateLimits().accel) {
        m_path->setRateLimits(limits);
    }
}

void PathPanel::refresh() {
    {
        const QSignalBlocker a(m_mode), b(m_timing), c(m_feed), d(m_speed), e(m_accel);
        m_mode->setCurrentIndex(m_path->chosenMode() ? m_path->chosenMode()->index() + 1 : 0);
        m_mode->setItemText(0, tr("Robot's present mode (%1)")
                                   .arg(QString::fromStdString(m_path->robotModel()->workingMode().toString())));
        m_timing->setCurrentIndex(m_path->timing() == PathTimingKind::Feed ? 1 : 0);
        m_feed->setValue(m_path->feed().value_or(0.0));
        m_speed->setValue(radToDeg(m_path->rateLimits().speed[0]));
        m_accel->setValue(radToDeg(m_path->rateLimits().accel[0]));
    }
    {
        const QSignalBlocker block(m_pen);
        m_pen->setCurrentIndex(m_path->penFromZ() ? 1 : 0);
    }
    showPlacement();
    if (m_path->sourceKind() == PathSourceKind::File && m_fileLabel->toolTip() != m_path->file()) {
        // A file path set elsewhere (a session, undo): its page and name shown, once, so that
        // a recomputation does not take the user away from another page.
        const QSignalBlocker block(m_source);
        m_source->setCurrentIndex(FilePage);
        m_pages->setCurrentIndex(FilePage);
        m_fileLabel->setText(QFileInfo(m_path->file()).fileName());
        m_fileLabel->setToolTip(m_path->file());
    }
    const QString units = panel::unitsName(m_path->robotModel()->robot());
    const std::optional<Path>& path = m_path->path();
    m_length->setText(path ? panel::lengthText(path->length(), units) : QStringLiteral("—"));
    m_duration->setText(m_path->hasTrajectory() ? tr("%1 s").arg(QString::number(m_path->duration(), 'f', 3))
                                                : QStringLiteral("—"));
    m_samples->setText(m_path->hasTrajectory()
                           ? tr("%1 at %2 Hz").arg(m_path->samples().size()).arg(m_path->usedRate(), 0, 'g', 6)
                           : QStringLiteral("—"));
    m_export->setEnabled(m_path->hasTrajectory());
    m_exportVideo->setEnabled(!VideoExport::refusal(*m_path));
    QString status;
    QString style;
    switch (m_path->state()) {
    case PathState::Empty: status = tr("No path yet: create a shape, enter waypoints or import a file."); break;
    case PathState::Invalid: break;
    case PathState::Fails:
        status = m_path->failureText();
        style = QStringLiteral("color: #b91c1c; font-weight: bold;");
        break;
    case PathState::Ok:
        status = tr("The robot can follow this path in working mode %1.")
                     .arg(QString::fromStdString(path->mode().toString()));
        style = QStringLiteral("color: #15803d; font-weight: bold;");
        break;
    }
    m_status->setText(status);
    m_status->setStyleSheet(style);
    m_status->setVisible(!status.isEmpty());
    panel::showMessage(m_message, m_path->error());
}

}  // namespace rrr
