#pragma once
//! The Path dock: makes a shape or a waypoint list, or imports a path file, chooses the working
//! mode, the timing and the crank limits, and shows what the path model made of them — length,
//! duration, samples and the check. Layout over PathModel; it holds no path state of its own.

#include "path_model.h"
#include "video_export.h"

#include <QPointer>
#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QStackedWidget;
class QTableWidget;

namespace rrr {

class GeometryField;
class VideoExportJob;

class PathPanel : public QWidget {
    Q_OBJECT
public:
    explicit PathPanel(PathModel* path, QWidget* parent = nullptr);

    //! Shape, waypoints or file (the pages of the source).
    QComboBox* sourceBox() const { return m_source; }
    QComboBox* shapeBox() const { return m_shapeKind; }
    QTableWidget* waypointTable() const { return m_table; }
    //! "Robot's present mode" at 0, then the 8 working modes by index + 1.
    QComboBox* modeBox() const { return m_mode; }
    //! Time-optimal at 0, constant feed at 1.
    QComboBox* timingBox() const { return m_timing; }
    QDoubleSpinBox* feedSpin() const { return m_feed; }
    //! The G-code pen convention: M3/M5 only at 0, Z too (Z ≤ 0 down) at 1.
    QComboBox* penBox() const { return m_pen; }
    //! Fits the file's drawing onto the workspace (once: the placement it finds is set).
    QPushButton* fitButton() const { return m_fit; }
    //! The drawing's placement: where the file's origin goes (x, y), its rotation [°] and
    //! scale; each gives its value on Enter, on leaving it or after a pause in typing.
    GeometryField* placementX() const { return m_placeX; }
    GeometryField* placementY() const { return m_placeY; }
    GeometryField* placementRotation() const { return m_placeRotation; }
    GeometryField* placementScale() const { return m_placeScale; }
    //! What the last fit found and how, and the reader's warnings.
    QLabel* placementLabel() const { return m_placementLabel; }
    QLabel* statusLabel() const { return m_status; }
    QLabel* messageLabel() const { return m_message; }

    //! The size, frame rate and layers of the next video (the dialog starts from them).
    const VideoOptions& videoOptions() const { return m_videoOptions; }
    void setVideoOptions(const VideoOptions& options) { m_videoOptions = options; }
    //! The video export under way, if any.
    VideoExportJob* videoJob() const;

    //! The shape the spin boxes describe.
    PathShape shapeFromInputs() const;

public slots:
    //! Sets the shape of the inputs as the path.
    void createShape();
    //! Sets the table's waypoints as the path.
    void useWaypoints();
    void addWaypoint();
    void removeWaypoint();
    //! Imports a path file (asks for one when `file` is empty).
    void importFile(const QString& file = QString());
    //! Writes the samples as CSV (asks for a file when `file` is empty); the reason when it
    //! could not, shown in the panel too.
    [[nodiscard]] std::optional<QString> exportCsv(const QString& file = QString());
    //! Writes the animation as a video in steps, with a progress dialog (asks for the file,
    //! size, frame rate and layers when `file` is empty); the reason when it did not start.
    [[nodiscard]] std::optional<QString> exportVideo(const QString& file = QString());
    //! Fits the drawing and places it there; the reason when it could not, shown in the panel.
    [[nodiscard]] std::optional<QString> fitDrawing();

signals:
    //! A CSV export wrote and read back `rows` rows.
    void exported(const QString& file, int rows);
    //! A video export wrote and read back `frames` frames.
    void videoExported(const QString& file, int frames);

private:
    // The constructor's parts, in the order it calls them.
    QGroupBox* buildSourceBox();
    QWidget* buildShapePage();
    QWidget* buildWaypointPage();
    QWidget* buildFilePage();
    QGroupBox* buildOptionsBox();
    QGroupBox* buildResultsBox();
    void wireModel();

    void refresh();
    //! The table follows a waypoint moved in the view.
    void showMovedWaypoint(int index);
    void showShapeRows();
    void applyOptions();
    void configureForRobot();
    void applyPlacement();
    void showPlacement();

    PathModel* m_path;
    QComboBox* m_source;
    QStackedWidget* m_pages;
    QComboBox* m_shapeKind;
    QFormLayout* m_shapeForm;
    QDoubleSpinBox *m_cx, *m_cy, *m_fromX, *m_fromY, *m_toX, *m_toY, *m_radius, *m_width, *m_height;
    QDoubleSpinBox *m_start, *m_sweep, *m_rotation, *m_phi0, *m_phi1;
    QSpinBox* m_sides;
    QCheckBox* m_ccw;
    QCheckBox* m_interpolate;
    QTableWidget* m_table;
    QLabel* m_fileLabel;
    QComboBox* m_pen;
    QPushButton* m_fit;        // fit a file's drawing onto the workspace
    GeometryField *m_placeX, *m_placeY, *m_placeRotation, *m_placeScale;
    QLabel* m_placementLabel;  // what the fit chose, and the reader's warnings
    QString m_fitText;         // what the last fit said, shown while the placement is m_fitted
    std::optional<Placement> m_fitted;
    QComboBox* m_mode;
    QComboBox* m_timing;
    QDoubleSpinBox* m_feed;
    QDoubleSpinBox* m_speed;
    QDoubleSpinBox* m_accel;
    QLabel* m_length;
    QLabel* m_duration;
    QLabel* m_samples;
    QLabel* m_status;
    QLabel* m_message;
    QPushButton* m_export;
    QPushButton* m_exportVideo;
    VideoOptions m_videoOptions;
    QPointer<VideoExportJob> m_videoJob;
};

}  // namespace rrr
