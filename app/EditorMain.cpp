#include "EditorMain.h"

#include "MainWindow.h"
#include "SurfaceFormat.h"

#include <QApplication>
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
    if (!fileToOpen.isEmpty()) {
        // Open once the event loop runs, so the window is on screen behind the progress dialog
        // (and behind the error, should the file be bad: the default scene then stays open).
        QTimer::singleShot(0, &window, [&window, fileToOpen] { window.openFile(fileToOpen); });
    }
    return app.exec();
}

} // namespace lucent
