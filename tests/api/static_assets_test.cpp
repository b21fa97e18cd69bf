// The page's static files through a real server: gzip once, ETag and 304, Cache-Control per file,
// no-store kept for the API, nothing outside the web directory.
#include "service/static_assets.hpp"

#include <chrono>
#include <fstream>
#include <gtest/gtest.h>
#include <zlib.h>

#include "test_server.hpp"

using hexaglide::service::StaticAssets;
using hexaglide::test::TestServer;

namespace {

std::string gunzip(const std::string& bytes) {
  z_stream z{};
  inflateInit2(&z, 15 + 16);
  std::string out;
  char buffer[65536];
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - z.avail_out);
  }
  inflateEnd(&z);
  return rc == Z_STREAM_END ? out : "<corrupt>";
}

std::string big_script() {
  std::string s;
  for (int i = 0; i < 40000; ++i) s += "var x" + std::to_string(i % 97) + " = " + std::to_string(i) + ";\n";
  return s;
}

class StaticAssetsApi : public ::testing::Test {
 protected:
  void SetUp() override {
    web_ = hexaglide::test::fresh_temp_dir("hexaglide-web");
    std::filesystem::create_directories(web_ / "vendor");
    std::filesystem::create_directories(web_ / "js");
    std::ofstream(web_ / "index.html") << "<!doctype html><title>t</title>hello";
    std::ofstream(web_ / "js" / "main.js") << big_script();
    std::ofstream(web_ / "vendor" / "plotly-3.1.0.min.js") << big_script();
    std::ofstream(web_ / "vendor" / "plotly.min.js") << big_script();
    std::ofstream(web_.parent_path() / (web_.filename().string() + "-secret.txt")) << "TOPSECRET-CONTENT";
    hexaglide::service::ServiceConfig config;
    config.web_dir = web_.string();
    server_ = std::make_unique<TestServer>(config);
  }
  void TearDown() override {
    server_.reset();
    std::filesystem::remove(web_.parent_path() / (web_.filename().string() + "-secret.txt"));
    std::filesystem::remove_all(web_);
  }
  httplib::Result get(const std::string& path, httplib::Headers headers = {}) {
    auto c = server_->client();
    c.set_decompress(false);
    return c.Get(path.c_str(), headers);
  }
  std::filesystem::path web_;
  std::unique_ptr<TestServer> server_;
};

}  // namespace

TEST_F(StaticAssetsApi, ScriptIsSentGzipWithAnEtagAndRevalidation) {
  auto r = get("/js/main.js", {{"Accept-Encoding", "gzip, deflate, br"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Encoding"), "gzip");  // never br: no per-request Brotli
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(r->get_header_value("Cache-Control"), "no-cache");
  EXPECT_EQ(r->get_header_value_count("Cache-Control"), 1u);
  EXPECT_EQ(r->get_header_value("Vary"), "Accept-Encoding");
  EXPECT_EQ(gunzip(r->body), big_script());
  EXPECT_LT(r->body.size(), big_script().size() / 4);
  const std::string etag = r->get_header_value("ETag");
  ASSERT_FALSE(etag.empty());
  EXPECT_EQ(etag.front(), '"');

  auto again = get("/js/main.js", {{"Accept-Encoding", "gzip"}, {"If-None-Match", etag}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 304);
  EXPECT_TRUE(again->body.empty());
  EXPECT_EQ(again->get_header_value("ETag"), etag);
}

TEST_F(StaticAssetsApi, WithoutGzipTheIdentityBytesComeWithTheirOwnTag) {
  auto plain = get("/js/main.js", {{"Accept-Encoding", "identity"}});
  auto gz = get("/js/main.js", {{"Accept-Encoding", "gzip"}});
  ASSERT_TRUE(plain && gz);
  EXPECT_EQ(plain->get_header_value("Content-Encoding"), "");
  EXPECT_EQ(plain->body, big_script());
  EXPECT_NE(plain->get_header_value("ETag"), gz->get_header_value("ETag"));
  // gzip;q=0 refuses gzip.
  auto refused = get("/js/main.js", {{"Accept-Encoding", "gzip;q=0"}});
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->get_header_value("Content-Encoding"), "");
  // A list with a weak form of the tag still matches.
  auto weak = get("/js/main.js", {{"If-None-Match", "\"nope\", W/" + plain->get_header_value("ETag")}});
  ASSERT_TRUE(weak);
  EXPECT_EQ(weak->status, 304);
  auto other = get("/js/main.js", {{"If-None-Match", "\"nope\""}});
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 200);
}

TEST_F(StaticAssetsApi, VersionedVendorFilesAreImmutableOthersRevalidate) {
  auto versioned = get("/vendor/plotly-3.1.0.min.js");
  auto unversioned = get("/vendor/plotly.min.js");
  auto index = get("/");
  ASSERT_TRUE(versioned && unversioned && index);
  EXPECT_EQ(versioned->get_header_value("Cache-Control"), "public, max-age=31536000, immutable");
  EXPECT_EQ(unversioned->get_header_value("Cache-Control"), "no-cache");
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->get_header_value("Cache-Control"), "no-cache");
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index->body.find("hello"), std::string::npos);
  EXPECT_EQ(StaticAssets::cache_control_for("/js/plotly-3.1.0.min.js"), "no-cache");  // only under /vendor/
}

TEST_F(StaticAssetsApi, TheApiKeepsNoStore) {
  auto r = get("/api/v1/health");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Cache-Control"), "no-store");
  auto missing = get("/api/v1/no-such-route");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(missing->get_header_value("Content-Type").find("problem+json"), std::string::npos);
}

TEST_F(StaticAssetsApi, AnEditedFileIsReadAgainWithANewTag) {
  auto first = get("/index.html");
  ASSERT_TRUE(first);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::ofstream(web_ / "index.html") << "<!doctype html><title>t</title>changed page";
  auto second = get("/index.html", {{"If-None-Match", first->get_header_value("ETag")}});
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 200);
  EXPECT_NE(second->body.find("changed page"), std::string::npos);
  EXPECT_NE(second->get_header_value("ETag"), first->get_header_value("ETag"));
}

TEST_F(StaticAssetsApi, NothingOutsideTheWebDirectoryAndNoHiddenFiles) {
  std::ofstream(web_ / ".env") << "TOKEN=x";
  const std::string escape = "/../" + web_.filename().string() + "-secret.txt";
  for (const std::string& path : {escape, std::string("/%2e%2e/") + web_.filename().string() + "-secret.txt",
                                 std::string("/.env"), std::string("/js/../.env"), std::string("/missing.js"),
                                 std::string("/%ff"), std::string("/js\\main.js")}) {
    auto r = get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_TRUE(r->status == 404 || r->status == 400) << path << " -> " << r->status;
    EXPECT_EQ(r->body.find("TOPSECRET-CONTENT"), std::string::npos) << path;
    EXPECT_EQ(r->body.find("TOKEN"), std::string::npos) << path;
  }
}
