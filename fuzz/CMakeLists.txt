# The fuzz targets (docs/testing.md): libFuzzer harnesses in the fuzz preset (FOOTING_BUILD_FUZZ,
# clang++ with -fsanitize=fuzzer), and in every build with tests a replay of the committed corpus
# through the same entry points.
add_library(footing_fuzz_entries STATIC entries.cpp)
target_include_directories(footing_fuzz_entries PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
                                                PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(footing_fuzz_entries PUBLIC footing PRIVATE ${FOOTING_FMT})
target_compile_options(footing_fuzz_entries PRIVATE ${FOOTING_WARNINGS})

if(FOOTING_BUILD_TESTS)
  add_executable(fuzz_replay replay.cpp)
  target_link_libraries(fuzz_replay PRIVATE footing_fuzz_entries ${FOOTING_FMT})
  target_compile_options(fuzz_replay PRIVATE ${FOOTING_WARNINGS})
  add_test(NAME fuzz.Corpus.ReplaysEveryFile
           COMMAND fuzz_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
endif()

if(FOOTING_BUILD_FUZZ)
  foreach(harness scenario polyline_csv values)
    add_executable(${harness}_fuzz harness.cpp)
    target_compile_definitions(${harness}_fuzz PRIVATE FOOTING_FUZZ_ENTRY=${harness})
    target_link_libraries(${harness}_fuzz PRIVATE footing_fuzz_entries)
    target_compile_options(${harness}_fuzz PRIVATE ${FOOTING_WARNINGS})
    target_link_options(${harness}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
  # The viewer's request handler on raw bytes (footing::respond), replayed by
  # tests/server/corpus_test.cpp in every build with tests.
  add_executable(server_request_fuzz server_request_fuzz.cpp)
  target_link_libraries(server_request_fuzz PRIVATE footing Boost::headers)
  target_compile_options(server_request_fuzz PRIVATE ${FOOTING_WARNINGS})
  target_link_options(server_request_fuzz PRIVATE -fsanitize=fuzzer)
endif()
