#include "SceneImages.h"

#include "ImageDecoder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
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

std::vector<int> SceneImages::pendingDerived(const Scene& scene)
{
    std::vector<int> out;
    for (std::size_t i = 0; i < scene.images.size(); ++i)
        if (scene.images[i].derived && !scene.images[i].pixels)
            out.push_back(int(i));
    return out;
}

std::shared_ptr<const ImagePixels> SceneImages::derive(const ImageDerivation& how, const ImagePixels* source)
{
    auto out = std::make_shared<ImagePixels>();
    const bool have = source && source->width > 0 && source->height > 0 &&
                      source->rgba.size() == std::size_t(source->width) * std::size_t(source->height) * 4;
    out->width = have ? source->width : 1;
    out->height = have ? source->height : 1;
    const std::size_t count = std::size_t(out->width) * std::size_t(out->height);
    out->rgba.resize(count * 4);
    const float factor = std::clamp(how.glossinessFactor, 0.0f, 1.0f);
    for (std::size_t p = 0; p < count; ++p) {
        const float glossiness = factor * (have ? float(source->rgba[p * 4 + 3]) / 255.0f : 1.0f);
        std::uint8_t* o = &out->rgba[p * 4];
        o[0] = 0;
        o[1] = std::uint8_t(std::lround((1.0f - glossiness) * 255.0f));
        o[2] = 0;
        o[3] = 255;
    }
    return out;
}

void SceneImages::deriveAll(Scene& scene)
{
    for (int index : pendingDerived(scene)) {
        Image& img = scene.images[std::size_t(index)];
        const int src = img.derived->source;
        const ImagePixels* source = src >= 0 && src < int(scene.images.size()) && src != index
                                        ? scene.images[std::size_t(src)].pixels.get()
                                        : nullptr;
        img.pixels = derive(*img.derived, source);
    }
}

void SceneImages::decodeAll(Scene& scene, std::vector<std::string>* warnings, unsigned threads)
{
    const std::vector<int> todo = pending(scene);
    if (todo.empty()) {
        deriveAll(scene);
        return;
    }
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
    deriveAll(scene);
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
