# libFuzzer harnesses (docs/testing.md, "Fuzzing"): tests/fuzz/fuzz_<input>.cpp ->
# build-fuzz/fuzz_<input>, seeded from tests/fuzz/corpus/<input>/. `ninja -C build-fuzz fuzz`
# builds them and only what they link.
set(fuzz_links_scene segman_scene)
set(fuzz_links_plan segman_manipulation_plan)
set(fuzz_links_rai segman_scene)
add_custom_target(fuzz)
foreach(input scene plan rai)
  add_executable(fuzz_${input} fuzz_${input}.cpp)
  target_link_libraries(fuzz_${input} PRIVATE ${fuzz_links_${input}})
  target_link_options(fuzz_${input} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz fuzz_${input})
endforeach()
