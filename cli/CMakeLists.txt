# dacrt-render: the command-line renderer (the service calls the same render()); dacrt-merge: partial renders
# of one job (sample ranges) merged into the whole job's image.
# Everything but main() is a library, so the tests can check option parsing and hashing without a process.
add_library(dacrt_cli STATIC
  merge_command.cpp
  render_options.cpp
  render_command.cpp
  render_estimate.cpp
  progress_bar.cpp
  interrupt.cpp
  sweep.cpp
  sweep_report.cpp
)
# Headers are included as "cli/...", beside the engine's own include root.
target_include_directories(dacrt_cli PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(dacrt_cli PUBLIC dacrt::render dacrt::output PRIVATE dacrt::command_line nlohmann_json::nlohmann_json)
add_library(dacrt::cli ALIAS dacrt_cli)

add_executable(dacrt-render
  dacrt_render_main.cpp
)
target_link_libraries(dacrt-render PRIVATE dacrt::cli)
install(TARGETS dacrt-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(dacrt-merge
  dacrt_merge_main.cpp
)
target_link_libraries(dacrt-merge PRIVATE dacrt::cli)
install(TARGETS dacrt-merge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
