#include "ImageDecodeQueue.h"

#include "document/Document.h"
#include "io/SceneImages.h"

#include <QCoreApplication>
#include <QMetaObject>

#include <algorithm>
#include <memory>

namespace lucent {

ImageDecodeQueue::ImageDecodeQueue(Document* document, QObject* parent) : QObject(parent), m_document(document)
{
    // One thread fewer than the cores, so the viewport keeps one while textures decode.
    m_pool.setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1));
    connect(document, &Document::sceneReset, this, &ImageDecodeQueue::start);
    start();
}

ImageDecodeQueue::~ImageDecodeQueue()
{
    m_pool.clear();
    m_pool.waitForDone();
}

void ImageDecodeQueue::waitForDone()
{
    m_pool.waitForDone();
    QCoreApplication::sendPostedEvents(this); // deliver the results the tasks posted
}

void ImageDecodeQueue::start()
{
    m_pool.clear(); // tasks for the previous scene that have not started
    const unsigned generation = ++m_generation;
    const Scene& scene = m_document->scene();
    std::vector<int> todo = SceneImages::pending(scene);
    // Small images first: many textures appear quickly, the big ones follow.
    std::sort(todo.begin(), todo.end(), [&](int a, int b) {
        return scene.images[std::size_t(a)].encoded->size() < scene.images[std::size_t(b)].encoded->size();
    });
    m_total = int(todo.size());
    m_done = 0;
    emit progress(0, m_total);
    for (int index : todo) {
        // The task holds its own copy of the image (shared bytes), never the document.
        Image image = scene.images[std::size_t(index)];
        m_pool.start([this, generation, index, image] {
            std::string error;
            auto pixels = SceneImages::decode(image, &error);
            // Queued to the main thread; the pool is ours, so `this` outlives the task.
            QMetaObject::invokeMethod(
                this, [this, generation, index, image, pixels, error] {
                    if (generation != m_generation)
                        return;
                    ++m_done;
                    if (pixels)
                        m_document->setImagePixels(index, image.encoded, pixels);
                    else
                        emit warning(QString::fromStdString(SceneImages::failureWarning(m_document->scene(), index, error)));
                    emit progress(m_done, m_total);
                },
                Qt::QueuedConnection);
        });
    }
}

} // namespace lucent
