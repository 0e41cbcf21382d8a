# SPDX-License-Identifier: Apache-2.0
# Parser fuzzing (docs/fuzzing.md). Every build replays the checked-in corpora (seeds and past
# findings) through the harnesses as ctest Fuzz.Replay.<target>; a clang build with
# -DLDC_FUZZ=ON (scripts/fuzz, build-fuzz/) builds only the parser libraries and one libFuzzer
# binary per harness.
#
# Two families, OBJECT libraries so that their static registrations are always linked: the
# readers of host/util + host/lens (+ calib/discorpy_io.cpp, compiled in: it needs only those two
# layers, and the fuzz build then need not build the calibrators), and those of host/artifacts.
set(LDC_FUZZ_LENS_TARGETS lens discorpy map_yml map_xml map_tif image_png image_jpg image_tif
                          image_pnm)
set(LDC_FUZZ_ARTIFACT_TARGETS core rom_mem rom_coe rom_mif rom_bin)

add_library(ldc_fuzz_common OBJECT fuzz_harness.cpp)
target_include_directories(ldc_fuzz_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ldc_fuzz_common PUBLIC ldc_util ldc::project)
add_library(ldc_fuzz_lens OBJECT fuzz_lens_targets.cpp ${PROJECT_SOURCE_DIR}/calib/discorpy_io.cpp)
target_link_libraries(ldc_fuzz_lens PUBLIC ldc_fuzz_common ldc_lens)
add_library(ldc_fuzz_artifacts OBJECT fuzz_artifact_targets.cpp)
target_link_libraries(ldc_fuzz_artifacts PUBLIC ldc_fuzz_common ldc_artifacts)

if(LDC_FUZZ)
  function(ldc_fuzz_target t family)
    add_executable(fuzz_${t} fuzz_main.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE LDC_FUZZ_TARGET="${t}")
    target_link_libraries(fuzz_${t} PRIVATE ldc_fuzz_common ${family})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endfunction()
  foreach(t ${LDC_FUZZ_LENS_TARGETS})
    ldc_fuzz_target(${t} ldc_fuzz_lens)
    list(APPEND LDC_FUZZ_BINARIES fuzz_${t})
  endforeach()
  foreach(t ${LDC_FUZZ_ARTIFACT_TARGETS})
    ldc_fuzz_target(${t} ldc_fuzz_artifacts)
    list(APPEND LDC_FUZZ_BINARIES fuzz_${t})
  endforeach()
  add_custom_target(fuzz_all DEPENDS ${LDC_FUZZ_BINARIES})
else()
  add_executable(fuzz_replay fuzz_replay.cpp)
  target_link_libraries(fuzz_replay PRIVATE ldc_fuzz_common ldc_fuzz_lens ldc_fuzz_artifacts)
  foreach(t ${LDC_FUZZ_LENS_TARGETS} ${LDC_FUZZ_ARTIFACT_TARGETS})
    add_test(NAME Fuzz.Replay.${t}
             COMMAND fuzz_replay ${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(Fuzz.Replay.${t} PROPERTIES TIMEOUT 120)
  endforeach()
endif()
