find_package(nlohmann_json REQUIRED)
sg_add_test(test_report_render SOURCES test_renderer.cpp test_plot.cpp LIBS sphereguard::report)
sg_add_test(test_report_files SOURCES test_link_findings.cpp test_report_files.cpp LIBS sphereguard::report)
sg_add_test(test_report_viewer SOURCES test_viewer.cpp LIBS sphereguard::report nlohmann_json::nlohmann_json)

# The viewer in headless Chromium, on a report the `sphereguard` binary wrote. Labelled
# `browser`: the sanitizer run leaves it out, since what it checks runs in Chromium.
sg_add_test(test_report_viewer_browser SOURCES test_viewer_browser.cpp LIBS sphereguard::report nlohmann_json::nlohmann_json
  LABELS browser)
target_compile_definitions(test_report_viewer_browser PRIVATE SPHEREGUARD_CLI="$<TARGET_FILE:sphereguard>")
add_dependencies(test_report_viewer_browser sphereguard)
