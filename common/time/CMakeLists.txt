# Clocks (steady, system, sim time fed by /clock), sleeping, fixed-rate loops and sim-time stepping.
curvetrack_add_library(curvetrack_time SOURCES time_point.cpp clock.cpp rate.cpp stepper.cpp DEPS Threads::Threads)
