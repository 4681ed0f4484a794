if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "THERMOSED_FUZZ needs clang (libFuzzer): CC=clang-14 CXX=clang++-14")
endif()
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
add_executable(fuzz_case_reader
  fuzz_case_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/input/case_file.cpp
  ${PROJECT_SOURCE_DIR}/src/input/units.cpp
  ${PROJECT_SOURCE_DIR}/src/input/toml_prescan.cpp
  ${PROJECT_SOURCE_DIR}/src/input/storage_warnings.cpp
  ${PROJECT_SOURCE_DIR}/src/lattice/boundary_links.cpp
  ${PROJECT_SOURCE_DIR}/src/util/json.cpp
  ${PROJECT_SOURCE_DIR}/src/ibm/body_case_table.cpp
  ${PROJECT_SOURCE_DIR}/src/ibm/body_spec.cpp
  ${PROJECT_SOURCE_DIR}/src/ibm/delta_kernel.cpp
  ${PROJECT_SOURCE_DIR}/src/particles/particle_case_table.cpp
  ${PROJECT_SOURCE_DIR}/src/particles/contact_case_table.cpp
  ${PROJECT_SOURCE_DIR}/src/particles/contact_law.cpp)
target_include_directories(fuzz_case_reader PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_case_reader PRIVATE Eigen3::Eigen)
# The per-source -O3 of the main library does not apply here: these are separate objects.
target_compile_options(fuzz_case_reader PRIVATE ${FUZZ_FLAGS})
target_link_options(fuzz_case_reader PRIVATE ${FUZZ_FLAGS})
