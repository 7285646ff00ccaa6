#pragma once
// Imports a glTF file on a worker thread while the UI stays responsive, with a busy progress
// dialog (shown only if the load takes a moment) that can cancel. Cancelling abandons the
// result; the worker finishes in the global thread pool, which the application waits for on
// exit.

#include "io/SceneImporter.h"

#include <QCoreApplication>
#include <QString>

#include <optional>

class QWidget;

namespace lucent {

class SceneLoadTask
{
    Q_DECLARE_TR_FUNCTIONS(SceneLoadTask)
public:
    /// Returns the import result, or nullopt when the user cancelled.
    static std::optional<ImportResult> run(QWidget* parent, const QString& path);
};

} // namespace lucent
