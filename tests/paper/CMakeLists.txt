payload_add_gtest(paper_tests paper
  test_reproduction.cpp
)
