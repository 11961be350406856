# shadowbench::service: `shadowbench serve`, a JSON API and ingest over the results store
# (docs/service.md, docs/api.yaml). cpp-httplib is Debian's compiled build (libcpp-httplib, with the
# TLS, zlib and brotli support its pkg-config file turns on; the header must see the same options).
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# The dashboard's files become C++ strings (sb::templates::k<Name>), as report.html's templates do.
shadowbench_embed_texts(dashboard_sources ${CMAKE_CURRENT_SOURCE_DIR}/dashboard
  dashboard.html kDashboardHtml
  dashboard.js kDashboardJs
  dashboard.css kDashboardCss
)

add_library(shadowbench_service
  src/api_json.cpp
  src/dashboard.cpp
  src/ingest.cpp
  src/service.cpp
  ${dashboard_sources}
)
add_library(shadowbench::service ALIAS shadowbench_service)
target_include_directories(shadowbench_service PUBLIC include PRIVATE src)
target_link_libraries(shadowbench_service PUBLIC shadowbench::store PRIVATE shadowbench::reports PkgConfig::HTTPLIB Threads::Threads)

add_subdirectory(tests)
add_subdirectory(bench)
