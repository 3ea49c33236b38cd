# The fuzz harness of the set (set_fuzzer.cpp, fuzz/README.md).
#  - set_fuzzer_replay: the harness with a main() that replays files, built with the tests by any
#    compiler; the ctests fuzz_replay_corpus and fuzz_replay_regressions replay every committed
#    input, so that each stays a regression test (in the release build).
#  - set_fuzzer: the harness linked with libFuzzer under ASan and UBSan, when
#    POINTMASS_BUILD_FUZZERS is on and the compiler is a clang that has -fsanitize=fuzzer
#    (Debian's clang-14 with libclang-rt-14-dev). scripts/fuzz.sh builds and runs it.

if(POINTMASS_BUILD_TESTS)
  add_executable(set_fuzzer_replay set_fuzzer.cpp replay_main.cpp)
  target_link_libraries(set_fuzzer_replay PRIVATE pointmass::instances)
  pointmass_strict_warnings(set_fuzzer_replay)
  add_test(NAME fuzz_replay_corpus
           COMMAND set_fuzzer_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
    add_test(NAME fuzz_replay_regressions
             COMMAND set_fuzzer_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
  endif()
endif()

if(POINTMASS_BUILD_FUZZERS)
  include(CheckCXXSourceCompiles)
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                 -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
    set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
    check_cxx_source_compiles(
      "#include <cstddef>
       #include <cstdint>
       extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
      POINTMASS_HAVE_LIBFUZZER)
    unset(CMAKE_REQUIRED_FLAGS)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
  endif()
  if(POINTMASS_HAVE_LIBFUZZER)
    add_executable(set_fuzzer set_fuzzer.cpp)
    target_link_libraries(set_fuzzer PRIVATE pointmass::pointmass)
    target_compile_options(set_fuzzer PRIVATE ${fuzz_flags})
    target_link_options(set_fuzzer PRIVATE ${fuzz_flags})
    pointmass_strict_warnings(set_fuzzer)
  else()
    message(WARNING "POINTMASS_BUILD_FUZZERS: ${CMAKE_CXX_COMPILER} (${CMAKE_CXX_COMPILER_ID}) "
                    "has no -fsanitize=fuzzer; set_fuzzer is not built (use clang++-14 with "
                    "libclang-rt-14-dev, as scripts/fuzz.sh does)")
  endif()
endif()
