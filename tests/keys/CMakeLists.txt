# The DDS-Security access table and the documents written from it, as units (no DDS, no openssl).
swiftlet_gtest(test_security_documents
  SOURCES test_security_documents.cpp
  LIBS swiftlet_launch)
