vg_add_gtest(vg_record_test
  SOURCES jsonl_codec_test.cpp jsonl_file_test.cpp validate_test.cpp observation_test.cpp
  LIBS vg_record
  LABELS asan
  TIMEOUT 60)
