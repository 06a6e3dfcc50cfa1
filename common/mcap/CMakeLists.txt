# MCAP (https://mcap.dev/spec) writing, streaming and indexed reading, and recovery of cut files:
# the format of curvetrack's recordings. Pure C++17, no DDS.
curvetrack_add_library(curvetrack_mcap
  SOURCES crc32.cpp records.cpp writer.cpp stream_reader.cpp indexed_reader.cpp recover.cpp
  DEPS Threads::Threads)
