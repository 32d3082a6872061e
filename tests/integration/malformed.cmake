# The malformed-stream corpus: real streams with one declared corruption each, applied at test
# time, and the exact outcome of v3c parse (and stats, decode --video) on each (label
# "conformance"). The cases are data, in tests/malformed/cases.json; see docs/malformed.md.
v3c_add_test(malformed_test conformance malformed_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/malformed/layout.cpp ${PROJECT_SOURCE_DIR}/tests/malformed/corrupt.cpp)
target_include_directories(malformed_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(malformed_test PRIVATE
  V3C_MALFORMED_CASES="${PROJECT_SOURCE_DIR}/tests/malformed/cases.json")
add_dependencies(malformed_test v3c_cli)
# A new case is a new test: the executable (and so the list of tests) follows the table.
set_source_files_properties(malformed_test.cpp PROPERTIES
  OBJECT_DEPENDS ${PROJECT_SOURCE_DIR}/tests/malformed/cases.json)
