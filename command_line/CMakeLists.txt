# What the three programs' command lines share (dacrt-render, dacrt-server, dacrt-bench): CLI11 set up so that
# every error names the option and its allowed range, and --help lists the true defaults.
add_library(dacrt_command_line STATIC
  option_checks.cpp
  help_formatter.cpp
  command_line_parser.cpp
  frame_range.cpp
)
target_include_directories(dacrt_command_line PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(dacrt_command_line PUBLIC CLI11::CLI11)
# frame_range.cpp: the last frame of an animation is the scene library's rule (what the service applies too).
target_link_libraries(dacrt_command_line PRIVATE dacrt::scene)
add_library(dacrt::command_line ALIAS dacrt_command_line)
