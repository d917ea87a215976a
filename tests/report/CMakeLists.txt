sg_add_test(test_report_render SOURCES test_renderer.cpp test_plot.cpp LIBS sphereguard::report)
sg_add_test(test_report_files SOURCES test_link_findings.cpp test_report_files.cpp LIBS sphereguard::report)
