#pragma once
// The dashboard's files (service/dashboard/, embedded at build time by
// reports/cmake/embed_text.cmake): the paths the service answers them at, their types and the
// headers they go out with. Kept free of httplib, which service.cpp alone includes.
#include <span>
#include <string_view>
#include <utility>

namespace sb::service {

struct DashboardFile {
  const char* path;  // an httplib route: a regex matched against the whole path
  const char* contentType;
  std::string_view body;
};

std::span<const DashboardFile> dashboardFiles();
// Name and value of each header every dashboard file is sent with.
std::span<const std::pair<const char*, const char*>> dashboardHeaders();

// The headers of a run's stored files (report.html and its images): the uploader's content, served
// from the dashboard's origin.
std::span<const std::pair<const char*, const char*>> artefactHeaders();

}  // namespace sb::service
