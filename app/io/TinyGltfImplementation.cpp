// The one translation unit that compiles tinygltf, with Draco, against stb for images.
// Debian's prebuilt libtinygltf lacks Draco, so it is not linked.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_ENABLE_DRACO
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define TINYGLTF_USE_CPP14
#include <tiny_gltf.h>
