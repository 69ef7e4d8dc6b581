// A closed choice of a scene key (material.twisting, walls.lateral, ...): an
// enum class and ONE table of rows {kind, name}, found by ADL as
// choice_table(E{}) next to the enum. The scene parses a key's word into the
// enum through it, prints it back through it, and its schema's choices are its
// names, so name and value cannot drift apart. A row may carry more (the
// contact laws' capabilities, kContactLaws).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core_types.hpp"

namespace triax {

template <class E>
struct NamedChoice {
  E kind;
  const char* name;
};

// The value named `name`; none if the table has no such name.
template <class E>
std::optional<E> choice_kind(std::string_view name) {
  for (const auto& row : choice_table(E{}))
    if (name == row.name) return row.kind;
  return std::nullopt;
}

// The name of `kind`: every enumerator has a row (a test walks the tables).
template <class E>
const char* choice_name(E kind) {
  for (const auto& row : choice_table(E{}))
    if (row.kind == kind) return row.name;
  throw SimulationError("choice " + std::to_string(static_cast<int>(kind)) + " has no name in its table");
}

// Every name, in the table's order (the schema's choices).
template <class E>
std::vector<std::string> choice_names() {
  std::vector<std::string> out;
  for (const auto& row : choice_table(E{})) out.emplace_back(row.name);
  return out;
}

}  // namespace triax
