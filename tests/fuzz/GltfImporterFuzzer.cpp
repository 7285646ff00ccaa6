// libFuzzer target for the glTF importer (built with LUCENT_FUZZ=ON, run by scripts/fuzz.sh).
// GltfImporter reads from a path, so each input is written into a private temporary folder and
// loaded from there: any URI the input names resolves inside that empty folder, never beside
// the fuzzer. Each input is loaded twice: as it is (the magic decides between .glb and .gltf),
// and wrapped as the JSON chunk of a GLB with a small BIN chunk, so JSON mutations also reach
// the binary container and buffers without a URI.
#include "io/GltfImporter.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// The private folder, made once per process and removed at exit.
const fs::path& workFolder()
{
    static const fs::path folder = [] {
        std::string pattern = (fs::temp_directory_path() / "lucent-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) {
            std::perror("lucent fuzzer: mkdtemp");
            std::abort();
        }
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(workFolder(), ec);
        });
        return fs::path(pattern);
    }();
    return folder;
}

void writeFile(const fs::path& path, const std::uint8_t* data, std::size_t size)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) {
        std::perror("lucent fuzzer: write");
        std::abort();
    }
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out.push_back(std::uint8_t(v >> (8 * i)));
}

/// A GLB whose JSON chunk is `json` (padded with spaces) and whose BIN chunk holds one
/// triangle's positions followed by its u16 indices, so "buffers":[{"byteLength":44}] works.
std::vector<std::uint8_t> wrapAsGlb(const std::uint8_t* json, std::size_t size)
{
    static const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    static const std::uint16_t indices[4] = {0, 1, 2, 0};
    std::vector<std::uint8_t> bin(sizeof positions + sizeof indices);
    std::memcpy(bin.data(), positions, sizeof positions);
    std::memcpy(bin.data() + sizeof positions, indices, sizeof indices);

    const std::size_t jsonPadded = (size + 3) / 4 * 4;
    std::vector<std::uint8_t> glb;
    glb.reserve(12 + 8 + jsonPadded + 8 + bin.size());
    glb.insert(glb.end(), {'g', 'l', 'T', 'F'});
    appendU32(glb, 2);
    appendU32(glb, std::uint32_t(12 + 8 + jsonPadded + 8 + bin.size()));
    appendU32(glb, std::uint32_t(jsonPadded));
    appendU32(glb, 0x4E4F534A); // "JSON"
    glb.insert(glb.end(), json, json + size);
    glb.resize(glb.size() + (jsonPadded - size), ' ');
    appendU32(glb, std::uint32_t(bin.size()));
    appendU32(glb, 0x004E4942); // "BIN\0"
    glb.insert(glb.end(), bin.begin(), bin.end());
    return glb;
}

/// The importer's contract: it returns, with an error when it did not load, and never throws.
void load(const fs::path& path)
{
    lucent::ImportResult r = lucent::GltfImporter::load(path.string());
    if (!r.ok && r.error.empty()) {
        std::fprintf(stderr, "lucent fuzzer: failed load without an error message\n");
        std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // Inputs past a few MiB only slow the search down; real scenes are covered by the tests.
    if (size > (4u << 20))
        return -1;
    const fs::path& folder = workFolder();
    const fs::path gltf = folder / "input.gltf";
    writeFile(gltf, data, size);
    load(gltf);
    const bool isGlb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    if (!isGlb) {
        const std::vector<std::uint8_t> glb = wrapAsGlb(data, size);
        const fs::path glbPath = folder / "input.glb";
        writeFile(glbPath, glb.data(), glb.size());
        load(glbPath);
    }
    return 0;
}
