ofs_add_qtest(test_pl0 SOURCES test_pl0.cpp LIBS ofs_pl0)
