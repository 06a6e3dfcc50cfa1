# Schema-driven CDR decoding: the OMG IDL of a type (as embedded in curvetrack_msgs and stored in
# MCAP schemas) parsed into a type description, and XCDR1 payloads decoded into named fields and
# printed as YAML or CSV — for topic echo and anything reading recordings without generated code.
# Pure C++17, no DDS.
curvetrack_add_library(curvetrack_cdr
  SOURCES idl_schema.cpp cdr_decoder.cpp value_format.cpp
  DEPS curvetrack_core)
