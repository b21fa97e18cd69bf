#include "static_assets.hpp"

#include <cstdio>
#include <fstream>
#include <openssl/evp.h>
#include <sstream>
#include <sys/stat.h>
#include <zlib.h>

namespace hexaglide::service {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

struct TypeOf {
  const char* extension;
  const char* content_type;
  bool compressible;
};

constexpr TypeOf kTypes[] = {
    {".html", "text/html; charset=utf-8", true},   {".js", "text/javascript; charset=utf-8", true},
    {".mjs", "text/javascript; charset=utf-8", true}, {".css", "text/css; charset=utf-8", true},
    {".json", "application/json", true},           {".map", "application/json", true},
    {".svg", "image/svg+xml", true},               {".yaml", "application/yaml", true},
    {".txt", "text/plain; charset=utf-8", true},   {".LICENSE", "text/plain; charset=utf-8", true},
    {".csv", "text/csv; charset=utf-8", true},     {".png", "image/png", false},
    {".ico", "image/x-icon", false},               {".woff2", "font/woff2", false},
};

const TypeOf& type_of(const std::string& path) {
  static const TypeOf binary{"", "application/octet-stream", false};
  for (const TypeOf& t : kTypes) {
    if (ends_with(path, t.extension)) return t;
  }
  return binary;
}

// The request path as a relative file path, or "" when it may not reach the file system.
std::string safe_relative(const std::string& path) {
  if (path.empty() || path[0] != '/') return "";
  for (const char c : path) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-' || c == '~' || c == '/';
    if (!ok) return "";
  }
  std::string relative;
  std::stringstream segments(path.substr(1));
  std::string segment;
  while (std::getline(segments, segment, '/')) {
    if (segment.empty()) continue;
    if (segment[0] == '.') return "";  // "..", "." and hidden files
    relative += (relative.empty() ? "" : "/") + segment;
  }
  return relative;
}

std::string sha256_hex_prefix(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < 16 && i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

// gzip (RFC 1952) of the bytes at the best compression level; "" on failure.
std::string gzip(const std::string& bytes) {
  z_stream z{};
  if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK) return "";
  std::string out(deflateBound(&z, static_cast<uLong>(bytes.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return rc == Z_STREAM_END ? out : "";
}

bool accepts_gzip(const httplib::Request& req) {
  std::string accept = req.get_header_value("Accept-Encoding");
  for (char& c : accept) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::stringstream items(accept);
  std::string item;
  while (std::getline(items, item, ',')) {
    const size_t start = item.find_first_not_of(' ');
    if (start == std::string::npos) continue;
    item = item.substr(start);
    if (item.rfind("gzip", 0) != 0 && item.rfind("*", 0) != 0) continue;
    const size_t q = item.find("q=");
    if (q != std::string::npos && std::strtod(item.c_str() + q + 2, nullptr) <= 0) continue;
    return true;
  }
  return false;
}

// Whether If-None-Match names one of the tags (weak comparison, RFC 9110 13.1.2).
bool none_match_hits(const std::string& header, const std::string& a, const std::string& b) {
  std::stringstream items(header);
  std::string item;
  while (std::getline(items, item, ',')) {
    const size_t start = item.find_first_not_of(' ');
    const size_t end = item.find_last_not_of(' ');
    if (start == std::string::npos) continue;
    item = item.substr(start, end - start + 1);
    if (item == "*") return true;
    if (item.rfind("W/", 0) == 0) item = item.substr(2);
    if (item == a || item == b) return true;
  }
  return false;
}

std::string gzip_tag(const std::string& etag) { return etag.substr(0, etag.size() - 1) + "-gzip\""; }

}  // namespace

StaticAssets::StaticAssets(std::string web_dir) : web_dir_(std::move(web_dir)) {}

std::string StaticAssets::cache_control_for(const std::string& path) {
  if (path.rfind("/vendor/", 0) == 0) {
    // A version in the file name: -<digits>.<digits>
    const std::string name = path.substr(path.find_last_of('/') + 1);
    for (size_t i = 0; i + 3 < name.size(); ++i) {
      if (name[i] == '-' && std::isdigit(static_cast<unsigned char>(name[i + 1]))) {
        size_t j = i + 1;
        while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) ++j;
        if (j + 1 < name.size() && name[j] == '.' && std::isdigit(static_cast<unsigned char>(name[j + 1]))) {
          return "public, max-age=31536000, immutable";
        }
      }
    }
  }
  return "no-cache";
}

std::shared_ptr<const StaticAssets::Asset> StaticAssets::load(const std::string& relative) {
  std::string file = web_dir_ + "/" + relative;
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return nullptr;
  if (S_ISDIR(st.st_mode)) {
    file += "/index.html";
    if (::stat(file.c_str(), &st) != 0) return nullptr;
  }
  if (!S_ISREG(st.st_mode)) return nullptr;
  const long long mtime_ns = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = cache_.find(file);
    if (it != cache_.end() && it->second->mtime_ns == mtime_ns && it->second->size == st.st_size) return it->second;
  }
  // Read and compress outside the lock: other files are served meanwhile.
  std::ifstream in(file, std::ios::binary);
  if (!in) return nullptr;
  auto asset = std::make_shared<Asset>();
  asset->identity.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  asset->mtime_ns = mtime_ns;
  asset->size = st.st_size;
  const TypeOf& type = type_of(file);
  asset->content_type = type.content_type;
  asset->etag = "\"" + sha256_hex_prefix(asset->identity) + "\"";
  if (type.compressible && asset->identity.size() > 256) {
    std::string compressed = gzip(asset->identity);
    if (!compressed.empty() && compressed.size() < asset->identity.size()) asset->gzip = std::move(compressed);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  cache_[file] = asset;
  return asset;
}

void StaticAssets::serve(const httplib::Request& req, httplib::Response& res) {
  const std::string relative = safe_relative(req.path);
  std::shared_ptr<const Asset> asset;
  if (!relative.empty() || req.path == "/") asset = load(relative.empty() ? "index.html" : relative);
  if (!asset) {
    res.status = 404;  // the error handler writes the problem
    return;
  }
  const bool gz = !asset->gzip.empty() && accepts_gzip(req);
  const std::string etag = gz ? gzip_tag(asset->etag) : asset->etag;
  res.set_header("ETag", etag);
  res.headers.erase("Cache-Control");  // the server's default (no-store) is for the API
  res.set_header("Cache-Control", cache_control_for(req.path == "/" ? "/index.html" : req.path));
  if (!asset->gzip.empty()) res.set_header("Vary", "Accept-Encoding");
  if (req.has_header("If-None-Match") &&
      none_match_hits(req.get_header_value("If-None-Match"), asset->etag, gzip_tag(asset->etag))) {
    res.status = 304;
    return;
  }
  res.status = 200;
  if (gz) res.set_header("Content-Encoding", "gzip");
  // A sized content provider: httplib sends it as it is (no compression of its own per request).
  const std::string& bytes = gz ? asset->gzip : asset->identity;
  res.set_content_provider(bytes.size(), asset->content_type,
                           [asset, gz](size_t offset, size_t length, httplib::DataSink& sink) {
                             const std::string& b = gz ? asset->gzip : asset->identity;
                             return sink.write(b.data() + offset, length);
                           });
}

}  // namespace hexaglide::service
