#pragma once
//! Print marker sheets…: the setup's markers (their sizes in robot units times the mm per
//! unit asked here: 1 for a robot in mm) or a ChArUco board, as vector PDF (A4) or PNG at a
//! DPI, at true scale. The layout is core/vision's (markerSheet, charucoSheet, writeSheet);
//! the files are written and read back (verifySheet: pages, size, every marker decoded) on a
//! worker thread.

#include "vision/camera_setup.h"
#include "vision/sheet_check.h"

#include <QDialog>
#include <QStringList>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QThread;

namespace rrr {

class CameraFeed;
class CharucoBoardFields;
class RobotModel;

//! Millimetres per robot unit for units that name a length ("mm" 1, "cm" 10, "m" 1000,
//! "in" 25.4); none for others (the thesis's "program units").
std::optional<double> millimetresPerUnit(const QString& units);

class MarkerSheetDialog : public QDialog {
    Q_OBJECT
public:
    enum class What { Markers, Board };

    MarkerSheetDialog(CameraFeed* feed, const RobotModel* model, QWidget* parent = nullptr);
    ~MarkerSheetDialog() override;

    //! Loads the setup whose markers are printed; the reason when refused (also shown).
    [[nodiscard]] std::optional<QString> openSetup(const QString& path);
    //! Writes what is chosen to the output file; the reason when it cannot start (also shown).
    //! The outcome comes with finished().
    [[nodiscard]] std::optional<QString> write();
    bool writing() const { return m_thread != nullptr; }

    //! The last files written and read back, and what the read-back found.
    const QStringList& files() const { return m_files; }
    const std::optional<vision::SheetCheck>& check() const { return m_check; }

    QComboBox* whatBox() const { return m_what; }
    QLineEdit* setupEdit() const { return m_setupEdit; }
    QLabel* setupLabel() const { return m_setupLabel; }
    QDoubleSpinBox* mmPerUnitSpin() const { return m_mmPerUnit; }
    QLabel* unitsHint() const { return m_unitsHint; }
    CharucoBoardFields* boardFields() const { return m_board; }
    QComboBox* formatBox() const { return m_format; }
    QSpinBox* dpiSpin() const { return m_dpi; }
    QLineEdit* outputEdit() const { return m_output; }
    QPushButton* writeButton() const { return m_write; }
    QLabel* messageLabel() const { return m_message; }

    //! How a write ended.
    enum class WriteEnd {
        Written,     //!< written and read back: every page, every marker decoded
        NotWritten,  //!< refused, failed, or the read-back did not find what was written
    };
    Q_ENUM(WriteEnd)

signals:
    //! A write ended, with the sentence shown.
    void finished(rrr::MarkerSheetDialog::WriteEnd end, const QString& message);

private:
    struct Outcome {
        std::vector<std::string> files;
        vision::SheetCheck check;
        std::string error;
    };

    void chooseSetup();
    void browse();
    void updateFields();
    void updateUnits();
    void fixExtension();
    void showMessage(const QString& text, bool error);
    void end();

    CameraFeed* m_feed;
    const RobotModel* m_model;
    std::optional<vision::CameraSetup> m_setup;
    QComboBox* m_what = nullptr;
    QLineEdit* m_setupEdit = nullptr;
    QPushButton* m_setupChoose = nullptr;
    QLabel* m_setupLabel = nullptr;
    QDoubleSpinBox* m_mmPerUnit = nullptr;
    QLabel* m_unitsHint = nullptr;
    CharucoBoardFields* m_board = nullptr;
    QComboBox* m_format = nullptr;
    QSpinBox* m_dpi = nullptr;
    QLineEdit* m_output = nullptr;
    QPushButton* m_write = nullptr;
    QLabel* m_message = nullptr;
    QThread* m_thread = nullptr;
    Outcome m_outcome;  // written by the thread, read after it finished
    QString m_described;
    double m_widthMm = 0, m_heightMm = 0;
    QStringList m_files;
    std::optional<vision::SheetCheck> m_check;
};

}  // namespace rrr
