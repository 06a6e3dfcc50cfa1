# Tracking metrics of docs/algorithm.md section 9 on plain time series (no DDS, no files): RMS errors,
# cost and effort integrals, convergence time, curvature change points, box violations.
curvetrack_add_library(curvetrack_metrics
  SOURCES signal_metrics.cpp curvature_events.cpp run_metrics.cpp gaps.cpp
  DEPS curvetrack_core)
