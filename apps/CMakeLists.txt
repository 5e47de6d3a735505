# Thin executables over the engine. celvk_apps holds their testable parts (flag parsing).
add_library(celvk_apps STATIC
  common/parse.cpp
  render/render_options.cpp)
target_include_directories(celvk_apps PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(celvk_apps PUBLIC celvk_engine)

add_executable(celvk-render render/main.cpp)
target_link_libraries(celvk-render PRIVATE celvk_apps)
