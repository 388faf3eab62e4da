#include "geometry_panel.h"

#include "panel_util.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace rrr {

namespace {

// Lengths and coordinates the fields take: wide, so that the robot's own checks (not the spin
// box) say what is wrong with a value.
constexpr double kFieldLimit = 1e9;

QDoubleSpinBox* numberSpin(QWidget* parent, const QString& name) {
    auto* spin = new QDoubleSpinBox(parent);
    spin->setObjectName(name);
    spin->setRange(-kFieldLimit, kFieldLimit);
    spin->setDecimals(4);
    spin->setKeyboardTracking(true);  // checked as it is typed
    spin->setAccelerated(true);
    spin->setMinimumWidth(spin->fontMetrics().horizontalAdvance(QStringLiteral("-00000.0000")) + 24);
    return spin;
}

const char* const kStyleBad = "QDoubleSpinBox, QLineEdit, QGroupBox { background: #fde2e2; }";

}  // namespace

std::array<Vec2, 3> GeometryPanel::equilateralPlatform(double side, bool atVertex) {
    const double h = side * std::sqrt(3.0) / 2.0;
    if (atVertex) return {Vec2(0.0, 0.0), Vec2(h, -side / 2.0), Vec2(h, side / 2.0)};
    const double r = side / std::sqrt(3.0);  // circumradius
    return {Vec2(-r, 0.0), Vec2(r / 2.0, -side / 2.0), Vec2(r / 2.0, side / 2.0)};
}

GeometryPanel::GeometryPanel(RobotModel* model, QWidget* parent) : QWidget(parent), m_model(model) {
    setObjectName(QStringLiteral("geometryPanel"));
    auto* column = new QVBoxLayout(this);

    auto* identity = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("geometryName"));
    m_units = new QLineEdit(this);
    m_units->setObjectName(QStringLiteral("geometryUnits"));
    identity->addRow(tr("Name"), m_name);
    identity->addRow(tr("Units"), m_units);
    column->addLayout(identity);

    auto* chains = new QGroupBox(tr("Chains"), this);
    auto* grid = new QGridLayout(chains);
    grid->addWidget(new QLabel(tr("A x"), chains), 0, 1);
    grid->addWidget(new QLabel(tr("A y"), chains), 0, 2);
    grid->addWidget(new QLabel(tr("Crank"), chains), 0, 3);
    grid->addWidget(new QLabel(tr("Link"), chains), 0, 4);
    for (int i = 0; i < 3; ++i) {
        grid->addWidget(new QLabel(tr("Chain %1").arg(i + 1), chains), i + 1, 0);
        for (int a = 0; a < 2; ++a) {
            m_base[i][a] = numberSpin(chains, QStringLiteral("base%1%2").arg(i).arg(a ? 'y' : 'x'));
            grid->addWidget(m_base[i][a], i + 1, 1 + a);
        }
        m_crank[i] = numberSpin(chains, QStringLiteral("crank%1").arg(i));
        m_link[i] = numberSpin(chains, QStringLiteral("link%1").arg(i));
        grid->addWidget(m_crank[i], i + 1, 3);
        grid->addWidget(m_link[i], i + 1, 4);
    }
    column->addWidget(chains);

    auto* platform = new QGroupBox(tr("Platform joints (platform frame, from P)"), this);
    auto* pgrid = new QGridLayout(platform);
    pgrid->addWidget(new QLabel(tr("b x"), platform), 0, 1);
    pgrid->addWidget(new QLabel(tr("b y"), platform), 0, 2);
    for (int i = 0; i < 3; ++i) {
        pgrid->addWidget(new QLabel(tr("b%1").arg(i + 1), platform), i + 1, 0);
        for (int a = 0; a < 2; ++a) {
            m_platform[i][a] = numberSpin(platform, QStringLiteral("platform%1%2").arg(i).arg(a ? 'y' : 'x'));
            pgrid->addWidget(m_platform[i][a], i + 1, 1 + a);
        }
    }
    auto* helper = new QHBoxLayout;
    m_equilateral = new QPushButton(tr("Equilateral"), platform);
    m_equilateral->setObjectName(QStringLiteral("equilateral"));
    m_equilateral->setToolTip(tr("Replace the platform with an equilateral triangle of this side"));
    m_side = numberSpin(platform, QStringLiteral("equilateralSide"));
    m_side->setKeyboardTracking(false);
    m_side->setMinimum(0.0);
    m_pointAt = new QComboBox(platform);
    m_pointAt->setObjectName(QStringLiteral("equilateralPointAt"));
    m_pointAt->addItem(tr("P at the centroid"));
    m_pointAt->addItem(tr("P at b1"));
    helper->addWidget(m_equilateral);
    helper->addWidget(new QLabel(tr("side"), platform));
    helper->addWidget(m_side, 1);
    helper->addWidget(m_pointAt);
    pgrid->addLayout(helper, 4, 0, 1, 3);
    column->addWidget(platform);

    m_dragBase = new QCheckBox(tr("Drag base joints in the view"), this);
    m_dragBase->setObjectName(QStringLiteral("dragBase"));
    column->addWidget(m_dragBase);
    m_message = panel::messageLabel(this, QStringLiteral("geometryMessage"));
    column->addWidget(m_message);
    m_useAtHome = new QPushButton(tr("Use it at its home pose"), this);
    m_useAtHome->setObjectName(QStringLiteral("geometryUseAtHome"));
    m_useAtHome->hide();
    column->addWidget(m_useAtHome, 0, Qt::AlignLeft);
    column->addStretch(1);

    const auto edited = [this] {
        if (m_loading) return;
        for (int i = 0; i < 3; ++i) {
            // Only the fields whose shown value differs from the exact one were typed in.
            for (int a = 0; a < 2; ++a) {
                if (m_base[i][a]->value() != m_base[i][a]->valueFromText(m_base[i][a]->textFromValue(m_values.base[i][a])))
                    m_values.base[i][a] = m_base[i][a]->value();
                if (m_platform[i][a]->value() !=
                    m_platform[i][a]->valueFromText(m_platform[i][a]->textFromValue(m_values.platform[i][a])))
                    m_values.platform[i][a] = m_platform[i][a]->value();
            }
            if (m_crank[i]->value() != m_crank[i]->valueFromText(m_crank[i]->textFromValue(m_values.crank[i])))
                m_values.crank[i] = m_crank[i]->value();
            if (m_link[i]->value() != m_link[i]->valueFromText(m_link[i]->textFromValue(m_values.link[i])))
                m_values.link[i] = m_link[i]->value();
        }
        applyTyped();
    };
    for (int i = 0; i < 3; ++i) {
        for (QDoubleSpinBox* s : {m_base[i][0], m_base[i][1], m_crank[i], m_link[i], m_platform[i][0], m_platform[i][1]})
            connect(s, &QDoubleSpinBox::valueChanged, this, edited);
    }
    connect(m_name, &QLineEdit::textEdited, this, &GeometryPanel::applyTyped);
    connect(m_units, &QLineEdit::textEdited, this, &GeometryPanel::applyTyped);
    connect(m_equilateral, &QPushButton::clicked, this, &GeometryPanel::applyEquilateral);
    connect(m_dragBase, &QCheckBox::toggled, this, &GeometryPanel::dragBaseToggled);
    connect(m_useAtHome, &QPushButton::clicked, this, [this] {
        if (!m_pending) return;
        if (!m_model->setRobot(*m_pending, RobotSource{RobotSource::Kind::File, QString()})) {
            panel::showMessage(m_message, m_model->issue() ? m_model->issue()->text : QString());
        }
    });
    connect(m_model, &RobotModel::robotChanged, this, &GeometryPanel::loadFromModel);
    loadFromModel();
}

void GeometryPanel::loadFromModel() {
    const Robot& r = m_model->robot();
    m_loading = true;
    m_name->setText(QString::fromStdString(r.name()));
    m_units->setText(QString::fromStdString(r.units()));
    for (int i = 0; i < 3; ++i) {
        m_values.base[i] = r.base(i);
        m_values.platform[i] = r.platform(i);
        m_values.crank[i] = r.crank(i);
        m_values.link[i] = r.link(i);
        for (int a = 0; a < 2; ++a) {
            panel::setQuietly(m_base[i][a], r.base(i)[a]);
            panel::setQuietly(m_platform[i][a], r.platform(i)[a]);
        }
        panel::setQuietly(m_crank[i], r.crank(i));
        panel::setQuietly(m_link[i], r.link(i));
    }
    if (m_side->value() <= 0.0) panel::setQuietly(m_side, (r.platform(1) - r.platform(0)).norm());
    m_loading = false;
    markField({});
    m_pending.reset();
    m_useAtHome->hide();
    panel::showMessage(m_message, QString());
}

void GeometryPanel::applyTyped() { apply(m_values); }

void GeometryPanel::applyEquilateral() {
    Values v = m_values;
    v.platform = equilateralPlatform(m_side->value(), m_pointAt->currentIndex() == 1);
    apply(v);
}

void GeometryPanel::apply(const Values& v) {
    if (m_loading) return;
    std::optional<Robot> robot;
    m_pending.reset();
    m_useAtHome->hide();
    try {
        // The robot's constructor is the check robot files go through: the same messages.
        robot.emplace(m_name->text().toStdString(), m_units->text().toStdString(), v.base, v.crank, v.link, v.platform);
        // The tool points are not edited here: they stay where they are on the platform.
        robot->setTools(m_model->robot().tools());
    } catch (const RobotError& e) {
        markField(e.field());
        panel::showMessage(m_message, robotErrorText(e));
        return;
    }
    markField({});
    // An edited robot comes from no preset and no file until it is saved.
    if (!m_model->editRobot(*robot, RobotSource{RobotSource::Kind::File, QString()})) {
        panel::showMessage(m_message, m_model->issue() ? m_model->issue()->text : tr("The robot cannot be assembled."));
        m_pending = robot;
        m_useAtHome->show();
        return;
    }
    panel::showMessage(m_message, QString());
}

QDoubleSpinBox* GeometryPanel::spinFor(const std::string& field) const {
    // "crank[1]", "base[2]", "platform": the widget to mark (the first of a pair or a group).
    const auto index = [&](const char* key) -> int {
        const std::string prefix = std::string(key) + "[";
        if (field.rfind(prefix, 0) != 0 || field.size() < prefix.size() + 2) return -1;
        const int i = field[prefix.size()] - '0';
        return i >= 0 && i < 3 ? i : -1;
    };
    if (int i = index("crank"); i >= 0) return m_crank[i];
    if (int i = index("link"); i >= 0) return m_link[i];
    if (int i = index("base"); i >= 0) return m_base[i][0];
    if (int i = index("platform"); i >= 0) return m_platform[i][0];
    return nullptr;
}

void GeometryPanel::markField(const std::string& field) {
    QWidget* bad = spinFor(field);
    if (!bad && field == "platform") bad = m_platform[0][0]->parentWidget();
    if (!bad && field == "base") bad = m_base[0][0]->parentWidget();
    if (!bad && field == "name") bad = m_name;
    if (!bad && field == "units") bad = m_units;
    if (m_marked == bad) return;
    if (m_marked) m_marked->setStyleSheet(QString());
    m_marked = bad;
    if (bad) bad->setStyleSheet(QLatin1String(kStyleBad));
}

}  // namespace rrr
