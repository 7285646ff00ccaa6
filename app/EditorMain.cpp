#include "EditorMain.h"

#include "MainWindow.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QTimer>
#include <QTranslator>

namespace lucent {

int runEditor(int argc, char** argv, const QString& fileToOpen)
{
    // The default GL format has to be in place before the application object exists.
    setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Lucent"));
    QCoreApplication::setApplicationName(QStringLiteral("Lucent"));
    QGuiApplication::setApplicationDisplayName(QStringLiteral("Lucent"));
    QCoreApplication::setApplicationVersion(QStringLiteral(LUCENT_VERSION));

    // Our strings (compiled into the executable by qt_add_translations) and Qt's own (the
    // standard buttons of message boxes and file dialogs), both for the user's UI language.
    // A locale without a translation (English) simply finds no file.
    const QLocale locale;
    QTranslator qtTranslator;
    if (qtTranslator.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(&qtTranslator);
    QTranslator translator;
    if (translator.load(locale, QStringLiteral("lucent"), QStringLiteral("_"),
                        QStringLiteral(":/i18n")))
        app.installTranslator(&translator);

    MainWindow window;
    window.show();
    // Once the event loop runs, so the window is on screen behind the questions, the progress
    // dialog and any error (a bad file leaves the default scene open).
    QTimer::singleShot(0, &window, [&window, fileToOpen] {
        // Work a crashed session left comes first. The file asked for still opens after a
        // restore (through the unsaved-changes prompt), unless it is the restored one.
        const bool restored = window.offerRecovery();
        if (fileToOpen.isEmpty() ||
            (restored && QFileInfo(fileToOpen).absoluteFilePath() == window.document()->filePath()))
            return;
        window.openFile(fileToOpen);
    });
    return app.exec();
}

} // namespace lucent
