// The German translation is embedded in the application and complete for the command texts the
// undo history shows, the crash recovery question, the Animation menu and the path-trace dock's
// GPU option.
#include <QCoreApplication>
#include <QTest>
#include <QTranslator>

class TranslationTest : public QObject
{
    Q_OBJECT
private slots:
    void germanIsEmbeddedAndLoads()
    {
        QTranslator translator;
        QVERIFY2(translator.load(QLocale(QLocale::German), QStringLiteral("lucent"), QStringLiteral("_"),
                                 QStringLiteral(":/i18n")),
                 "lucent_de.qm is not embedded under :/i18n");
        QCoreApplication::installTranslator(&translator);
        QCOMPARE(QCoreApplication::translate("Commands", "Delete \"%1\""), QString::fromUtf8("„%1“ löschen"));
        QCOMPARE(QCoreApplication::translate("Commands", "%1 (copy)"), QStringLiteral("%1 (Kopie)"));
        // The crash recovery question a German user sees at start.
        QCOMPARE(QCoreApplication::translate("lucent::MainWindow", "Restore Unsaved Changes"),
                 QString::fromUtf8("Ungespeicherte Änderungen wiederherstellen"));
        // The Animation menu.
        QCOMPARE(QCoreApplication::translate("lucent::AnimationControls", "No animation"),
                 QStringLiteral("Keine Animation"));
        // The path-trace dock's GPU option.
        QCOMPARE(QCoreApplication::translate("lucent::PathTraceDock", "Sort rays"), QStringLiteral("Strahlen sortieren"));
        QCoreApplication::removeTranslator(&translator);
        QCOMPARE(QCoreApplication::translate("Commands", "%1 (copy)"), QStringLiteral("%1 (copy)"));
    }
};

QTEST_GUILESS_MAIN(TranslationTest)
#include "TranslationTest.moc"
