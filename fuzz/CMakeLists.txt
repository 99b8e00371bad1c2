# The libFuzzer targets (configure preset "fuzz": clang 14, CGW_FUZZ=ON; fuzz/run.sh runs them).
# They compile only the sources they reach — the scene loader, the OBJ and texture readers, the
# view pipeline — with clang's fuzzer, address and undefined-behaviour sanitizers, and with
# float-cast-overflow, which GCC's UBSan does not check (a double too large for the int it is
# cast to is undefined behaviour that the ordinary sanitizer run cannot see).
set(CGW_FUZZ_SANITIZERS address,undefined,float-cast-overflow)
file(GLOB CGW_FUZZ_CORE CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/scene/*.cpp ${PROJECT_SOURCE_DIR}/core/io/*.cpp
     ${PROJECT_SOURCE_DIR}/core/common/*.cpp ${PROJECT_SOURCE_DIR}/core/pipeline/*.cpp
     ${PROJECT_SOURCE_DIR}/core/raster/*.cpp ${PROJECT_SOURCE_DIR}/core/geometry/*.cpp)
list(APPEND CGW_FUZZ_CORE
     ${PROJECT_SOURCE_DIR}/core/texture/texture_source.cpp ${PROJECT_SOURCE_DIR}/core/texture/procedural.cpp
     ${PROJECT_SOURCE_DIR}/core/texture/glyphs_5x7.cpp ${PROJECT_SOURCE_DIR}/core/color/srgb.cpp
     ${PROJECT_SOURCE_DIR}/core/accel/frustum.cpp)
add_library(cgw_fuzz_core STATIC ${CGW_FUZZ_CORE})
target_include_directories(cgw_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_compile_options(cgw_fuzz_core PUBLIC -fsanitize=fuzzer-no-link,${CGW_FUZZ_SANITIZERS}
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_libraries(cgw_fuzz_core PUBLIC glm::glm nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader
                      PkgConfig::OIIO)

foreach(target scene_loader_fuzzer obj_texture_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_compile_definitions(${target} PRIVATE CGW_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_link_libraries(${target} PRIVATE cgw_fuzz_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,${CGW_FUZZ_SANITIZERS})
endforeach()
