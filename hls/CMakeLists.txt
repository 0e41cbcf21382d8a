# SPDX-License-Identifier: Apache-2.0
# The synthesizable core: header-only templates plus a thin concrete top.
add_library(ldc_hls INTERFACE)
add_library(ldc::hls ALIAS ldc_hls)
target_include_directories(ldc_hls INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
if(LDC_VENDOR_HLS_INCLUDE)
  # Real Vitis HLS headers: their code is not ours, so they are system headers (no -Werror).
  target_include_directories(ldc_hls SYSTEM INTERFACE ${LDC_VENDOR_HLS_INCLUDE})
  target_compile_definitions(ldc_hls INTERFACE LDC_VENDOR_HLS=1)
else()
  target_include_directories(ldc_hls INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/emu)
endif()

# Build check: every hls/ header compiles alone with only hls/ (and the ap_* headers) on the
# include path -- no OpenCV, no Eigen, no host code.
file(GLOB LDC_HLS_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(LDC_HLS_SELFCHECK_SOURCES "")
foreach(hdr ${LDC_HLS_HEADERS})
  get_filename_component(name ${hdr} NAME_WE)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/selfcheck/${name}.cpp)
  file(GENERATE OUTPUT ${src} CONTENT "#include \"${name}.h\"\n#include \"${name}.h\"\n")
  list(APPEND LDC_HLS_SELFCHECK_SOURCES ${src})
endforeach()
add_library(ldc_hls_selfcheck OBJECT ${LDC_HLS_SELFCHECK_SOURCES} ldc_top.cpp ldc_top_poly.cpp
  ldc_top_radial.cpp ldc_top_mesh.cpp)
# C++14: what Vitis HLS accepts; not ldc::project, which asks for C++17.
target_link_libraries(ldc_hls_selfcheck PRIVATE ldc_hls ldc_warnings ldc_sanitize)
set_target_properties(ldc_hls_selfcheck PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON)

add_test(NAME HlsSubset.NoHeapExceptionsStlOrFloat
         COMMAND ${CMAKE_COMMAND} -DHLS_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_hls_subset.cmake)
