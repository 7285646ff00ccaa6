#pragma once
// Decoding a scene's images after its geometry is in: importers keep each image's encoded bytes,
// and either decode them all before returning (`ImageDecoding::Now`: the command line, tests) or
// leave that to the editor, which decodes on worker threads while the scene is already usable
// (`ImageDecoding::Deferred`, see app/ImageDecodeQueue).
#include "document/Scene.h"

#include <string>
#include <vector>

namespace lucent {

enum class ImageDecoding { Now, Deferred };

class SceneImages
{
public:
    /// Indices of images that have encoded bytes but no pixels yet.
    static std::vector<int> pending(const Scene& scene);
    /// Decodes one image's bytes; null with *error when they cannot be decoded.
    static std::shared_ptr<const ImagePixels> decode(const Image& image, std::string* error);
    /// The warning for an image that failed to decode, the same wherever it is decoded.
    static std::string failureWarning(const Scene& scene, int index, const std::string& error);
    /// Indices of derived images (ImageDerivation) that have no pixels yet.
    static std::vector<int> pendingDerived(const Scene& scene);
    /// Computes a derived image from its source's pixels; without them (the source failed to
    /// decode), a 1x1 image that reads as a full-alpha source, which is what the material means
    /// when its texture is missing.
    static std::shared_ptr<const ImagePixels> derive(const ImageDerivation& how, const ImagePixels* source);
    /// Fills every pending derived image from its source (after decodeAll, so sources have pixels).
    static void deriveAll(Scene& scene);
    /// Decodes every pending image, on up to `threads` threads (0: one per core), then derives.
    static void decodeAll(Scene& scene, std::vector<std::string>* warnings, unsigned threads = 0);
    /// Bytes of decoded pixels the scene holds (what its textures cost before mips).
    static std::size_t decodedBytes(const Scene& scene);
};

} // namespace lucent
