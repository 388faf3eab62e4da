// rrr-studio: the desktop program. Parses the command line, builds the model (and the
// machine session), then either renders a screenshot headless or opens the main window.

#include "main_window.h"
#include "studio_args.h"

#include "image_export.h"
#include "robot_model.h"

#include "io/robot_file.h"

#ifdef RRR_HAVE_JOG_PANEL
#include "drive/machine_session.h"
#include "jog_panel.h"
#endif

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QSettings>
#include <QTranslator>

#include <cstdio>
#include <memory>

namespace {

using rrr::studio::StudioArgs;

void printError(const QString& text) { std::fprintf(stderr, "rrr-studio: %s\n", qPrintable(text)); }

class Translations {
public:
    void install(const QString& language) {
        QCoreApplication::removeTranslator(&m_app);
        QCoreApplication::removeTranslator(&m_qt);
        if (language == QLatin1String("en")) return;
        if (m_app.load(QStringLiteral(":/i18n/rrr_studio_%1.qm").arg(language))) QCoreApplication::installTranslator(&m_app);
        // Qt's own dialogs (file chooser, message box buttons) in the same language.
        if (m_qt.load(QStringLiteral("qtbase_%1").arg(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            QCoreApplication::installTranslator(&m_qt);
        }
    }

private:
    QTranslator m_app;
    QTranslator m_qt;
};

QString systemLanguage() {
    return QLocale::system().language() == QLocale::Spanish ? QStringLiteral("es") : QStringLiteral("en");
}

}  // namespace

int main(int argc, char** argv) {
    // A screenshot never needs a display: fall back to the offscreen platform by itself.
    bool headless = false;
    for (int i = 1; i < argc; ++i) {
        if (QByteArray(argv[i]).startsWith("--screenshot")) headless = true;
    }
    if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("RRR Studio"));
    QApplication::setApplicationName(QStringLiteral("rrr-studio"));
    QApplication::setApplicationVersion(QStringLiteral("0.1.0"));

    QString error;
    const std::optional<StudioArgs> parsed = rrr::studio::parseStudioArgs(app.arguments().mid(1), error);
    QSettings settings;
    Translations translations;
    QString language = parsed && parsed->language ? *parsed->language
                                                  : settings.value(QStringLiteral("language"), systemLanguage()).toString();
    if (language != QLatin1String("es")) language = QStringLiteral("en");
    translations.install(language);
    if (!parsed) {
        printError(error);
        std::fputs(qPrintable(rrr::studio::studioUsage()), stderr);
        return 2;
    }
    const StudioArgs& args = *parsed;
    if (args.help) {
        std::fputs(qPrintable(rrr::studio::studioUsage()), stdout);
        return 0;
    }

    rrr::RobotModel model;
    // The command line wins; otherwise the window comes back as it was left.
    const bool restore = !headless && !args.robot && !args.pose && !args.cranks;
    QString source = args.robot.value_or(
        restore ? settings.value(QStringLiteral("robot/source"), QStringLiteral("thesis")).toString()
                : QStringLiteral("thesis"));
    try {
        if (!model.setRobot(rrr::resolveRobot(source.toStdString()))) {
            printError(model.issue() ? model.issue()->text : QString());
            return 3;
        }
    } catch (const std::exception& e) {
        if (args.robot) {
            printError(QCoreApplication::translate("main", "cannot use the robot “%1”: %2")
                           .arg(source, QString::fromUtf8(e.what())));
            return 2;
        }
        // A robot file remembered from last time may have moved: start with the thesis robot.
        source = QStringLiteral("thesis");
        model.setRobot(rrr::presetRobot("thesis"));
    }

    if (args.mode && !model.setWorkingMode(*args.mode)) {
        printError(model.issue()->text);
        return 3;
    }
    if (args.pose && !model.setPose(*args.pose)) {
        printError(model.issue()->text);
        return 3;
    }
    if (args.cranks && !model.setCranks(*args.cranks)) {
        printError(model.issue()->text);
        return 3;
    }
    if (restore && settings.contains(QStringLiteral("pose/x"))) {
        if (const auto mode = rrr::WorkingMode::parse(settings.value(QStringLiteral("pose/mode")).toString().toStdString())) {
            model.setWorkingMode(*mode);
        }
        const rrr::Pose last{settings.value(QStringLiteral("pose/x")).toDouble(),
                             settings.value(QStringLiteral("pose/y")).toDouble(),
                             rrr::degToRad(settings.value(QStringLiteral("pose/phiDeg")).toDouble())};
        // A pose that no longer closes (edited robot file) just leaves the home pose.
        model.setPose(last);
    }

    if (args.screenshot) {
        rrr::ExportOptions options;
        options.size = args.size;
        if (const auto failure = rrr::ImageExport::write(*args.screenshot, model, options)) {
            printError(*failure);
            return 1;
        }
        return 0;
    }

    rrr::studio::MainWindow::PanelFactory machinePanel;
#ifdef RRR_HAVE_JOG_PANEL
    rrr::drive::MachineSession session;
    machinePanel = [&model, &session](QWidget* parent) -> QWidget* { return new rrr::JogPanel(&model, &session, parent); };
#endif

    // The window is rebuilt when the language changes, so that every tr() runs again.
    QPointer<rrr::studio::MainWindow> window;
    std::function<void(const QString&)> open = [&](const QString& lang) {
        if (window) {
            source = settings.value(QStringLiteral("robot/source"), source).toString();
            window->deleteLater();
        }
        translations.install(lang);
        settings.setValue(QStringLiteral("language"), lang);
        window = new rrr::studio::MainWindow(&model, lang, machinePanel);
        window->setAttribute(Qt::WA_DeleteOnClose);
        window->setRobotSource(source);
        window->restoreLayout();
        QObject::connect(window, &rrr::studio::MainWindow::languageRequested, window, [&open](const QString& l) { open(l); });
        window->show();
    };
    open(language);
    return app.exec();
}
