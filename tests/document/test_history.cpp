// Undo and redo of every kind of document edit, merged gestures, and the recording switch.
// QtGui only: the history library must not need widgets.

#include "document_history.h"
#include "named_poses.h"

#include "io/robot_file.h"

#include <QFocusEvent>
#include <QGuiApplication>
#include <QMouseEvent>
#include <QTest>

#if defined(QT_WIDGETS_LIB)
#error "rrr::history must not depend on QtWidgets"
#endif

using namespace rrr;

namespace {

bool samePose(const Pose& a, const Pose& b) { return a.x == b.x && a.y == b.y && a.phi == b.phi; }

// A working mode other than the present one that reaches the present pose.
WorkingMode otherMode(const RobotModel& m) {
    for (int i = 0; i < 8; ++i)
        if (m.reachableModes()[i] && i != m.workingMode().index()) return WorkingMode::fromIndex(i);
    qFatal("no other working mode reaches the pose");
}

}  // namespace

class TestHistory : public QObject {
    Q_OBJECT

private:
    RobotModel* m_model = nullptr;
    PathModel* m_path = nullptr;
    DocumentHistory* m_history = nullptr;

    // Undo then redo the top step: the document is `before` after undo and `after` after redo.
    void roundTrip(const DocumentState& before, const DocumentState& after, DocumentEdit kind) {
        QCOMPARE(m_history->stack()->count(), 1);
        const auto* cmd = dynamic_cast<const DocumentCommand*>(m_history->stack()->command(0));
        QVERIFY(cmd);
        QCOMPARE(cmd->kind(), kind);
        QCOMPARE(cmd->text(), DocumentHistory::label(kind));
        m_history->stack()->undo();
        DocumentState now = captureState(*m_model, m_path);
        QVERIFY(sameRobot(now.robot, before.robot));
        QVERIFY(now.source == before.source);
        QVERIFY(samePose(now.config.pose, before.config.pose));
        QCOMPARE(now.config.angles.crank, before.config.angles.crank);
        QVERIFY(samePath(*now.path, *before.path));
        m_history->stack()->redo();
        now = captureState(*m_model, m_path);
        QVERIFY(sameRobot(now.robot, after.robot));
        QVERIFY(samePose(now.config.pose, after.config.pose));
        QCOMPARE(now.config.angles.crank, after.config.angles.crank);
        QVERIFY(samePath(*now.path, *after.path));
        // Undo and redo themselves are not recorded.
        QCOMPARE(m_history->stack()->count(), 1);
    }

private slots:
    void init() {
        m_model = new RobotModel;
        m_path = new PathModel(m_model);
        m_history = new DocumentHistory(m_model, m_path);
    }
    void cleanup() {
        delete m_history;
        delete m_path;
        delete m_model;
    }

    void poseEdit() {
        const DocumentState before = captureState(*m_model, m_path);
        QVERIFY(m_model->setPose(Pose{20, 990, degToRad(148)}));
        roundTrip(before, captureState(*m_model, m_path), DocumentEdit::Pose);
    }

    void workingModeEdit() {
        const DocumentState before = captureState(*m_model, m_path);
        const WorkingMode other = otherMode(*m_model);
        QVERIFY(m_model->setWorkingMode(other));
        roundTrip(before, captureState(*m_model, m_path), DocumentEdit::WorkingMode);
        QCOMPARE(m_model->workingMode(), other);
        m_history->stack()->undo();
        QCOMPARE(m_model->workingMode().toString(), std::string("+++"));
    }

    void crankEdit() {
        const DocumentState before = captureState(*m_model, m_path);
        QVERIFY(m_model->setCranks(Cranks{{degToRad(10), degToRad(116), degToRad(234)}}));
        roundTrip(before, captureState(*m_model, m_path), DocumentEdit::Cranks);
    }

    void assemblyChoice() {
        QVERIFY(m_model->assemblyModes().size() >= 2);
        const DocumentState before = captureState(*m_model, m_path);
        const int other = m_model->assemblyIndex() == 0 ? 1 : 0;
        QVERIFY(m_model->selectAssemblyMode(other));
        roundTrip(before, captureState(*m_model, m_path), DocumentEdit::Assembly);
        QCOMPARE(m_model->assemblyIndex(), other);
        m_history->stack()->undo();
        QVERIFY(m_model->assemblyIndex() != other);
    }

    void geometryEdit() {
        const DocumentState before = captureState(*m_model, m_path);
        const Robot& r = m_model->robot();
        const Robot longer("thesis", r.units(), {r.base(0), r.base(1), r.base(2)}, {810, 800, 800},
                           {800, 800, 800}, {r.platform(0), r.platform(1), r.platform(2)});
        QVERIFY(m_model->editRobot(longer, RobotSource{RobotSource::Kind::File, QString()}));
        // A geometry edit keeps the pose where the new robot reaches it.
        QVERIFY(samePose(m_model->pose(), before.config.pose));
        roundTrip(before, captureState(*m_model, m_path), DocumentEdit::Geometry);
        QCOMPARE(m_model->robot().crank(0), 810.0);
        m_history->stack()->undo();
        QCOMPARE(m_model->robot().crank(0), 800.0);
        QVERIFY(m_model->source() == RobotSource::preset(QStringLiteral("thesis")));
    }

    void pathEdit() {
        const DocumentState before = captureState(*m_model, m_path);
        PathShape shape;
        shape.radius = 120;
        m_path->setShape(shape);
        roundTrip(before, captureState(*m_model, m_path), DocumentEdit::Path);
        QCOMPARE(m_path->sourceKind(), PathSourceKind::Shape);
        m_history->stack()->undo();
        QCOMPARE(m_path->sourceKind(), PathSourceKind::None);
        m_history->stack()->redo();
        QCOMPARE(m_path->shape().radius, 120.0);
    }

    void focusGivenToSomethingOtherThanAFieldKeepsTheGesture() {
        const Pose start = m_model->pose();
        QVERIFY(m_model->setPose(Pose{start.x + 1, start.y, start.phi}));
        // A chart's graphics scene (a QObject, not a widget) takes focus as its plot is rebuilt.
        QObject scene;
        scene.installEventFilter(m_history);
        QFocusEvent focusIn(QEvent::FocusIn);
        QCoreApplication::sendEvent(&scene, &focusIn);
        QVERIFY(m_model->setPose(Pose{start.x + 2, start.y, start.phi}));
        QCOMPARE(m_history->stack()->count(), 1);
        // A click ends it.
        QMouseEvent press(QEvent::MouseButtonPress, QPointF(1, 1), QPointF(1, 1), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(&scene, &press);
        QVERIFY(m_model->setPose(Pose{start.x + 3, start.y, start.phi}));
        QCOMPARE(m_history->stack()->count(), 2);
    }

    void aDragIsOneStep() {
        const Pose start = m_model->pose();
        for (int i = 1; i <= 10; ++i) QVERIFY(m_model->setPose(Pose{start.x + i, start.y, start.phi}));
        QCOMPARE(m_history->stack()->count(), 1);
        m_history->endGesture();
        QVERIFY(m_model->setPose(Pose{start.x + 20, start.y, start.phi}));
        QCOMPARE(m_history->stack()->count(), 2);
        m_history->stack()->undo();
        QCOMPARE(m_model->pose().x, start.x + 10);
        m_history->stack()->undo();
        QVERIFY(samePose(m_model->pose(), start));
        // A change of another kind is a step of its own even within a gesture.
        m_history->stack()->redo();
        QVERIFY(m_model->setWorkingMode(otherMode(*m_model)));
        QCOMPARE(m_history->stack()->count(), 2);
        QCOMPARE(m_history->stack()->index(), 2);
    }

    void aCrankDragIsOneStep() {
        const Cranks start = m_model->cranks();
        for (int i = 1; i <= 5; ++i) QVERIFY(m_model->dragCrank(0, start.theta[0] + degToRad(i)));
        QCOMPARE(m_history->stack()->count(), 1);
        m_history->stack()->undo();
        QCOMPARE(m_model->cranks().theta, start.theta);
    }

    void refusalsAndTraceAreNoSteps() {
        QVERIFY(!m_model->setPose(Pose{0, 1e6, 0}));
        m_model->clearTrace();
        QCOMPARE(m_history->stack()->count(), 0);
    }

    void playbackIsNotRecorded() {
        m_history->setRecording(false);
        QVERIFY(m_model->setPose(Pose{10, 1000, degToRad(150)}));
        QCOMPARE(m_history->stack()->count(), 0);
        m_history->setRecording(true);
        QVERIFY(m_model->setPose(Pose{15, 1000, degToRad(150)}));
        m_history->stack()->undo();
        // Back to where playback left the robot, not to where it was before.
        QCOMPARE(m_model->pose().x, 10.0);
    }

    void goingToANamedPoseIsAPoseStep() {
        NamedPoseList poses;
        const WorkingMode other = otherMode(*m_model);
        QVERIFY(m_model->setWorkingMode(other));
        QVERIFY(!poses.store(QStringLiteral("elbow"), *m_model));
        m_history->clear();
        QVERIFY(m_model->setWorkingMode(*WorkingMode::parse("+++")));
        m_history->endGesture();
        QVERIFY(!poses.goTo(0, *m_model));
        QCOMPARE(m_model->workingMode(), other);
        QCOMPARE(m_history->stack()->count(), 2);
        QCOMPARE(m_history->stack()->text(1), DocumentHistory::label(DocumentEdit::Pose));
        m_history->stack()->undo();
        QCOMPARE(m_model->workingMode().toString(), std::string("+++"));
    }
};

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    TestHistory t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_history.moc"
