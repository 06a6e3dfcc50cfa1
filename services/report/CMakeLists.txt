# curvetrack-report: metrics (docs/algorithm.md section 9) and figures from MCAP recordings. No DDS
# entities: it only decodes the recorded CDR payloads with the generated types.
curvetrack_add_library(curvetrack_report_lib
  SOURCES recording.cpp report_params.cpp report.cpp
  DEPS curvetrack_metrics curvetrack_plot curvetrack_mcap curvetrack_msgs curvetrack_names curvetrack_core)
target_include_directories(curvetrack_report_lib PUBLIC ${PROJECT_SOURCE_DIR}/services)
curvetrack_add_executable(curvetrack-report SOURCES main.cpp DEPS curvetrack_report_lib curvetrack_log)
