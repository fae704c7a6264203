# SPDX-License-Identifier: GPL-3.0-or-later
ofs_add_qtest(test_pl0 LAYER pl0 SOURCES test_pl0.cpp LIBS ofs_pl0)
ofs_add_qtest(test_pl0_debug_info LAYER pl0 SOURCES test_pl0_debug_info.cpp LIBS ofs_pl0)
ofs_add_qtest(test_pl0_print LAYER pl0 SOURCES test_pl0_print.cpp LIBS ofs_pl0)
ofs_add_qtest(test_shipped_programs LAYER pl0 SOURCES test_shipped_programs.cpp LIBS ofs_pl0)
ofs_add_qtest(test_pl0_sleep LAYER pl0 SOURCES test_pl0_sleep.cpp LIBS ofs_pl0)
