// The HTTP contract and the server agree: every registered route is in api/openapi.yaml and every
// operation there is registered; every operation has an operationId; every component $ref resolves.
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "service/service.hpp"

namespace {

namespace fs = std::filesystem;
using Operation = std::pair<std::string, std::string>;  // (METHOD, OpenAPI path)

// What the tests need from the YAML document, read line by line from its indentation (the
// document keeps the usual two-space layout: paths at 2 spaces, methods at 4, fields at 6).
struct SpecOutline {
  std::set<Operation> operations;
  std::map<Operation, std::string> operation_ids;
  std::map<std::string, std::set<std::string>> components;  // section -> names
  std::vector<std::pair<std::string, std::string>> refs;     // (section, name) of each $ref
  int duplicate_operations = 0;
};

size_t indentation(const std::string& line) {
  const size_t n = line.find_first_not_of(' ');
  return n == std::string::npos ? line.size() : n;
}

// "  '/api/v1/x':  # comment" -> "/api/v1/x"; the key of a "key: value" or "key:" line.
std::string key_of(const std::string& line) {
  std::string s = line.substr(indentation(line));
  const size_t colon = s.find(':');
  s = s.substr(0, colon);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (s.size() >= 2 && (s.front() == '\'' || s.front() == '"') && s.back() == s.front()) s = s.substr(1, s.size() - 2);
  return s;
}

std::string value_of(const std::string& line) {
  const size_t colon = line.find(':');
  if (colon == std::string::npos) return "";
  std::string s = line.substr(colon + 1);
  const size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  s = s.substr(begin);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  if (s.size() >= 2 && (s.front() == '\'' || s.front() == '"') && s.back() == s.front()) s = s.substr(1, s.size() - 2);
  return s;
}

bool is_method(const std::string& key) {
  return key == "get" || key == "post" || key == "delete" || key == "put" || key == "patch";
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

SpecOutline read_outline(const std::string& text) {
  SpecOutline out;
  const std::regex ref(R"(\$ref:\s*['"]?#/components/([A-Za-z]+)/([A-Za-z0-9_.\-]+)['"]?)");
  std::istringstream in(text);
  std::string line, top, path, section;
  std::optional<Operation> operation;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    for (std::sregex_iterator it(line.begin(), line.end(), ref), end; it != end; ++it) {
      out.refs.emplace_back((*it)[1].str(), (*it)[2].str());
    }
    const size_t indent = indentation(line);
    if (indent == line.size() || line[indent] == '#') continue;  // blank or comment
    if (indent == 0) {
      top = key_of(line);
      path.clear();
      section.clear();
      operation.reset();
      continue;
    }
    if (top == "paths") {
      if (indent == 2) {
        operation.reset();
        const std::string key = key_of(line);
        path = !key.empty() && key.front() == '/' ? key : "";
      } else if (indent == 4 && !path.empty()) {
        operation.reset();
        const std::string key = key_of(line);
        if (is_method(key)) {
          operation = Operation{upper(key), path};
          if (!out.operations.insert(*operation).second) ++out.duplicate_operations;
        }
      } else if (indent == 6 && operation && key_of(line) == "operationId") {
        out.operation_ids[*operation] = value_of(line);
      }
    } else if (top == "components") {
      if (indent == 2) section = key_of(line);
      else if (indent == 4 && !section.empty()) out.components[section].insert(key_of(line));
    }
  }
  return out;
}

std::string list(const std::vector<Operation>& operations) {
  std::string s;
  for (const auto& [method, path] : operations) s += "\n  " + method + " " + path;
  return s;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class OpenApiRoutes : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device entropy;
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    data_dir_ = fs::temp_directory_path() /
                ("hexaglide-openapi-routes-" + std::to_string(entropy()) + "-" + std::to_string(now));
    ASSERT_FALSE(fs::exists(data_dir_)) << data_dir_;
    ASSERT_TRUE(fs::exists(HEXAGLIDE_OPENAPI_PATH)) << "missing " << HEXAGLIDE_OPENAPI_PATH;
    spec_text_ = read_text(HEXAGLIDE_OPENAPI_PATH);
    outline_ = read_outline(spec_text_);

    hexaglide::service::ServiceConfig config;
    config.port = 0;
    config.data_dir = data_dir_.string();
    config.openapi_path = HEXAGLIDE_OPENAPI_PATH;  // registers GET /api/v1/openapi.yaml
    hexaglide::service::Service service(config);     // no bind, no listen
    for (const auto& entry : service.routes()) {
      const Operation op{entry.method, entry.openapi_path};
      if (!registered_.insert(op).second) duplicate_registrations_.push_back(op);
    }
  }

  void TearDown() override {
    std::error_code ec;
    fs::remove_all(data_dir_, ec);
  }

  fs::path data_dir_;
  std::string spec_text_;
  SpecOutline outline_;
  std::set<Operation> registered_;
  std::vector<Operation> duplicate_registrations_;
};

TEST_F(OpenApiRoutes, OutlineIsNotEmpty) {
  EXPECT_NE(spec_text_.find("openapi: 3.1.0"), std::string::npos);
  EXPECT_FALSE(registered_.empty()) << "the service registered no routes";
  EXPECT_FALSE(outline_.operations.empty()) << "no operations found under paths: in " << HEXAGLIDE_OPENAPI_PATH;
  EXPECT_FALSE(outline_.components["schemas"].empty()) << "no components/schemas found";
  EXPECT_TRUE(duplicate_registrations_.empty()) << "registered twice:" << list(duplicate_registrations_);
  EXPECT_EQ(outline_.duplicate_operations, 0) << "an operation is listed twice in the spec";
}

TEST_F(OpenApiRoutes, EveryRegisteredRouteIsInTheSpec) {
  std::vector<Operation> missing;
  for (const Operation& op : registered_) {
    if (!outline_.operations.count(op)) missing.push_back(op);
  }
  EXPECT_TRUE(missing.empty()) << missing.size() << " registered route(s) missing from api/openapi.yaml:"
                               << list(missing);
}

TEST_F(OpenApiRoutes, EverySpecOperationIsRegistered) {
  std::vector<Operation> missing;
  for (const Operation& op : outline_.operations) {
    if (!registered_.count(op)) missing.push_back(op);
  }
  EXPECT_TRUE(missing.empty()) << missing.size() << " operation(s) in api/openapi.yaml the server does not register:"
                               << list(missing);
}

TEST_F(OpenApiRoutes, EveryOperationHasAUniqueOperationId) {
  std::vector<Operation> without;
  std::map<std::string, std::vector<Operation>> by_id;
  for (const Operation& op : outline_.operations) {
    const auto it = outline_.operation_ids.find(op);
    if (it == outline_.operation_ids.end() || it->second.empty()) without.push_back(op);
    else by_id[it->second].push_back(op);
  }
  EXPECT_TRUE(without.empty()) << "operation(s) without an operationId:" << list(without);
  for (const auto& [id, ops] : by_id) {
    EXPECT_EQ(ops.size(), 1u) << "operationId " << id << " is used by:" << list(ops);
  }
}

TEST_F(OpenApiRoutes, EveryComponentReferenceResolves) {
  ASSERT_FALSE(outline_.refs.empty()) << "no $ref found";
  std::set<std::string> dangling;
  for (const auto& [section, name] : outline_.refs) {
    const auto it = outline_.components.find(section);
    if (it == outline_.components.end() || !it->second.count(name)) {
      dangling.insert("#/components/" + section + "/" + name);
    }
  }
  std::string text;
  for (const std::string& d : dangling) text += "\n  " + d;
  EXPECT_TRUE(dangling.empty()) << dangling.size() << " $ref target(s) not defined under components:" << text;
}

// The parser itself: a spec with a known defect must be reported, or the checks above prove nothing.
TEST(OpenApiOutline, ReadsPathsMethodsIdsAndRefs) {
  const SpecOutline o = read_outline(
      "openapi: 3.1.0\n"
      "paths:\n"
      "  /a:\n"
      "    parameters:\n"
      "      - $ref: '#/components/parameters/P'\n"
      "    get:\n"
      "      operationId: getA\n"
      "      description: |\n"
      "        text with get: and /b: inside\n"
      "      responses:\n"
      "        '200':\n"
      "          content:\n"
      "            application/json:\n"
      "              schema:\n"
      "                $ref: '#/components/schemas/Missing'\n"
      "    delete:\n"
      "      summary: no id\n"
      "  '/b/{id}':\n"
      "    post:\n"
      "      operationId: \"postB\"\n"
      "components:\n"
      "  # comment\n"
      "  parameters:\n"
      "    P:\n"
      "      name: p\n"
      "  schemas:\n"
      "    # ---- group ----\n"
      "    Present:\n"
      "      type: object\n");
  const std::set<Operation> expected = {{"GET", "/a"}, {"DELETE", "/a"}, {"POST", "/b/{id}"}};
  EXPECT_EQ(o.operations, expected);
  EXPECT_EQ(o.operation_ids.at({"GET", "/a"}), "getA");
  EXPECT_EQ(o.operation_ids.at({"POST", "/b/{id}"}), "postB");
  EXPECT_EQ(o.operation_ids.count({"DELETE", "/a"}), 0u);
  EXPECT_EQ(o.components.at("schemas"), std::set<std::string>{"Present"});
  EXPECT_EQ(o.components.at("parameters"), std::set<std::string>{"P"});
  ASSERT_EQ(o.refs.size(), 2u);
  EXPECT_EQ(o.refs[1], (std::pair<std::string, std::string>{"schemas", "Missing"}));
}

}  // namespace
