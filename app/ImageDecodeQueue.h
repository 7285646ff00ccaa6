#pragma once
// Decodes a document's images on worker threads after the scene is open, so the user can work at
// once: each texture appears in the viewport as it finishes (Document::setImagePixels), with
// progress. A new scene (Document::sceneReset) cancels what was queued for the old one; results
// that arrive for a replaced scene are dropped.

#include <QObject>
#include <QThreadPool>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace lucent {

class Document;
struct ImagePixels;

class ImageDecodeQueue : public QObject
{
    Q_OBJECT
public:
    explicit ImageDecodeQueue(Document* document, QObject* parent = nullptr);
    ~ImageDecodeQueue() override;

    /// Images of the current scene not decoded yet (queued or running).
    int remaining() const { return m_total - m_done; }
    int total() const { return m_total; }
    /// Waits for the current batch (tests, and shutdown).
    void waitForDone();

signals:
    /// done of total images of the current scene decoded (or failed); total 0: nothing to do.
    void progress(int done, int total);
    /// An image could not be decoded: the scene stays open without that texture.
    void warning(const QString& text);

private:
    using DerivedPixels = std::vector<std::pair<int, std::shared_ptr<const ImagePixels>>>;
    void start();
    /// Called on a worker: hands one image's result (and the images derived from it) to the
    /// main thread, which applies it unless the scene was replaced meanwhile.
    void deliver(unsigned generation, int index, std::shared_ptr<const std::vector<std::uint8_t>> encoded,
                 std::shared_ptr<const ImagePixels> pixels, std::string error, DerivedPixels derived);

    Document* m_document;
    QThreadPool m_pool;       // our own, so every task ends before this object does
    unsigned m_generation = 0; // bumped per scene; main thread only
    int m_total = 0, m_done = 0;
};

} // namespace lucent
