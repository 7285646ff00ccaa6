#pragma once
// Optimizes a glTF file with gltfpack (Debian's `gltfpack`, found on PATH), as IDKEngine offers on
// load: vertex cache, overdraw and fetch order, merged buffers. Lucent runs it keeping what the
// editor shows (named nodes, materials, extras) and without quantization, so the result edits
// like the original. It writes "NAME.packed.glb" beside the file; the original is untouched.
// Runs as a separate process with a cancellable progress dialog.

#include <QCoreApplication>
#include <QString>

class QWidget;

namespace lucent {

struct Scene;

class GltfpackOptimizer
{
    Q_DECLARE_TR_FUNCTIONS(GltfpackOptimizer)
public:
    /// The gltfpack executable, or empty when it is not installed.
    static QString program();
    /// Worth offering: a glTF file gltfpack has not packed already (no quantization or meshopt).
    static bool worthOffering(const QString& path, const Scene& scene);
    /// Where the optimized copy of `path` goes.
    static QString outputPath(const QString& path);
    /// Runs gltfpack on `path`; returns the output file, or empty with *error set (cancelled
    /// included). `parent` gets the progress dialog; null runs without one (tests).
    static QString run(QWidget* parent, const QString& path, QString* error);
};

} // namespace lucent
