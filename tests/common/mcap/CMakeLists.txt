curvetrack_add_gtest(test_mcap
  SOURCES test_crc32.cpp test_round_trip.cpp test_damaged_files.cpp test_sigkill.cpp test_foreign_files.cpp test_mcap_core_reader.cpp
  DEPS curvetrack_mcap curvetrack_test_process)
