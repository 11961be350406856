# shadowbench::reports: report.json (reports/schema/report.schema.json), junit.xml, report.html
# (template in reports/templates/, embedded at build time) and benchmark.json (Google Benchmark's format).

include(cmake/embed_texts.cmake)
shadowbench_embed_texts(template_sources ${CMAKE_CURRENT_SOURCE_DIR}/templates
  report.html kReportHtml
  report.css kReportCss
  report.js kReportJs
)

add_library(shadowbench_reports
  src/report_json.cpp
  src/junit.cpp
  src/report_read.cpp
  src/report_html.cpp
  src/report_html_sections.cpp
  src/report_svg.cpp
  src/benchmark_json.cpp
  src/benchmark_read.cpp
  src/report_files.cpp
  ${template_sources}
)
add_library(shadowbench::reports ALIAS shadowbench_reports)
target_include_directories(shadowbench_reports PUBLIC include PRIVATE src)
target_link_libraries(shadowbench_reports PUBLIC shadowbench::harness nlohmann_json::nlohmann_json)

add_subdirectory(tests)
