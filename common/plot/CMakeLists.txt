# A dependency-free SVG plot writer (line series, axes, ticks, legend) for reports and tools.
curvetrack_add_library(curvetrack_plot SOURCES svg_plot.cpp)
