# libFuzzer targets, configured only with LUCENT_FUZZ=ON (the top-level CMakeLists.txt checks for
# clang and instruments every target). scripts/fuzz.sh builds and runs them.
add_executable(gltf_importer_fuzzer GltfImporterFuzzer.cpp)
target_link_libraries(gltf_importer_fuzzer PRIVATE lucent_document lucent_warnings)
target_link_options(gltf_importer_fuzzer PRIVATE -fsanitize=fuzzer)
