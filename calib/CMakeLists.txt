# SPDX-License-Identifier: Apache-2.0
# Calibration library: target images -> lens model file. Needs only the util and lens layers.
add_library(ldc_calib STATIC
  chessboard_calibrator.cpp cho_model.cpp discorpy_io.cpp dots_background.cpp dots_calibrator.cpp
  dots_detect.cpp line_grouping.cpp line_residuals.cpp lines_calibrator.cpp lines_extract.cpp
  lines_fit.cpp model_convert.cpp overlay.cpp point_index.cpp polyfit.cpp radial_center.cpp
  radial_fit.cpp residual_plot.cpp target_renderer.cpp)
add_library(ldc::calib ALIAS ldc_calib)
target_link_libraries(ldc_calib PUBLIC ldc_lens ${OpenCV_LIBS} Eigen3::Eigen ldc::project)
target_precompile_headers(ldc_calib PRIVATE
  <nlohmann/json.hpp> <opencv2/core.hpp> <opencv2/imgproc.hpp> <string> <vector>)
