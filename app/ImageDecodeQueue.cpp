#include "ImageDecodeQueue.h"

#include "document/Document.h"
#include "io/SceneImages.h"

#include <QCoreApplication>
#include <QMetaObject>

#include <algorithm>
#include <map>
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
    // Derived images (spec-gloss roughness) are computed by their source's task, from the pixels
    // it just decoded; those whose source is already decoded (or has no bytes) get a task of their own.
    std::map<int, std::vector<std::pair<int, ImageDerivation>>> derivedBySource;
    std::vector<std::pair<int, ImageDerivation>> derivedAlone;
    for (int index : SceneImages::pendingDerived(scene)) {
        const ImageDerivation how = *scene.images[std::size_t(index)].derived;
        if (std::find(todo.begin(), todo.end(), how.source) != todo.end())
            derivedBySource[how.source].emplace_back(index, how);
        else
            derivedAlone.emplace_back(index, how);
    }
    m_total = int(todo.size() + derivedAlone.size());
    m_done = 0;
    emit progress(0, m_total);
    for (int index : todo) {
        // The task holds its own copy of the image (shared bytes), never the document.
        Image image = scene.images[std::size_t(index)];
        auto derived = derivedBySource[index];
        m_pool.start([this, generation, index, image, derived] {
            std::string error;
            auto pixels = SceneImages::decode(image, &error);
            DerivedPixels derivedPixels;
            for (const auto& [target, how] : derived)
                derivedPixels.emplace_back(target, SceneImages::derive(how, pixels.get()));
            deliver(generation, index, image.encoded, pixels, error, derivedPixels);
        });
    }
    for (const auto& [index, how] : derivedAlone) {
        const bool valid = how.source >= 0 && how.source < int(scene.images.size());
        std::shared_ptr<const ImagePixels> source = valid ? scene.images[std::size_t(how.source)].pixels : nullptr;
        m_pool.start([this, generation, index = index, how = how, source] {
            deliver(generation, index, nullptr, SceneImages::derive(how, source.get()), {}, {});
        });
    }
}

void ImageDecodeQueue::deliver(unsigned generation, int index, std::shared_ptr<const std::vector<std::uint8_t>> encoded,
                               std::shared_ptr<const ImagePixels> pixels, std::string error, DerivedPixels derived)
{
    // Queued to the main thread; the pool is ours, so `this` outlives the task.
    QMetaObject::invokeMethod(
        this,
        [this, generation, index, encoded, pixels, error, derived] {
            if (generation != m_generation)
                return;
            ++m_done;
            if (pixels)
                m_document->setImagePixels(index, encoded, pixels);
            else
                emit warning(QString::fromStdString(SceneImages::failureWarning(m_document->scene(), index, error)));
            for (const auto& [target, targetPixels] : derived)
                m_document->setImagePixels(target, nullptr, targetPixels);
            emit progress(m_done, m_total);
        },
        Qt::QueuedConnection);
}

} // namespace lucent
