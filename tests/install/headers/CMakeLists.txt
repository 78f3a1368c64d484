# One translation unit per installed header that includes only it, compiled with the target of
# the header's part: the headers each part's imported target lists (its HEADERS file set), and
# every header installed must be one of them.
cmake_minimum_required(VERSION 3.25)
project(footing_headers LANGUAGES CXX)

find_package(footing 0.2 CONFIG REQUIRED)

set(listed "")
foreach(part core io report viewer)
  get_target_property(headers footing::${part} HEADER_SET)
  get_target_property(base footing::${part} HEADER_DIRS)
  if(NOT headers)
    message(FATAL_ERROR "footing::${part} lists no headers")
  endif()
  set(sources "")
  foreach(header ${headers})
    file(RELATIVE_PATH name "${base}" "${header}")
    list(APPEND listed "${header}")
    set(source "${CMAKE_CURRENT_BINARY_DIR}/${part}/${name}.cpp")
    file(WRITE "${source}" "#include <${name}>\n")
    list(APPEND sources "${source}")
  endforeach()
  add_library(${part}_headers OBJECT ${sources})
  target_link_libraries(${part}_headers PRIVATE footing::${part})
  # The headers as a user's own code sees them, warnings included (not as system headers).
  set_target_properties(${part}_headers PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
  target_compile_options(${part}_headers PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Werror)
endforeach()

file(GLOB_RECURSE installed "${base}/footing/*")
list(REMOVE_ITEM installed ${listed})
if(installed)
  message(FATAL_ERROR "installed headers in no part: ${installed}")
endif()
