#include "SceneImages.h"

#include "ImageDecoder.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <thread>

namespace lucent {

std::vector<int> SceneImages::pending(const Scene& scene)
{
    std::vector<int> out;
    for (std::size_t i = 0; i < scene.images.size(); ++i)
        if (scene.images[i].encoded && !scene.images[i].pixels)
            out.push_back(int(i));
    return out;
}

std::shared_ptr<const ImagePixels> SceneImages::decode(const Image& image, std::string* error)
{
    if (!image.encoded) {
        *error = "the image has no data";
        return nullptr;
    }
    // The uri's extension is only a hint for formats without a signature (TGA).
    return decodeImage(image.encoded->data(), image.encoded->size(), error,
                       std::filesystem::path(image.uri).extension().string());
}

std::string SceneImages::failureWarning(const Scene& scene, int index, const std::string& error)
{
    const Image& img = scene.images[std::size_t(index)];
    const std::string name = !img.uri.empty() ? img.uri : img.name;
    return "image " + std::to_string(index) + (name.empty() ? "" : " (" + name + ")") + " cannot be decoded: " + error;
}

void SceneImages::decodeAll(Scene& scene, std::vector<std::string>* warnings, unsigned threads)
{
    const std::vector<int> todo = pending(scene);
    if (todo.empty())
        return;
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    threads = std::min<unsigned>(threads, unsigned(todo.size()));
    std::vector<std::shared_ptr<const ImagePixels>> results(todo.size());
    std::vector<std::string> errors(todo.size());
    // Largest first, so one big texture does not start last and leave the other threads idle.
    std::vector<std::size_t> order(todo.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return scene.images[std::size_t(todo[a])].encoded->size() > scene.images[std::size_t(todo[b])].encoded->size();
    });
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
            const std::size_t i = order[k];
            results[i] = decode(scene.images[std::size_t(todo[i])], &errors[i]);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
    for (std::size_t i = 0; i < todo.size(); ++i) {
        if (results[i])
            scene.images[std::size_t(todo[i])].pixels = std::move(results[i]);
        else if (warnings)
            warnings->push_back(failureWarning(scene, todo[i], errors[i]));
    }
}

std::size_t SceneImages::decodedBytes(const Scene& scene)
{
    std::size_t bytes = 0;
    for (const Image& img : scene.images)
        if (img.pixels)
            bytes += img.pixels->rgba.size();
    return bytes;
}

} // namespace lucent
