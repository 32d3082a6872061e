add_executable(v3c_cli
  args.cpp
  check_command.cpp
  command_line.cpp
  conform_command.cpp
  conform_suite.cpp
  conformance_logs.cpp
  decode_frames.cpp
  decode_command.cpp
  diff_command.cpp
  json_text.cpp
  limit_options.cpp
  extract_command.cpp
  hash_command.cpp
  main.cpp
  output.cpp
  parse_command.cpp
  parse_output.cpp
  rewrite_command.cpp
  stats_command.cpp
  work_queue.cpp)
set_target_properties(v3c_cli PROPERTIES OUTPUT_NAME v3c)
target_compile_definitions(v3c_cli PRIVATE V3C_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(v3c_cli PRIVATE v3c::parser v3c::analyzer v3c::decoder v3c::conformance
  Threads::Threads v3c::warnings)
