# v3c_make_example: writes the bundled example stream (streams/example/) with the project's own
# Writer. Regenerate with scripts/make-example.sh.
add_executable(v3c_make_example make_example.cpp)
target_link_libraries(v3c_make_example PRIVATE v3c::parser v3c::warnings)
