// One table of names per enum, read by its to_string, the JSON reader and writer and the CLI.
#pragma once

#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <type_traits>

#include "hexaglide/invalid_input.hpp"

namespace hexaglide {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// Specialized next to each enum: `static constexpr EnumName<E> table[] = {...}` (the size is
// the initializer's, never written by hand) lists every enumerator once with its interface name;
// `hint` (may be empty) is added to the parse error.
template <class E>
struct EnumNames;

namespace detail {
constexpr bool same_name(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}
}  // namespace detail

// Checked at compile time wherever a table is used: every row has a non-empty name, no value or
// name is listed twice, and the values are 0, 1, ..., size − 1 (a row added twice, a gap in the
// values or an empty row fails the build; the table's size is always its rows' count).
template <class E>
constexpr bool enum_table_well_formed() {
  const auto& t = EnumNames<E>::table;
  const std::size_t n = std::size(t);
  for (std::size_t k = 0; k < n; ++k) {
    if (t[k].name == nullptr || t[k].name[0] == '\0') return false;
    const auto v = static_cast<std::underlying_type_t<E>>(t[k].value);
    if (v < 0 || static_cast<std::size_t>(v) >= n) return false;
    for (std::size_t j = 0; j < k; ++j) {
      if (t[j].value == t[k].value || detail::same_name(t[j].name, t[k].name)) return false;
    }
  }
  return true;
}

template <class E>
constexpr std::size_t enum_count() {
  static_assert(enum_table_well_formed<E>(),
                "EnumNames<E>::table must list the values 0..size-1 once each with distinct, non-empty names");
  return std::size(EnumNames<E>::table);
}

// The interface name of `value` ("unknown" only for a value outside the enum).
template <class E>
constexpr const char* enum_name(E value) {
  static_assert(enum_count<E>() > 0);
  for (const EnumName<E>& e : EnumNames<E>::table) {
    if (e.value == value) return e.name;
  }
  return "unknown";
}

template <class E>
std::optional<E> enum_from_name(const std::string& name) {
  static_assert(enum_count<E>() > 0);
  for (const EnumName<E>& e : EnumNames<E>::table) {
    if (name == e.name) return e.value;
  }
  return std::nullopt;
}

// "a, b or c": the names in table order.
template <class E>
std::string enum_choices() {
  std::string out;
  const auto& t = EnumNames<E>::table;
  constexpr std::size_t n = enum_count<E>();
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) out += k + 1 == n ? " or " : ", ";
    out += t[k].name;
  }
  return out;
}

// The enumerator named `name`; throws InvalidInput(pointer, name, "expected a, b or c ...").
template <class E>
E parse_enum(const std::string& name, const std::string& pointer) {
  if (const std::optional<E> v = enum_from_name<E>(name)) return *v;
  const std::string hint = EnumNames<E>::hint;
  throw InvalidInput(pointer, name, "expected " + enum_choices<E>() + (hint.empty() ? "" : " " + hint));
}

}  // namespace hexaglide
