#pragma once
// One spelling for every value of a named enum: each enum's header specialises EnumNames beside the
// enum, and to_string, the problem loader, the summary writer, the run overrides (command line and
// Python) and the command line's choices all read that one table, so a value cannot be spelled two
// ways nor a new value be forgotten by one of them.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ocp_group {

// Specialised per enum as
//   template <> struct EnumNames<E> { static constexpr std::array<std::pair<E, const char*>, K> table{{...}}; };
template <class E>
struct EnumNames;

// The name of e ("?" for a value missing from the table, which enum_names_test checks never happens).
template <class E>
const char* enum_name(E e) {
  for (const auto& [value, name] : EnumNames<E>::table)
    if (value == e) return name;
  return "?";
}

template <class E>
std::optional<E> enum_from_name(std::string_view name) {
  for (const auto& [value, n] : EnumNames<E>::table)
    if (name == n) return value;
  return std::nullopt;
}

// Every name in table order (the command line's choices).
template <class E>
std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (const auto& entry : EnumNames<E>::table) out.emplace_back(entry.second);
  return out;
}

// "a, b, c": what an error message lists as allowed.
template <class E>
std::string enum_allowed() {
  std::string out;
  for (const auto& entry : EnumNames<E>::table) out += (out.empty() ? "" : ", ") + std::string(entry.second);
  return out;
}

}  // namespace ocp_group
