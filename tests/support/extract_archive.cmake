# cmake -DARCHIVE=... -DDESTINATION=... -P extract_archive.cmake: unpacks a reference archive of
# the external streams (a .tar.xz) with CMake's own extraction, at test time.
if(NOT ARCHIVE OR NOT DESTINATION)
  message(FATAL_ERROR "usage: cmake -DARCHIVE=FILE -DDESTINATION=DIR -P extract_archive.cmake")
endif()
file(ARCHIVE_EXTRACT INPUT "${ARCHIVE}" DESTINATION "${DESTINATION}")
