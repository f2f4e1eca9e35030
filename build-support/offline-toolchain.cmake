# Points FetchContent at an empty folder so nothing is cloned; SIMDe's headers are found
# in /usr/include/simde (Debian package libsimde-dev).
get_filename_component(_odyssey_support "${CMAKE_CURRENT_LIST_DIR}" ABSOLUTE)
set(FETCHCONTENT_SOURCE_DIR_SIMDE "${_odyssey_support}/simde-empty" CACHE PATH "" FORCE)
