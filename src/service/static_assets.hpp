// The page's static files: read and gzip-compressed once per file version, served with an ETag
// (If-None-Match answers 304) and a Cache-Control that fits the file (immutable for versioned
// vendor files, revalidate for the rest), never compressed again per request.
#pragma once

#include <httplib.h>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace hexaglide::service {

class StaticAssets {
 public:
  // web_dir: the directory served at "/" (index.html for "/" and for directories).
  explicit StaticAssets(std::string web_dir);

  // Answers a GET or HEAD for req.path: 200 with the file (gzip when the client accepts it and
  // it makes the file smaller), 304 when If-None-Match names its ETag, or 404 (status only, no
  // body, for the server's error handler to fill) when no file matches. Paths with "..", a
  // backslash, a NUL or characters outside [A-Za-z0-9._~/-] never reach the file system.
  void serve(const httplib::Request& req, httplib::Response& res);

  // The Cache-Control value for a request path (exposed for tests): files under /vendor/ whose
  // name carries a version ("plotly-3.1.0.min.js") are immutable for a year; everything else is
  // revalidated on every use (no-cache: the ETag makes that a 304 without a body).
  static std::string cache_control_for(const std::string& path);

  struct Asset {
    std::string content_type;
    std::string etag;        // strong, of the identity bytes: "\"<sha256 prefix>\""
    std::string identity;    // the file's bytes
    std::string gzip;        // empty when compression does not pay (or the type is binary)
    long long mtime_ns = 0;  // of the version read
    long long size = 0;
  };

 private:
  std::shared_ptr<const Asset> load(const std::string& relative);

  std::string web_dir_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const Asset>> cache_;
};

}  // namespace hexaglide::service
