# libFuzzer harnesses, one per YAML loader (and the sweep's study loader) (CDPR_BUILD_FUZZERS=ON, clang only; tools/fuzz.sh).
# The seed corpora are the repository's own YAML files, copied here at build time.
set(CDPR_FUZZ_DIR ${PROJECT_BINARY_DIR}/fuzz)

# target name -> source folders (relative to the repository) of its seeds
set(seeds_model models tests/cli/data)
set(seeds_scenario scenarios tests/cli/data)
set(seeds_cwu scenarios/cwu tests/cli/data)
set(seeds_catalogue data)
set(seeds_choose tasks tests/cli/data)
set(seeds_study tests/cli/data)

add_custom_target(cdpr_fuzz_seeds)
foreach(target model scenario cwu catalogue choose study)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE cdpr_io cdpr_warnings)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  # relative file references in fuzzed scenarios resolve inside the repository
  target_compile_definitions(fuzz_${target} PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  set(dest ${CDPR_FUZZ_DIR}/seeds/${target})
  set(copy_commands COMMAND ${CMAKE_COMMAND} -E rm -rf ${dest}
                    COMMAND ${CMAKE_COMMAND} -E make_directory ${dest})
  foreach(folder IN LISTS seeds_${target})
    file(GLOB yaml_files ${PROJECT_SOURCE_DIR}/${folder}/*.yaml)
    list(APPEND copy_commands COMMAND ${CMAKE_COMMAND} -E copy ${yaml_files} ${dest})
  endforeach()
  add_custom_target(fuzz_${target}_seeds ${copy_commands}
    COMMENT "Seed corpus of fuzz_${target}" VERBATIM)
  add_dependencies(fuzz_${target} fuzz_${target}_seeds)
  add_dependencies(cdpr_fuzz_seeds fuzz_${target}_seeds)
endforeach()
