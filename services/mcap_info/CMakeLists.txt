# curvetrack-mcap-info FILE: what a recording holds (channels, schemas, counts, time range).
curvetrack_add_executable(curvetrack-mcap-info SOURCES main.cpp DEPS curvetrack_mcap curvetrack_metrics curvetrack_core curvetrack_log)
