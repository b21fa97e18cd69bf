// Reading fields out of a JSON document with errors that name the JSON pointer, value and reason.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::io {

using nlohmann::json;

// Thrown by parse_json_text when `keep_going` says stop (the client left, a deadline passed).
struct RequestAbandoned {};

// Parses text in time linear in its length; throws InvalidInput("", "byte N", reason) for text
// that is not UTF-8 or not JSON (the reason gives line, column and byte in our own words) and
// for nesting deeper than max_depth (checked before parsing, so no recursion on hostile input);
// InvalidInput naming the field for a number that overflows a double. Calls keep_going (when
// set) every few thousand values and throws RequestAbandoned once it returns false.
json parse_json_text(const std::string& text, int max_depth = 64, const std::function<bool()>& keep_going = {});

// The value as short text for an error message (at most ~80 characters).
std::string excerpt(const json& value);

// Each throws InvalidInput naming `pointer` when the value is missing or of the wrong kind.
const json& require_object(const json& value, const std::string& pointer);
const json& require_array(const json& value, const std::string& pointer, size_t size = 0);
const json& require_field(const json& object, const char* key, const std::string& pointer);
// Rejects keys other than `allowed` (typos must not be silently ignored).
void reject_unknown_fields(const json& object, std::initializer_list<const char*> allowed,
                           const std::string& pointer);

double read_number(const json& value, const std::string& pointer);  // finite
long long read_integer(const json& value, const std::string& pointer);
int read_int(const json& value, const std::string& pointer);
// A random seed: an integer >= 0 ("seed must be a non-negative integer").
std::uint64_t read_seed(const json& value, const std::string& pointer);  // an integer that fits an int (the range is the core's)
std::string read_string(const json& value, const std::string& pointer);
Vector3 read_vector3(const json& value, const std::string& pointer);  // [x, y, z], finite

// pointer + "/" + key, escaping '~' and '/' as RFC 6901.
std::string child(const std::string& pointer, const std::string& key);
std::string child(const std::string& pointer, size_t index);

}  // namespace hexaglide::io
