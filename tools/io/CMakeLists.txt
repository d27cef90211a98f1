# Input and output: every file the tool reads goes through read_text_file
# (capped, devices refused); every file it writes through
# write_file_atomically; JSON printing; the log (spdlog, on stderr).
add_library(courier_io
  text_file.cpp
  file_cache.cpp
  json.cpp
  log.cpp)
add_library(courier::io ALIAS courier_io)
target_include_directories(courier_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(courier_io PUBLIC courier::world nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE spdlog::spdlog)
courier_warnings(courier_io)
