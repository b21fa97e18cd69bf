#include "hexaglide/io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/utf8.hpp"

namespace hexaglide::io {

namespace {

// Builds the document through nlohmann's DOM builder while keeping the JSON pointer of the
// value being parsed, so that an error can name its field. A SAX handler rather than a parse
// callback: the callback form rescans the parent container after every value (quadratic in the
// element count), this is linear. Every 4096 events it asks `keep_going` whether to go on.
class PointerTrackingBuilder {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  PointerTrackingBuilder(json& result, const std::string& text, const std::function<bool()>& keep_going)
      : dom_(result, true), text_(text), keep_going_(keep_going) {}

  bool null() { return scalar() && dom_.null(); }
  bool boolean(bool v) { return scalar() && dom_.boolean(v); }
  bool number_integer(number_integer_t v) { return scalar() && dom_.number_integer(v); }
  bool number_unsigned(number_unsigned_t v) { return scalar() && dom_.number_unsigned(v); }
  bool number_float(number_float_t v, const string_t& s) { return scalar() && dom_.number_float(v, s); }
  bool string(string_t& v) { return scalar() && dom_.string(v); }
  bool binary(binary_t& v) { return scalar() && dom_.binary(v); }
  bool start_object(std::size_t n) {
    tick();
    stack_.push_back({false, 0, ""});
    return dom_.start_object(n);
  }
  bool key(string_t& k) {
    tick();
    stack_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() { return close() && dom_.end_object(); }
  bool start_array(std::size_t n) {
    tick();
    stack_.push_back({true, 0, ""});
    return dom_.start_array(n);
  }
  bool end_array() { return close() && dom_.end_array(); }

  // Our own words, never the library's exception text (which may also hold invalid UTF-8).
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    const size_t at = position > 0 ? position - 1 : 0;
    if (ex.id == 406) {  // a number that overflows a double (1e400)
      const std::string number = token_at(at);
      throw InvalidInput(pointer(), number, "must be a finite number (" + number + " does not fit a double)");
    }
    std::string what;
    if (at >= text_.size()) {
      what = "the document ends before it is complete";
    } else {
      const unsigned char c = static_cast<unsigned char>(text_[at]);
      if (c < 0x20) what = "control character " + std::to_string(c) + " (strings must escape it)";
      else if (c >= 0x80) what = "unexpected non-ASCII byte outside a string";
      else what = std::string("unexpected character '") + static_cast<char>(c) + "'";
    }
    throw InvalidInput("", "byte " + std::to_string(at),
                       "not valid JSON: " + what + " at " + line_and_column(text_, at) + " (byte " +
                           std::to_string(at) + ")");
  }

 private:
  struct Frame {
    bool array;
    size_t index;
    std::string key;
  };
  void tick() {
    if (++events_ % 4096 == 0 && keep_going_ && !keep_going_()) throw RequestAbandoned();
  }
  bool scalar() {
    tick();
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return true;
  }
  bool close() {
    tick();
    stack_.pop_back();
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return true;
  }
  std::string pointer() const {
    std::string p;
    for (const Frame& f : stack_) p = f.array ? child(p, f.index) : child(p, f.key);
    return p;
  }
  // The number that ends at byte `end` (the parser stops just after it).
  std::string token_at(size_t end) const {
    size_t b = std::min(end, text_.size());
    while (b > 0 && std::string("0123456789+-.eE").find(text_[b - 1]) != std::string::npos) --b;
    size_t e = b;
    while (e < text_.size() && std::string("0123456789+-.eE").find(text_[e]) != std::string::npos) ++e;
    return e > b ? text_.substr(b, std::min<size_t>(e - b, 40)) : "number";
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& text_;
  const std::function<bool()>& keep_going_;
  std::vector<Frame> stack_;
  size_t events_ = 0;
};

}  // namespace

json parse_json_text(const std::string& text, int max_depth, const std::function<bool()>& keep_going) {
  const size_t bad = invalid_utf8_offset(text);
  if (bad != std::string::npos) {
    throw InvalidInput("", "byte " + std::to_string(bad),
                       "not valid UTF-8 at " + line_and_column(text, bad) + " (byte " + std::to_string(bad) +
                           "): JSON text must be UTF-8");
  }
  // The depth limit, before any parsing, so that no recursion happens on hostile input.
  int depth = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) {
        throw InvalidInput("", "nesting depth > " + std::to_string(max_depth),
                           "document is nested deeper than " + std::to_string(max_depth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  json result;
  PointerTrackingBuilder builder(result, text, keep_going);
  json::sax_parse(text, &builder);
  return result;
}

std::string excerpt(const json& value) {
  std::string s = value.dump();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

namespace {
const char* kind(const json& v) { return v.type_name(); }
}  // namespace

const json& require_object(const json& value, const std::string& pointer) {
  if (!value.is_object()) {
    throw InvalidInput(pointer, excerpt(value), std::string("must be an object, not ") + kind(value));
  }
  return value;
}

const json& require_array(const json& value, const std::string& pointer, size_t size) {
  if (!value.is_array()) {
    throw InvalidInput(pointer, excerpt(value), std::string("must be an array, not ") + kind(value));
  }
  if (size > 0 && value.size() != size) {
    throw InvalidInput(pointer, excerpt(value),
                       "must have exactly " + std::to_string(size) + " elements, not " + std::to_string(value.size()));
  }
  return value;
}

const json& require_field(const json& object, const char* key, const std::string& pointer) {
  const auto it = object.find(key);
  if (it == object.end()) throw InvalidInput(child(pointer, key), "missing", "required field is missing");
  return *it;
}

void reject_unknown_fields(const json& object, std::initializer_list<const char*> allowed,
                           const std::string& pointer) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InvalidInput(child(pointer, it.key()), excerpt(it.value()), "unknown field; expected one of: " + list);
    }
  }
}

double read_number(const json& value, const std::string& pointer) {
  if (!value.is_number()) {
    throw InvalidInput(pointer, excerpt(value), std::string("must be a number, not ") + kind(value));
  }
  const double v = value.get<double>();
  if (!std::isfinite(v)) throw InvalidInput(pointer, excerpt(value), "must be a finite number");
  return v;
}

std::uint64_t read_seed(const json& value, const std::string& pointer) {
  const long long seed = read_integer(value, pointer);
  if (seed < 0) throw InvalidInput(pointer, std::to_string(seed), "seed must be a non-negative integer");
  return static_cast<std::uint64_t>(seed);
}

long long read_integer(const json& value, const std::string& pointer) {
  if (value.is_number_integer()) {
    if (value.is_number_unsigned() && value.get<unsigned long long>() > 9007199254740992ULL) {
      throw InvalidInput(pointer, excerpt(value), "integer is too large");
    }
    return value.get<long long>();
  }
  if (value.is_number_float()) {
    const double v = value.get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) <= 9007199254740992.0) {
      return static_cast<long long>(v);
    }
  }
  throw InvalidInput(pointer, excerpt(value), "must be an integer");
}

int read_int(const json& value, const std::string& pointer) {
  const long long v = read_integer(value, pointer);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw InvalidInput(pointer, excerpt(value), "integer is out of range");
  }
  return static_cast<int>(v);
}

std::string read_string(const json& value, const std::string& pointer) {
  if (!value.is_string()) {
    throw InvalidInput(pointer, excerpt(value), std::string("must be a string, not ") + kind(value));
  }
  return value.get<std::string>();
}

Vector3 read_vector3(const json& value, const std::string& pointer) {
  require_array(value, pointer, 3);
  return {read_number(value[0], child(pointer, 0)), read_number(value[1], child(pointer, 1)),
          read_number(value[2], child(pointer, 2))};
}

std::string child(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return pointer + "/" + escaped;
}

std::string child(const std::string& pointer, size_t index) { return pointer + "/" + std::to_string(index); }

}  // namespace hexaglide::io
