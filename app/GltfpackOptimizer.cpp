#include "GltfpackOptimizer.h"

#include "document/Scene.h"

#include <QDir>
#include <QFile>
#include <QEventLoop>
#include <QFileInfo>
#include <QProcess>
#include <QProgressDialog>
#include <QStandardPaths>
#include <QTimer>

#include <algorithm>

namespace lucent {

QString GltfpackOptimizer::program()
{
    // Searched once: the menu asks on every file change, and PATH does not change under us.
    static const QString exe = QStandardPaths::findExecutable(QStringLiteral("gltfpack"));
    return exe;
}

bool GltfpackOptimizer::worthOffering(const QString& path, const Scene& scene)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("gltf") && suffix != QLatin1String("glb"))
        return false;
    if (path.endsWith(QLatin1String(".packed.glb"))) // ours already (unquantized, so no extension says so)
        return false;
    const auto& used = scene.extensionsUsed;
    for (const char* packed : {"KHR_mesh_quantization", "EXT_meshopt_compression", "KHR_draco_mesh_compression"})
        if (std::find(used.begin(), used.end(), packed) != used.end())
            return false;
    return !scene.meshes.empty() && !program().isEmpty();
}

QString GltfpackOptimizer::outputPath(const QString& path)
{
    const QFileInfo info(path);
    return info.absoluteDir().filePath(info.completeBaseName() + QStringLiteral(".packed.glb"));
}

QString GltfpackOptimizer::run(QWidget* parent, const QString& path, QString* error)
{
    const QString exe = program();
    if (exe.isEmpty()) {
        *error = tr("gltfpack is not installed (Debian package \"gltfpack\").");
        return {};
    }
    const QString out = outputPath(path);
    QProcess process;
    process.setProcessChannelMode(QProcess::MergedChannels);
    // -noq: no quantization (the editor keeps float attributes); -kn -km -ke: keep named nodes,
    // materials and extras, which the outliner and inspector show.
    process.start(exe, {QStringLiteral("-i"), path, QStringLiteral("-o"), out, QStringLiteral("-noq"),
                        QStringLiteral("-kn"), QStringLiteral("-km"), QStringLiteral("-ke")});
    if (!process.waitForStarted(10000)) {
        *error = tr("gltfpack did not start: %1").arg(process.errorString());
        return {};
    }
    bool cancelled = false;
    if (parent) {
        QProgressDialog progress(tr("Optimizing \"%1\" with gltfpack...").arg(QFileInfo(path).fileName()),
                                 tr("Cancel"), 0, 0, parent);
        progress.setWindowModality(Qt::WindowModal);
        progress.setMinimumDuration(300);
        QEventLoop loop;
        QObject::connect(&process, &QProcess::finished, &loop, &QEventLoop::quit);
        QObject::connect(&progress, &QProgressDialog::canceled, &loop, [&] {
            cancelled = true;
            process.kill();
            loop.quit();
        });
        if (process.state() != QProcess::NotRunning)
            loop.exec();
    }
    process.waitForFinished(-1);
    const QString log = QString::fromLocal8Bit(process.readAll()).trimmed();
    if (cancelled) {
        QFile::remove(out);
        *error = tr("Optimizing was cancelled.");
        return {};
    }
    if (process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0 || !QFileInfo::exists(out)) {
        *error = tr("gltfpack failed: %1").arg(log.isEmpty() ? tr("exit code %1").arg(process.exitCode()) : log);
        return {};
    }
    return out;
}

} // namespace lucent
