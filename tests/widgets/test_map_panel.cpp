// The Maps panel over a real view, offscreen: a map computed in the background shows as a
// layer with its colour bar and contours, exports as PNG and CSV read back, and cancels.

#include "map_panel.h"
#include "robot_model.h"
#include "robot_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

using namespace rrr;

class TestMapPanel : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void singularityMapIsDrawnWithContoursAndColourBar();
    void exportsReadBack();
    void cancelStopsAndTheRobotChangeClears();

private:
    void choose(analysis::MapKind kind) { m_panel->kindBox()->setCurrentIndex(m_panel->kindBox()->findData(int(kind))); }
    bool waitDone() {
        return QTest::qWaitFor([this] { return m_panel->job().phase() != MapJob::Phase::Running; }, 20000);
    }
    RobotModel* m_model = nullptr;
    RobotView* m_view = nullptr;
    MapPanel* m_panel = nullptr;
};

void TestMapPanel::init() {
    m_model = new RobotModel;
    m_view = new RobotView(m_model);
    m_view->resize(900, 700);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view));
    m_view->fitToRobot();
    m_panel = new MapPanel(m_model, m_view);
    m_panel->show();
}

void TestMapPanel::cleanup() {
    delete m_panel;
    delete m_view;
    delete m_model;
}

void TestMapPanel::singularityMapIsDrawnWithContoursAndColourBar() {
    const QImage before = m_view->grab().toImage();
    choose(analysis::MapKind::Singularity);
    m_panel->resolutionSpin()->setValue(120);
    QTest::mouseClick(m_panel->computeButton(), Qt::LeftButton);
    QVERIFY(waitDone());
    QCOMPARE(m_panel->job().phase(), MapJob::Phase::Done);
    QCOMPARE(m_panel->progressBar()->value(), 100);
    QVERIFY2(m_panel->statusLabel()->text().contains(QStringLiteral("reachable area")), qPrintable(m_panel->statusLabel()->text()));
    const analysis::MapResult& map = *m_panel->job().result();
    QCOMPARE(map.request.phi, m_model->pose().phi);
    QCOMPARE(map.request.mode, m_model->workingMode());
    // The thesis robot at its home angle has type II curves inside the workspace.
    QVERIFY(!m_panel->layer().contours().empty());
    const QImage after = m_view->grab().toImage();
    QVERIFY(after != before);
    // A reachable cell far from the robot's drawing shows the scale's colour, blended.
    int changed = 0, contourRed = 0;
    for (int y = 0; y < after.height(); y += 3)
        for (int x = 0; x < after.width(); x += 3) {
            changed += after.pixel(x, y) != before.pixel(x, y);
            const QColor c = after.pixelColor(x, y);
            contourRed += c.red() > 200 && c.green() < 80 && c.blue() < 80;
        }
    QVERIFY2(changed > 5000, qPrintable(QString::number(changed)));
    QVERIFY(contourRed > 10);
    // Hiding the layer brings the plain view back.
    m_panel->showCheck()->setChecked(false);
    QCOMPARE(m_view->grab().toImage(), before);
}

void TestMapPanel::exportsReadBack() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(m_panel->exportPng(dir.filePath(QStringLiteral("none.png"))));  // nothing computed yet
    choose(analysis::MapKind::Dexterity);
    m_panel->resolutionSpin()->setValue(64);
    m_panel->compute();
    QVERIFY(waitDone());
    const analysis::MapResult& map = *m_panel->job().result();
    const QString png = dir.filePath(QStringLiteral("map.png")), csv = dir.filePath(QStringLiteral("map.csv"));
    QCOMPARE(m_panel->exportPng(png), std::nullopt);
    QCOMPARE(m_panel->exportCsv(csv), std::nullopt);
    const QImage image(png);
    QCOMPARE(image.width(), map.grid.cols);
    QCOMPARE(image.height(), map.grid.rows);
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readLine().trimmed(), QByteArray("x,y,dexterity"));
    int rows = 0;
    while (!f.atEnd()) rows += !f.readLine().trimmed().isEmpty();
    QCOMPARE(rows, int(map.grid.size()));
    QVERIFY(m_panel->exportCsv(QStringLiteral("/nonexistent/dir/map.csv")).has_value());
}

void TestMapPanel::cancelStopsAndTheRobotChangeClears() {
    choose(analysis::MapKind::Orientation);
    m_panel->resolutionSpin()->setValue(2048);
    m_panel->compute();
    QCOMPARE(m_panel->job().phase(), MapJob::Phase::Running);
    QVERIFY(m_panel->cancelButton()->isEnabled());
    QTest::mouseClick(m_panel->cancelButton(), Qt::LeftButton);
    QVERIFY(waitDone());
    QCOMPARE(m_panel->job().phase(), MapJob::Phase::Cancelled);
    QVERIFY(m_panel->layer().empty());
    QCOMPARE(m_panel->statusLabel()->text(), QStringLiteral("Cancelled."));
    // A finished map is dropped when the robot changes.
    m_panel->resolutionSpin()->setValue(32);
    m_panel->compute();
    QVERIFY(waitDone());
    QVERIFY(!m_panel->layer().empty());
    QVERIFY(!m_model->loadRobot(QStringLiteral("prototype")));
    QVERIFY(m_panel->layer().empty());
    QVERIFY(!m_panel->job().result());
}

QTEST_MAIN(TestMapPanel)
#include "test_map_panel.moc"
