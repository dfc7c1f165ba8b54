# dacrt-render: the command-line renderer (the service calls the same render()).
add_executable(dacrt-render
  dacrt_render_main.cpp
)
target_link_libraries(dacrt-render PRIVATE dacrt::render nlohmann_json::nlohmann_json)
