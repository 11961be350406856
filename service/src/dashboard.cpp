// The dashboard at / and /dashboard, with its script and styles (service/dashboard/, docs/service.md).
#include "dashboard.h"

#include <array>

namespace sb::templates {
extern const std::string_view kDashboardHtml;
extern const std::string_view kDashboardJs;
extern const std::string_view kDashboardCss;
}  // namespace sb::templates

namespace sb::service {

std::span<const DashboardFile> dashboardFiles() {
  static const std::array<DashboardFile, 4> files{{
      {"/", "text/html; charset=utf-8", templates::kDashboardHtml},
      {"/dashboard", "text/html; charset=utf-8", templates::kDashboardHtml},
      {R"(/dashboard\.js)", "text/javascript; charset=utf-8", templates::kDashboardJs},
      {R"(/dashboard\.css)", "text/css; charset=utf-8", templates::kDashboardCss},
  }};
  return files;
}

std::span<const std::pair<const char*, const char*>> dashboardHeaders() {
  // The page may load only its own script and styles and talk only to this service: no CDN can
  // creep in, and a store string that ever reached the page as HTML could run nothing. No inline
  // script or style either, so the self-test sees a violation as an error.
  static const std::array<std::pair<const char*, const char*>, 3> headers{{
      {"Content-Security-Policy",
       "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
       "base-uri 'none'; form-action 'none'; frame-ancestors 'none'"},
      {"X-Content-Type-Options", "nosniff"},
      // A new binary's page is picked up at once; revalidating costs one small request.
      {"Cache-Control", "no-cache"},
  }};
  return headers;
}

std::span<const std::pair<const char*, const char*>> artefactHeaders() {
  // report.html runs its own inline script, and whoever holds the token wrote it. As a sandboxed
  // document it gets an opaque origin: it cannot read the dashboard's storage or call the API as the
  // dashboard would, may load only images from this service, and can send nothing anywhere.
  static const std::array<std::pair<const char*, const char*>, 2> headers{{
      {"Content-Security-Policy",
       "sandbox allow-scripts; default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src 'self' data:; "
       "base-uri 'none'; form-action 'none'"},
      {"X-Content-Type-Options", "nosniff"},
  }};
  return headers;
}

}  // namespace sb::service
