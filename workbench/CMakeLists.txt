# The workbench executable: CLI sub-commands now; the window and the GL peer join later.
file(GLOB_RECURSE CGW_WORKBENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(workbench ${CGW_WORKBENCH_SOURCES})
target_include_directories(workbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(workbench PRIVATE cgw_core PkgConfig::IMGUI)
