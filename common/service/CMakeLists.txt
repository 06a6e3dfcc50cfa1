# What every service shares on top of the DDS layer: its clock (wall or /clock), its diagnostics
# publisher with named counters, the node options from the command line, and how main() ends.
# curvetrack_log (the logger, the exit codes and the crash report) depends on nothing, so every library may use it.
curvetrack_add_library(curvetrack_log SOURCES log.cpp crash_report.cpp DEPS curvetrack_core)
curvetrack_add_library(curvetrack_service
  SOURCES service_clock.cpp diagnostics.cpp node_options.cpp run_service.cpp
  DEPS curvetrack_dds curvetrack_config curvetrack_time curvetrack_log)
