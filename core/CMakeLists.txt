# core: the algorithms and the shared primitives. No window, no GL, no ImGui in here.
file(GLOB_RECURSE CGW_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(cgw_core STATIC ${CGW_CORE_SOURCES})
target_include_directories(cgw_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgw_core PUBLIC glm::glm nlohmann_json::nlohmann_json
                      PRIVATE Eigen3::Eigen tinyobjloader::tinyobjloader PkgConfig::OIIO)
