# The self-contained HTML report of `v3c stats --format html` (label "conformance"): the page's
# structure and escaping, and, in headless Chromium when it is installed (scripts/install-deps.sh),
# the charts and tables drawn by its script and the proof that the page makes no network request.
v3c_add_test(html_report_test conformance html_report_test.cpp)
target_link_libraries(html_report_test PRIVATE v3c::analyzer nlohmann_json::nlohmann_json)
add_dependencies(html_report_test v3c_cli)
